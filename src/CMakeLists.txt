add_executable(poisson_segment poisson_segment.cpp)
target_link_libraries(poisson_segment PRIVATE CGAL_ext::CGAL_ext)
