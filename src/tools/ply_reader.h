// SPDX-License-Identifier: GPL-3.0-or-later
// The tools' PLY reader: ASCII and binary (either byte order) in one pass over the file's bytes.

#ifndef CGAL_EXT_TOOLS_PLY_READER_H
#define CGAL_EXT_TOOLS_PLY_READER_H

#include <tools/reader_types.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace tools {

/// Reads the PLY file `data` (all its bytes; a header that `ply_header_problem()` accepted) into
/// a polygon soup: the x, y, z of the element `vertex` (or `vertices`) and the list
/// `vertex_indices` (or `vertex_index`) of the element `face` (or `faces`), as CGAL's `read_PLY`
/// takes them; other elements and properties are read past. Returns "" or the reason: a row cut
/// short, a token that is not a number, a list longer than the rest of the file (refused before
/// anything is allocated for it), a negative vertex index.
std::string read_ply(std::string_view data, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons);

} // namespace tools

#endif // CGAL_EXT_TOOLS_PLY_READER_H
