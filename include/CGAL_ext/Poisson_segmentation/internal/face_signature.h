// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3 (paper Eq. 6): the Poisson signature of each face from the voxel potential.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_FACE_SIGNATURE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_FACE_SIGNATURE_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>

#include <algorithm>
#include <array>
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

/// The face signature w_i of Eq. 6: the mean of the vertex signatures over the face's vertices.
inline std::vector<double> face_signature(const Mesh_geometry& geometry, const std::vector<double>& vertex_values)
{
  std::vector<double> result(geometry.faces.size(), 0.0);
  for(std::size_t f = 0; f < geometry.faces.size(); ++f) {
    const auto& ids = geometry.faces[f];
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
