find_package(benchmark REQUIRED)
add_executable(bench_stages bench_stages.cpp)
target_link_libraries(bench_stages PRIVATE CGAL_ext_tools benchmark::benchmark)
target_compile_definitions(bench_stages PRIVATE CGAL_EXT_SAMPLE_MESH_DIR="${CGAL_EXT_SAMPLE_MESH_DIR}")

add_executable(psb_benchmark psb_benchmark.cpp)
target_link_libraries(psb_benchmark PRIVATE CGAL_ext_tools Threads::Threads)

# The remeshed copies of benchmark/stability.py.
add_executable(remesh_mesh remesh_mesh.cpp)
target_link_libraries(remesh_mesh PRIVATE CGAL_ext::CGAL_ext)
