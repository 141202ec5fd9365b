add_executable(poisson_segment poisson_segment.cpp)
target_link_libraries(poisson_segment PRIVATE CGAL_ext::CGAL_ext)
add_executable(psb_evaluate psb_evaluate.cpp)
target_link_libraries(psb_evaluate PRIVATE CGAL_ext::CGAL_ext)
