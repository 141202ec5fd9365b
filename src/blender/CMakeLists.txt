# The Blender add-on as a zip that Blender's preferences install (Edit > Preferences > Add-ons >
# Install): the add-on's script and the Python package inside it, build/blender/poisson_segmentation_addon.zip.
if(NOT TARGET poisson_segmentation_python)
  return()
endif()
set(addon_dir ${CMAKE_BINARY_DIR}/blender/poisson_segmentation_addon)
set(addon_zip ${CMAKE_BINARY_DIR}/blender/poisson_segmentation_addon.zip)
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/blender)
add_custom_command(
  OUTPUT ${addon_zip}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${addon_dir}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${addon_dir}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/poisson_segmentation_addon/__init__.py ${addon_dir}/
  COMMAND ${CMAKE_COMMAND} -E make_directory ${addon_dir}/poisson_segmentation
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:poisson_segmentation_python> ${CGAL_EXT_PYTHON_SOURCES}
          ${addon_dir}/poisson_segmentation/
  COMMAND ${CMAKE_COMMAND} -E tar cf ${addon_zip} --format=zip poisson_segmentation_addon
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR}/blender
  DEPENDS poisson_segmentation_python ${CGAL_EXT_PYTHON_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/poisson_segmentation_addon/__init__.py
  COMMENT "Packing the Blender add-on into ${addon_zip}")
add_custom_target(blender_addon ALL DEPENDS ${addon_zip})
