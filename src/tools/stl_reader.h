// SPDX-License-Identifier: GPL-3.0-or-later
// The tools' STL reader: binary or ASCII in one pass over the file's bytes.

#ifndef CGAL_EXT_TOOLS_STL_READER_H
#define CGAL_EXT_TOOLS_STL_READER_H

#include <tools/reader_types.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace tools {

/// Reads the STL file `data` (all its bytes) into a polygon soup, as CGAL's `read_STL` does:
/// ASCII when it starts with the word `solid` (binary if that fails), binary otherwise (ASCII if
/// that fails); equal points (exactly, 0 and -0 alike) merged into the first of them, in order
/// of appearance. Returns "" or the reason: a binary file shorter than its triangle count says,
/// an ASCII facet without three vertices, a token that is not a number, a solid left open.
std::string read_stl(std::string_view data, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons);

} // namespace tools

#endif // CGAL_EXT_TOOLS_STL_READER_H
