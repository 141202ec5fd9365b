// SPDX-License-Identifier: GPL-3.0-or-later
// The checked readers of the tools: a file's bytes as a polygon soup, or the reason it is not one.

#ifndef CGAL_EXT_TOOLS_MESH_READERS_H
#define CGAL_EXT_TOOLS_MESH_READERS_H

#include <tools/reader_types.h>

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace tools {

/// An empty string when the PLY header in `is` is well formed and its element counts fit in
/// `size` bytes (every element takes at least 2), else the reason. The rules were made for
/// CGAL 5.5's PLY reader, which indexes past its element list on a `property` line before any
/// `element` line, dereferences null on vertex coordinates that are not float or double (both
/// found by the fuzzer) and allocates what the header announces; `read_ply()` replaced it and
/// keeps them, so that a file refused before is refused with the same reason. Reads the header
/// only; the caller rewinds the stream.
std::string ply_header_problem(std::istream& is, std::uintmax_t size);

/// Reads an ASCII OFF file ([ST][C][N][4]OFF, comments, colours and normals ignored) into a
/// polygon soup; returns the reason on malformed input, "binary" for OFF BINARY (left to CGAL).
/// Our own reader because CGAL 5.5's OFF scanner, fed mutated files, reads past a colour
/// buffer, sizes a face by an unchecked count and converts negative indices out of range (all
/// found by the fuzzer).
std::string read_ascii_off(std::string_view data, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons);
std::string read_ascii_off(std::istream& is, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons, std::uintmax_t size);

/// Reads an OBJ file into a polygon soup: `v` lines (the first three numbers) and `f` lines
/// (`v`, `v/vt`, `v//vn`, `v/vt/vn`; negative indices count back from the last vertex read), one
/// pass over one buffer; every other statement is ignored. Returns "" or the reason (a vertex
/// short of coordinates, a token that is not a number or an index, index 0, a relative index
/// before the first vertex). CGAL's `read_OBJ`, which it replaced, gives the same soup on files it
/// reads, and refused files with statements it does not know (`l`, for one).
std::string read_ascii_obj(std::string_view data, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons);
std::string read_ascii_obj(std::istream& is, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons, std::uintmax_t size);

/// Reads a polygon soup in `format` ("off", "obj", "ply" or "stl") from the file's bytes `data`
/// into `points` and `polygons`; returns "" or the reason. ASCII OFF is
/// read by `read_ascii_off()`, OBJ by `read_ascii_obj()`, PLY by `read_ply()` once
/// `ply_header_problem()` accepts its header, STL by `read_stl()`, binary OFF by CGAL's reader.
std::string read_polygon_soup(std::string_view data, const std::string& format, std::vector<Point>& points,
                              std::vector<std::vector<std::size_t>>& polygons);
/// The same for the first `size` bytes of `is` (read into one buffer).
std::string read_polygon_soup(std::istream& is, const std::string& format, std::uintmax_t size,
                              std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons);

} // namespace tools

#endif // CGAL_EXT_TOOLS_MESH_READERS_H
