# The libFuzzer target (scripts/fuzz builds and runs it; clang only).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CGAL_EXT_BUILD_FUZZERS needs clang (CXX=clang++; Debian: clang, libclang-rt-14-dev)")
endif()
add_executable(fuzz_segmentation fuzz_segmentation.cpp)
target_link_libraries(fuzz_segmentation PRIVATE CGAL_ext_tools)
# float-cast-overflow stays recoverable for test/ubsan_suppressions.txt (a CGAL defect).
target_compile_options(fuzz_segmentation PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
                       -fsanitize-recover=float-cast-overflow -g -O1)
target_link_options(fuzz_segmentation PRIVATE -fsanitize=fuzzer,address,undefined)
