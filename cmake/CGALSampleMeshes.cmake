# Unpacks CGAL's sample meshes (Debian's libcgal-demo ships them as data.tar.gz) into
# ${CMAKE_BINARY_DIR}/data/meshes at configure time. CGAL_EXT_SAMPLE_MESH_DIR is empty when the
# archive is absent; the programs that need it then skip with a message.
set(CGAL_EXT_SAMPLE_MESH_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz"
    CACHE FILEPATH "CGAL's data archive from Debian's libcgal-demo")
set(CGAL_EXT_SAMPLE_MESHES elephant.off hand.off dino.off camel.off armadillo.off cactus.off
    mushroom.off anchor.off bull.off cow.off)
set(CGAL_EXT_SAMPLE_MESH_DIR "")
if(EXISTS "${CGAL_EXT_SAMPLE_MESH_ARCHIVE}")
  set(_members "")
  foreach(m ${CGAL_EXT_SAMPLE_MESHES})
    list(APPEND _members "data/meshes/${m}")
  endforeach()
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E tar xzf "${CGAL_EXT_SAMPLE_MESH_ARCHIVE}" ${_members}
    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}"
    RESULT_VARIABLE _rc)
  if(_rc EQUAL 0 AND EXISTS "${CMAKE_BINARY_DIR}/data/meshes/elephant.off")
    set(CGAL_EXT_SAMPLE_MESH_DIR "${CMAKE_BINARY_DIR}/data/meshes")
  else()
    message(WARNING "Could not unpack CGAL's sample meshes from ${CGAL_EXT_SAMPLE_MESH_ARCHIVE}")
  endif()
else()
  message(STATUS "No ${CGAL_EXT_SAMPLE_MESH_ARCHIVE} (Debian package libcgal-demo): tests on CGAL's meshes will skip")
endif()
