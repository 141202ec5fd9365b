cmake_minimum_required(VERSION 3.16)
project(CGAL_ext_poisson_segmentation VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
include(GNUInstallDirs)

option(CGAL_EXT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CGAL_EXT_BUILD_EXAMPLES "Build the example programs" ON)
option(CGAL_EXT_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CGAL_EXT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (scripts/sanitize)" OFF)
option(CGAL_EXT_SANITIZE_THREAD "Build with ThreadSanitizer (scripts/sanitize builds the concurrency tests so)" OFF)
option(CGAL_EXT_BUILD_FUZZERS "Build the libFuzzer target (needs clang; scripts/fuzz)" OFF)

if(CGAL_EXT_SANITIZE)
  # Any undefined behaviour fails the run instead of printing and going on, except the checks
  # that test/ubsan_suppressions.txt may suppress (a CGAL defect), which must be recoverable.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fsanitize-recover=float-cast-overflow
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

if(CGAL_EXT_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=thread)
endif()

if(CGAL_EXT_BUILD_FUZZERS)
  # Coverage and sanitizers in everything the fuzz target links (the tools library's readers).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fsanitize-recover=float-cast-overflow -g -O1)
endif()

# CGAL's own CMake scripts otherwise override the build type.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(FATAL_ERROR "Eigen 3 is required (Debian: libeigen3-dev)")
endif()
find_package(Boost 1.74 REQUIRED)
# The voxelization and the signature run on std::thread (the `threads` named parameter).
find_package(Threads REQUIRED)

# The header-only library.
add_library(CGAL_ext INTERFACE)
add_library(CGAL_ext::CGAL_ext ALIAS CGAL_ext)
target_include_directories(CGAL_ext INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_ext INTERFACE CGAL::CGAL CGAL::Eigen3_support Boost::boost Threads::Threads)
target_compile_features(CGAL_ext INTERFACE cxx_std_17)

# CGAL's sample meshes from Debian's libcgal-demo, unpacked for tests, examples and benchmarks.
include(cmake/CGALSampleMeshes.cmake)

if(CGAL_EXT_BUILD_TESTS)
  enable_testing()
endif()

# The manual (Doxygen): cmake --build build --target doc -> build/doc/html/index.html.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  configure_file(doc/Doxyfile.in ${CMAKE_BINARY_DIR}/doc/Doxyfile @ONLY)
  add_custom_target(doc COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_BINARY_DIR}/doc/Doxyfile
                    WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/doc
                    COMMENT "Building the manual into ${CMAKE_BINARY_DIR}/doc/html")
endif()

add_subdirectory(src)
if(CGAL_EXT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(CGAL_EXT_BUILD_TESTS)
  add_subdirectory(test)
endif()
if(CGAL_EXT_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(CGAL_EXT_BUILD_FUZZERS)
  add_subdirectory(test/fuzz)
endif()

# Installation: the headers, the tools, and a CMake package for find_package(CGAL_ext).
include(CMakePackageConfigHelpers)
set(CGAL_EXT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_ext)
install(DIRECTORY include/CGAL_ext DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_ext EXPORT CGAL_extTargets)
install(EXPORT CGAL_extTargets NAMESPACE CGAL_ext:: DESTINATION ${CGAL_EXT_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/CGAL_extConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/CGAL_extConfig.cmake
                              INSTALL_DESTINATION ${CGAL_EXT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_extConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_extConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/CGAL_extConfigVersion.cmake
        DESTINATION ${CGAL_EXT_INSTALL_CMAKEDIR})
include(cmake/Packaging.cmake)
