# The tools library: what the command-line tools, the benchmarks, the fuzz target and the tests
# share (reading and repairing input meshes, per-face files written as one transaction, JSON,
# the table of the library's parameters and the command lines on CLI11,
# CGAL's SDF segmentation as the comparison, generated shapes). Compiled once.
add_library(CGAL_ext_tools STATIC command_line.cpp gzip_file.cpp input_mesh.cpp json_writer.cpp mesh_readers.cpp
                                  output_files.cpp parameter_options.cpp per_face_files.cpp ply_reader.cpp
                                  sdf_segmentation.cpp stl_reader.cpp)
target_include_directories(CGAL_ext_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(ZLIB REQUIRED) # .gz meshes
find_package(CLI11 REQUIRED) # the command lines (Debian libcli11-dev)
find_package(nlohmann_json 3 REQUIRED) # JSON (Debian nlohmann-json3-dev)
target_link_libraries(CGAL_ext_tools PUBLIC CGAL_ext::CGAL_ext CLI11::CLI11 nlohmann_json::nlohmann_json PRIVATE ZLIB::ZLIB)
