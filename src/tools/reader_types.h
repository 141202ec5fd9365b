// SPDX-License-Identifier: GPL-3.0-or-later
// What every mesh reader shares: the point type of the soups they fill and the number parser.

#ifndef CGAL_EXT_TOOLS_READER_TYPES_H
#define CGAL_EXT_TOOLS_READER_TYPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <string_view>

namespace tools {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

/// Whether the whole of `w` is a number, read into `x` as strtod would (+-inf beyond the range
/// of a double), but locale-free and without a copy.
bool parse_number(std::string_view w, double& x);

} // namespace tools

#endif // CGAL_EXT_TOOLS_READER_TYPES_H
