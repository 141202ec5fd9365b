// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL's AABB tree under the names of the CGAL in use: CGAL 6 renamed the traits and the
// triangle primitive (`_3`) and deprecates the old headers.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_AABB_TREE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_AABB_TREE_H

#include <CGAL/AABB_tree.h>
#include <CGAL/version.h>

#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
#include <CGAL/AABB_traits_3.h>
#include <CGAL/AABB_triangle_primitive_3.h>
#else
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_triangle_primitive.h>
#endif

namespace CGAL_ext {
namespace internal {

#if CGAL_VERSION_NR >= CGAL_VERSION_NUMBER(6, 0, 0)
template <typename Kernel, typename Primitive>
using AABB_traits = CGAL::AABB_traits_3<Kernel, Primitive>;
template <typename Kernel, typename Iterator>
using AABB_triangle_primitive = CGAL::AABB_triangle_primitive_3<Kernel, Iterator>;
#else
template <typename Kernel, typename Primitive>
using AABB_traits = CGAL::AABB_traits<Kernel, Primitive>;
template <typename Kernel, typename Iterator>
using AABB_triangle_primitive = CGAL::AABB_triangle_primitive<Kernel, Iterator>;
#endif

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_AABB_TREE_H
