// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2's boundary on the surface itself: where an inside voxel's neighbour is outside, the
// surface crosses the axis between their centres at a fraction theta of the spacing, and the
// condition U = 0 is put there instead of at the outside centre (Gibou, Fedkiw, Cheng and Kang
// 2002: the symmetric discretization, so the solvers are unchanged). With U = 0 at the outside
// centres, a voxel centre that crosses the surface changes U by a whole step; here U moves
// smoothly with the surface, and a grid shifted or scaled by a fraction of a voxel gives nearly
// the same potential.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SURFACE_BOUNDARY_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SURFACE_BOUNDARY_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>
#include <CGAL_ext/Poisson_segmentation/internal/voxelizers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The smallest fraction used: a centre this near the surface has U of about theta times its
/// neighbours', so closer crossings change nothing one can see, and the stencil stays bounded.
constexpr double min_boundary_fraction = 0.01;

/// Per inside voxel with an outside neighbour along some axis, by voxel index (ascending): the
/// sum over those neighbours of 1 / theta - 1, what the 7-point stencil's diagonal gains when
/// the neighbour's U = 0 moves from its centre to the surface, theta of the way there. A pair
/// whose segment the surface does not cross (the voxelizer decided otherwise: a ray through a
/// vertex, another method) keeps theta = 1, the condition at the centre.
inline std::vector<std::pair<std::size_t, double>>
surface_boundary_terms(const Mesh_geometry& geometry, const std::vector<std::array<std::size_t, 3>>& triangles,
                       const Voxel_grid& grid, unsigned threads = 1)
{
  const double h = grid.voxel_size();
  // Each pair's term, axis by axis, then summed per voxel: a sparse list, as a dense one would
  // cost bytes per voxel of grids that only need them per boundary voxel.
  std::vector<std::pair<std::size_t, double>> pairs;
  for(int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const int na = grid.size(a), nb = grid.size(b), n = grid.size(axis);
    // The crossings of every grid line along `axis` (through the centres in a and b): each
    // triangle's depth at each line whose point it covers, sorted by line, then by depth.
    auto line_range = [&](int along, const std::array<double, 3>& x, int& first, int& last) {
      const double lo = (std::min)({x[0], x[1], x[2]}), hi = (std::max)({x[0], x[1], x[2]});
      first = (std::max)(0, static_cast<int>(std::ceil((lo - grid.origin()[along]) / h - 0.5)));
      last = (std::min)(grid.size(along) - 1, static_cast<int>(std::floor((hi - grid.origin()[along]) / h - 0.5)));
    };
    std::vector<std::pair<std::size_t, double>> crossings; // line, depth
    for(const auto& t : triangles) {
      const Projected_triangle pt(geometry, t, axis);
      if(pt.degenerate) continue;
      int ia0, ia1, ib0, ib1;
      line_range(a, pt.u, ia0, ia1);
      line_range(b, pt.v, ib0, ib1);
      for(int ib = ib0; ib <= ib1; ++ib)
        for(int ia = ia0; ia <= ia1; ++ia) {
          const double u = grid.centre(a, ia), v = grid.centre(b, ib);
          if(pt.covers_closed(u, v))
            crossings.emplace_back(static_cast<std::size_t>(ia) + static_cast<std::size_t>(na) * ib, pt.depth_at(u, v));
        }
    }
    std::sort(crossings.begin(), crossings.end());
    std::vector<std::size_t> offset(static_cast<std::size_t>(na) * nb + 1, 0);
    std::vector<double> depth(crossings.size());
    for(std::size_t c = 0; c < crossings.size(); ++c) {
      ++offset[crossings[c].first + 1];
      depth[c] = crossings[c].second;
    }
    for(std::size_t l = 0; l + 1 < offset.size(); ++l) offset[l + 1] += offset[l];
    // Each line's inside centres next to an outside one take the crossing nearest them between
    // the two. Lines are independent; their terms are gathered in the lines' order.
    const auto terms = concatenate_ranges<std::pair<std::size_t, double>>(
        static_cast<std::size_t>(na) * nb, threads, 256,
        [&](std::size_t begin, std::size_t end, std::vector<std::pair<std::size_t, double>>& out) {
      std::array<int, 3> c;
      auto voxel = [&](int i) {
        c[axis] = i;
        return grid.index(c[0], c[1], c[2]);
      };
      for(std::size_t line = begin; line < end; ++line) {
        const double* first = depth.data() + offset[line];
        const double* last = depth.data() + offset[line + 1];
        if(first == last) continue;
        c[a] = static_cast<int>(line % static_cast<std::size_t>(na));
        c[b] = static_cast<int>(line / static_cast<std::size_t>(na));
        for(int i = 0; i < n; ++i) {
          const std::size_t v = voxel(i);
          if(!grid.is_inside(v)) continue;
          const double x = grid.centre(axis, i);
          for(int d = -1; d <= 1; d += 2) {
            const int j = i + d;
            if(j >= 0 && j < n && grid.is_inside(voxel(j))) continue;
            double nearest = h;
            if(d > 0) {
              const double* k = std::lower_bound(first, last, x);
              if(k != last && *k - x < nearest) nearest = *k - x;
            } else {
              const double* k = std::upper_bound(first, last, x);
              if(k != first && x - *(k - 1) < nearest) nearest = x - *(k - 1);
            }
            const double theta = (std::max)(min_boundary_fraction, nearest / h);
            if(theta < 1) out.emplace_back(v, 1 / theta - 1); // 1: the condition at the centre
          }
        }
      }
    });
    pairs.insert(pairs.end(), terms.begin(), terms.end());
  }
  // By voxel, each voxel's terms in the order made (axis by axis), so that their sum is the same
  // for any number of threads.
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const std::pair<std::size_t, double>& x, const std::pair<std::size_t, double>& y) { return x.first < y.first; });
  std::vector<std::pair<std::size_t, double>> summed;
  for(const auto& p : pairs) {
    if(!summed.empty() && summed.back().first == p.first) summed.back().second += p.second;
    else summed.push_back(p);
  }
  return summed;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SURFACE_BOUNDARY_H
