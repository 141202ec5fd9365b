# The Python module poisson_segmentation (pybind11): built when pybind11 and Python's headers are
# found (Debian: pybind11-dev python3-dev), unless CGAL_EXT_BUILD_PYTHON is OFF.
option(CGAL_EXT_BUILD_PYTHON "Build the Python module poisson_segmentation (needs pybind11)" ON)
if(NOT CGAL_EXT_BUILD_PYTHON)
  return()
endif()
# CMake's FindPython first: pybind11's own search stops the configuration when an interpreter
# on the PATH is broken, where this one only says it found none.
# The interpreter whose NumPy the module and its tests use: the first python3 on the PATH (a
# venv, pyenv) may have none where the system's has it.
if(NOT DEFINED Python_EXECUTABLE)
  foreach(candidate python3 /usr/bin/python3)
    find_program(python_candidate NAMES ${candidate} NO_CACHE)
    if(python_candidate)
      execute_process(COMMAND ${python_candidate} -c "import numpy" RESULT_VARIABLE no_numpy OUTPUT_QUIET ERROR_QUIET)
      if(no_numpy EQUAL 0)
        set(Python_EXECUTABLE ${python_candidate})
        break()
      endif()
    endif()
    unset(python_candidate)
  endforeach()
endif()
find_package(Python 3.7 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT pybind11_FOUND)
  message(STATUS "CGAL_ext: no pybind11 or no Python headers: the Python module is not built")
  return()
endif()
# Where `python3` looks for modules: Debian's python3 in /usr/lib/python3/dist-packages (so the
# .deb, installed under /usr, is found), any other in its versioned site-packages under the
# prefix (then add that to PYTHONPATH).
if(Python_SITEARCH MATCHES "/lib/python3/dist-packages$")
  set(default_python_dir "lib/python3/dist-packages")
else()
  set(default_python_dir "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages")
endif()
set(CGAL_EXT_PYTHON_INSTALL_DIR "${default_python_dir}" CACHE STRING "Install folder of the Python module, under the prefix")

set_target_properties(CGAL_ext_tools PROPERTIES POSITION_INDEPENDENT_CODE ON)
# NO_EXTRAS: no link-time optimization (a minute of serial linking for nothing measurable)
# The package build/python/poisson_segmentation: its Python files and the compiled _native.
pybind11_add_module(poisson_segmentation_python MODULE NO_EXTRAS poisson_segmentation_module.cpp)
set(package_dir ${CMAKE_BINARY_DIR}/python/poisson_segmentation)
set_target_properties(poisson_segmentation_python PROPERTIES OUTPUT_NAME _native LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(poisson_segmentation_python PRIVATE CGAL_ext_tools)
target_compile_definitions(poisson_segmentation_python PRIVATE CGAL_EXT_VERSION_STRING="${PROJECT_VERSION}")
set(CGAL_EXT_PYTHON_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/poisson_segmentation/__init__.py
                            ${CMAKE_CURRENT_SOURCE_DIR}/poisson_segmentation/batch.py
    CACHE INTERNAL "the package's Python files")
foreach(file ${CGAL_EXT_PYTHON_SOURCES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()
install(TARGETS poisson_segmentation_python LIBRARY DESTINATION ${CGAL_EXT_PYTHON_INSTALL_DIR}/poisson_segmentation
        COMPONENT python)
install(FILES ${CGAL_EXT_PYTHON_SOURCES} DESTINATION ${CGAL_EXT_PYTHON_INSTALL_DIR}/poisson_segmentation COMPONENT python)
set(CGAL_EXT_PYTHON_EXECUTABLE "${Python_EXECUTABLE}" CACHE INTERNAL "the interpreter the module is built for")
set(CGAL_EXT_PYTHON_VERSION_MINOR "${Python_VERSION_MINOR}" CACHE INTERNAL "its minor version (the package's dependency)")
