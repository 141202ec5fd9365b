# The tools library: what the command-line tools, the benchmarks, the fuzz target and the tests
# share (reading and repairing input meshes, per-face files written as one transaction, JSON,
# CGAL's SDF segmentation as the comparison, generated shapes). Compiled once.
add_library(CGAL_ext_tools STATIC gzip_file.cpp input_mesh.cpp json_writer.cpp mesh_readers.cpp
                                  output_files.cpp per_face_files.cpp ply_reader.cpp sdf_segmentation.cpp stl_reader.cpp)
target_include_directories(CGAL_ext_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(ZLIB REQUIRED) # .gz meshes
target_link_libraries(CGAL_ext_tools PUBLIC CGAL_ext::CGAL_ext PRIVATE ZLIB::ZLIB)
