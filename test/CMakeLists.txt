find_package(GTest REQUIRED)
include(GoogleTest)

# One binary for the whole suite: CGAL's templates compile slowly, so files are few and large.
add_executable(poisson_tests test_segmentation.cpp test_decomposition.cpp test_signature.cpp test_voxelize.cpp test_metrics.cpp test_concurrency.cpp
                             test_coarse_to_fine.cpp test_consensus.cpp test_robustness.cpp test_poisson_solver.cpp test_mesh_readers.cpp)
target_link_libraries(poisson_tests PRIVATE CGAL_ext_tools GTest::gtest GTest::gtest_main)
# Compiled as two unity sources (the first six files listed, then the other five), one per core:
# each file instantiates the same inline pipeline (GCC -O3: about 21 CPU minutes as eleven
# files, 10.5 as two).
set_target_properties(poisson_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)
if(CGAL_EXT_SAMPLE_MESH_DIR)
  target_compile_definitions(poisson_tests PRIVATE CGAL_EXT_SAMPLE_MESH_DIR="${CGAL_EXT_SAMPLE_MESH_DIR}")
endif()
gtest_discover_tests(poisson_tests DISCOVERY_TIMEOUT 60)

# The concurrent calls alone, for the ThreadSanitizer build (scripts/sanitize builds this target
# only): it needs neither the tools library nor the other stages' tests.
add_executable(concurrency_tests EXCLUDE_FROM_ALL test_concurrency.cpp)
target_include_directories(concurrency_tests PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(concurrency_tests PRIVATE CGAL_ext::CGAL_ext GTest::gtest GTest::gtest_main)
if(CGAL_EXT_SAMPLE_MESH_DIR)
  target_compile_definitions(concurrency_tests PRIVATE CGAL_EXT_SAMPLE_MESH_DIR="${CGAL_EXT_SAMPLE_MESH_DIR}")
endif()

add_test(NAME poisson_segment_tool
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tool_test.sh $<TARGET_FILE:poisson_segment> "${CGAL_EXT_SAMPLE_MESH_DIR}")
add_test(NAME poisson_segment_bad_input
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input_test.sh $<TARGET_FILE:poisson_segment> "${PROJECT_SOURCE_DIR}/../shared/data"
                 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz)
add_test(NAME install_and_find_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})
set_tests_properties(install_and_find_package PROPERTIES PASS_REGULAR_EXPRESSION "outside project: [0-9]+ faces, 6 parts")
find_program(DPKG_DEB dpkg-deb)
if(DPKG_DEB)
  add_test(NAME debian_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(debian_package PROPERTIES PASS_REGULAR_EXPRESSION "outside project: [0-9]+ faces, 6 parts")
endif()
add_test(NAME poisson_segment_batch COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/batch_test.sh $<TARGET_FILE:poisson_segment>)
# MeshLab reads the PLY's face colours and quality (skipped without meshlabserver).
add_test(NAME meshlab_reads_the_ply
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/meshlab_test.sh $<TARGET_FILE:poisson_segment>
                 "$<$<BOOL:${CGAL_EXT_SAMPLE_MESH_DIR}>:${CGAL_EXT_SAMPLE_MESH_DIR}/elephant.off>")
set_tests_properties(meshlab_reads_the_ply PROPERTIES SKIP_RETURN_CODE 77)
if(TARGET doc)
  add_test(NAME manual_builds COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/manual_test.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(manual_builds PROPERTIES PASS_REGULAR_EXPRESSION "every named parameter documented")
endif()

# The Python module: pytest against the tool on the same meshes, and the example script.
if(TARGET poisson_segmentation_python)
  set(python_environment "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "CGAL_EXT_TOOL=$<TARGET_FILE:poisson_segment>"
                         "CGAL_EXT_SAMPLE_MESH_DIR=${CGAL_EXT_SAMPLE_MESH_DIR}")
  add_test(NAME python_module COMMAND ${CGAL_EXT_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                                      ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "${python_environment}")
  if(CGAL_EXT_SAMPLE_MESH_DIR)
    add_test(NAME python_example COMMAND ${CGAL_EXT_PYTHON_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/segment_mesh.py
                                         ${CGAL_EXT_SAMPLE_MESH_DIR}/elephant.off)
    set_tests_properties(python_example PROPERTIES ENVIRONMENT "${python_environment}"
                         PASS_REGULAR_EXPRESSION "elephant.off: 5558 faces, [0-9]+ parts")
  endif()
endif()

# The Blender add-on in a headless Blender (skipped without Blender or CGAL's meshes).
if(TARGET blender_addon)
  add_test(NAME blender_addon
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/blender_test.sh $<TARGET_FILE:poisson_segment>
                   ${CMAKE_BINARY_DIR}/blender/poisson_segmentation_addon.zip "${CGAL_EXT_SAMPLE_MESH_DIR}")
  set_tests_properties(blender_addon PROPERTIES SKIP_RETURN_CODE 77)
endif()
