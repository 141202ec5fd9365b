# A project outside this tree that uses the installed package the way a CGAL user would.
cmake_minimum_required(VERSION 3.16)
project(uses_cgal_ext LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(CGAL_ext 0.1 REQUIRED)
add_executable(uses_cgal_ext main.cpp)
target_link_libraries(uses_cgal_ext PRIVATE CGAL_ext::CGAL_ext)
