// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3 (paper Eq. 6): the Poisson signature of each face from the voxel potential.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_FACE_SIGNATURE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_FACE_SIGNATURE_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The maximum of `potential` over the k-ring voxels (k = `ring`) around each point. A vertex
/// lies on the surface, so its own voxel is often outside (U = 0); the maximum reaches into the
/// interior. A point with no inside voxel in reach gets 0.
inline std::vector<double> vertex_signature(const std::vector<std::array<double, 3>>& points, const Voxel_grid& grid,
                                            const std::vector<double>& potential, int ring)
{
  std::vector<double> result(points.size(), 0.0);
  for(std::size_t v = 0; v < points.size(); ++v) {
    double m = 0;
    grid.for_each_voxel_near(points[v], ring, [&](std::size_t x) { m = (std::max)(m, potential[x]); });
    result[v] = m;
  }
  return result;
}

// The largest value of U interpolated trilinearly at the (n - 1)^3 samples of a block of n^3
// voxels, all at the fractions `f` of a voxel from their lower corner: along x, then y, then z.
// `Fixed_n` is n when known at compile time (the default ring), so that the loops unroll and
// vectorize (a third fewer instructions); the arithmetic is the same either way.
template <int Fixed_n>
double largest_trilinear_sample(const double* block, int block_size, const double f[3], double* along_x,
                                double* along_xy)
{
  const int n = Fixed_n > 0 ? Fixed_n : block_size, m = n - 1;
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < n; ++j)
      for(int i = 0; i < m; ++i)
        along_x[(k * n + j) * m + i] = (1 - f[0]) * block[(k * n + j) * n + i] + f[0] * block[(k * n + j) * n + i + 1];
  for(int k = 0; k < n; ++k)
    for(int j = 0; j < m; ++j)
      for(int i = 0; i < m; ++i)
        along_xy[(k * m + j) * m + i] = (1 - f[1]) * along_x[(k * n + j) * m + i] + f[1] * along_x[(k * n + j + 1) * m + i];
  double best = 0;
  for(int k = 0; k < m; ++k)
    for(int j = 0; j < m; ++j)
      for(int i = 0; i < m; ++i)
        best = (std::max)(best, (1 - f[2]) * along_xy[(k * m + j) * m + i] + f[2] * along_xy[((k + 1) * m + j) * m + i]);
  return best;
}

/// A signature that moves continuously with the points: the maximum of U, interpolated
/// trilinearly between voxel centres, at (2 ring + 2)^3 samples one voxel apart around each
/// point, reaching ring + 1/2 voxels along each axis (the k-ring of voxels reaches k to k + 1,
/// by where the point lies in its voxel). All samples of a point share its fractional position,
/// so they are interpolated axis by axis over one block of (2 ring + 3)^3 voxels.
inline std::vector<double> interpolated_vertex_signature(const std::vector<std::array<double, 3>>& points,
                                                         const Voxel_grid& grid, const std::vector<double>& potential,
                                                         int ring, unsigned threads = 1)
{
  const int n = 2 * ring + 3, m = n - 1; // voxels and samples per axis
  std::vector<double> result(points.size(), 0.0);
  for_each_range(points.size(), threads, 5000, [&](std::size_t begin, std::size_t end, std::size_t) {
  std::vector<double> block(static_cast<std::size_t>(n) * n * n), along_x(static_cast<std::size_t>(n) * n * m),
      along_xy(static_cast<std::size_t>(n) * m * m);
  for(std::size_t v = begin; v < end; ++v) {
    int first[3];
    double f[3];
    bool in_reach = true;
    for(int a = 0; a < 3; ++a) {
      const double x = (points[v][a] - grid.origin()[a]) / grid.voxel_size() - 0.5;
      // A point no face uses may lie anywhere (the grid covers the faces): beyond the grid and
      // its reach, no inside voxel, signature 0 (and no conversion of a huge x to int).
      if(!(x > -n && x < grid.size(a) + n)) {
        in_reach = false;
        break;
      }
      const double s = x - std::floor(x) - 0.5; // the samples' offset from their lower voxel, minus 1/2
      first[a] = static_cast<int>(std::floor(x)) - ring - (s >= 0 ? 0 : 1);
      f[a] = s >= 0 ? s : s + 1;
    }
    if(!in_reach) continue;
    const bool block_in_grid = first[0] >= 0 && first[1] >= 0 && first[2] >= 0 && first[0] + n <= grid.size(0) &&
                               first[1] + n <= grid.size(1) && first[2] + n <= grid.size(2);
    if(block_in_grid) { // most points: rows of the block copied as they lie in the grid
      for(int k = 0; k < n; ++k)
        for(int j = 0; j < n; ++j) {
          const double* row = &potential[grid.index(first[0], first[1] + j, first[2] + k)];
          std::copy(row, row + n, &block[static_cast<std::size_t>((k * n + j) * n)]);
        }
    } else {
      for(int k = 0; k < n; ++k)
        for(int j = 0; j < n; ++j)
          for(int i = 0; i < n; ++i) {
            const int c[3] = {first[0] + i, first[1] + j, first[2] + k};
            const bool in_grid = c[0] >= 0 && c[1] >= 0 && c[2] >= 0 && c[0] < grid.size(0) && c[1] < grid.size(1) &&
                                 c[2] < grid.size(2);
            block[static_cast<std::size_t>((k * n + j) * n + i)] = in_grid ? potential[grid.index(c[0], c[1], c[2])] : 0.0;
          }
    }
    const double best = ring == 2 ? largest_trilinear_sample<7>(block.data(), n, f, along_x.data(), along_xy.data())
                                  : largest_trilinear_sample<0>(block.data(), n, f, along_x.data(), along_xy.data());
    result[v] = best;
  }
  });
  return result;
}

/// The face signature w_i of Eq. 6: the mean of the vertex signatures over the face's vertices.
inline std::vector<double> face_signature(const Mesh_geometry& geometry, const std::vector<double>& vertex_values)
{
  std::vector<double> result(geometry.faces.size(), 0.0);
  for(std::size_t f = 0; f < geometry.faces.size(); ++f) {
    const auto ids = geometry.faces[f];
    if(ids.empty()) continue;
    double s = 0;
    for(std::size_t v : ids) s += vertex_values[v];
    result[f] = s / ids.size();
  }
  return result;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_FACE_SIGNATURE_H
