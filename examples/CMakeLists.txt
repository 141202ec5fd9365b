# One small program per stage; each runs on CGAL's elephant when given no mesh.
if(CGAL_EXT_SAMPLE_MESH_DIR)
  set(_default_mesh "${CGAL_EXT_SAMPLE_MESH_DIR}/elephant.off")
else()
  set(_default_mesh "elephant.off")
endif()
foreach(example voxelize_mesh poisson_potential shape_signature coarse_decomposition refine_boundaries poisson_segmentation compare_with_sdf
        segment_polyhedron segment_with_point_map)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL_ext::CGAL_ext) # installed headers only: each can be copied out
  target_compile_definitions(${example} PRIVATE CGAL_EXT_DEFAULT_MESH="${_default_mesh}")
endforeach()

# Every example must run on its default mesh (the tests' ctest run includes them).
if(CGAL_EXT_SAMPLE_MESH_DIR AND CGAL_EXT_BUILD_TESTS)
  set(_scratch "${CMAKE_BINARY_DIR}/example-output")
  file(MAKE_DIRECTORY "${_scratch}")
  foreach(example voxelize_mesh poisson_potential shape_signature coarse_decomposition refine_boundaries poisson_segmentation compare_with_sdf
          segment_polyhedron segment_with_point_map)
    add_test(NAME example_${example} COMMAND ${example} WORKING_DIRECTORY "${_scratch}")
  endforeach()
  set_tests_properties(example_poisson_potential PROPERTIES PASS_REGULAR_EXPRESSION "wrote potential.ply")
  set_tests_properties(example_shape_signature PROPERTIES PASS_REGULAR_EXPRESSION "wrote signature.ply")
  set_tests_properties(example_refine_boundaries PROPERTIES PASS_REGULAR_EXPRESSION "refined: [0-9]+ parts")
  set_tests_properties(example_poisson_segmentation PROPERTIES PASS_REGULAR_EXPRESSION "[0-9]+ parts")
  set_tests_properties(example_compare_with_sdf PROPERTIES PASS_REGULAR_EXPRESSION "SDF takes")
  set_tests_properties(example_segment_polyhedron PROPERTIES PASS_REGULAR_EXPRESSION "Polyhedron_3: [0-9]+ faces, [0-9]+ parts")
  set_tests_properties(example_segment_with_point_map PROPERTIES PASS_REGULAR_EXPRESSION "through a vertex_point_map: [0-9]+ parts")
endif()
