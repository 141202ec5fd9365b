# `cpack -G DEB` in the build folder: a Debian package of the headers, the CMake package, the
# tools and the Python module, installed under /usr, with the Debian packages it needs declared
# (those the headers need to compile against, and the tools' libraries found by dpkg-shlibdeps).
set(CPACK_PACKAGE_NAME "cgal-ext-poisson")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D mesh segmentation by the Poisson equation (CGAL_ext)")
set(CPACK_PACKAGE_DESCRIPTION "Pan, Chen and Liu (2009)'s recursive decomposition of a triangle mesh \
into parts by the Poisson equation: a header-only CGAL-style library (find_package(CGAL_ext)), the \
poisson_segment and psb_evaluate tools, and the Python module poisson_segmentation.")
set(CPACK_PACKAGE_CONTACT "CGAL_ext Poisson segmentation developers")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT) # cgal-ext-poisson_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libcgal-dev (>= 5.5), libeigen3-dev (>= 3.3), libboost-graph-dev (>= 1.74), libgmp-dev, libmpfr-dev")
if(TARGET poisson_segmentation_python) # built for one minor version of Python
  math(EXPR next_minor "${CGAL_EXT_PYTHON_VERSION_MINOR} + 1")
  string(APPEND CPACK_DEBIAN_PACKAGE_DEPENDS
         ", python3 (>= 3.${CGAL_EXT_PYTHON_VERSION_MINOR}), python3 (<< 3.${next_minor}), python3-numpy")
endif()
include(CPack)
