add_subdirectory(tools)
add_subdirectory(python)
add_subdirectory(blender)

find_package(Threads REQUIRED)
add_executable(poisson_segment poisson_segment/main.cpp poisson_segment/options.cpp poisson_segment/segment_mesh.cpp
                               poisson_segment/report.cpp poisson_segment/batch.cpp poisson_segment/child_processes.cpp)
target_link_libraries(poisson_segment PRIVATE CGAL_ext_tools Threads::Threads)
add_executable(psb_evaluate psb_evaluate.cpp)
target_link_libraries(psb_evaluate PRIVATE CGAL_ext_tools)
install(TARGETS poisson_segment psb_evaluate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
