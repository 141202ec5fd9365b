// SPDX-License-Identifier: GPL-3.0-or-later
// Where the decomposition starts: the core face (paper Eq. 10), or a choice robust to the
// signature's spikes at concave junctions.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_CORE_FACE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_CORE_FACE_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The face of maximum signature among the faces with `in_component[f]` (lowest index on ties);
/// the number of faces when there is none.
inline std::size_t max_signature_face(const std::vector<double>& signature, const std::vector<char>& in_component)
{
  std::size_t core = signature.size();
  for(std::size_t f = 0; f < signature.size(); ++f)
    if(in_component[f] && (core == signature.size() || signature[f] > signature[core])) core = f;
  return core;
}

/// The 6-connected regions of the inside voxels, each with its deepest voxel (maximum of U):
/// computed once, so that the core faces of many components cost nothing per voxel.
struct Voxel_regions
{
  std::vector<int> region;          ///< per voxel, -1 outside
  std::vector<std::size_t> deepest; ///< per region, its voxel of maximum U (the lowest index on ties)
};

inline Voxel_regions voxel_regions(const Voxel_grid& grid, const std::vector<double>& potential)
{
  Voxel_regions r;
  r.region.assign(grid.number_of_voxels(), -1);
  const std::size_t nx = static_cast<std::size_t>(grid.size(0)), nxy = nx * static_cast<std::size_t>(grid.size(1));
  const std::size_t step[3] = {1, nx, nxy};
  std::vector<std::size_t> stack;
  for(std::size_t start = 0; start < grid.number_of_voxels(); ++start) {
    if(!grid.is_inside(start) || r.region[start] >= 0) continue;
    const int id = static_cast<int>(r.deepest.size());
    std::size_t deepest = start;
    r.region[start] = id;
    stack.assign(1, start);
    while(!stack.empty()) {
      const std::size_t x = stack.back();
      stack.pop_back();
      if(potential[x] > potential[deepest] || (potential[x] == potential[deepest] && x < deepest)) deepest = x;
      const std::size_t coord[3] = {x % nx, (x / nx) % static_cast<std::size_t>(grid.size(1)), x / nxy};
      for(int a = 0; a < 3; ++a) {
        // Inside voxels never touch the grid's border (it has a margin), but stay safe.
        if(coord[a] > 0 && grid.is_inside(x - step[a]) && r.region[x - step[a]] < 0) {
          r.region[x - step[a]] = id;
          stack.push_back(x - step[a]);
        }
        if(coord[a] + 1 < static_cast<std::size_t>(grid.size(a)) && grid.is_inside(x + step[a]) &&
           r.region[x + step[a]] < 0) {
          r.region[x + step[a]] = id;
          stack.push_back(x + step[a]);
        }
      }
    }
    r.deepest.push_back(deepest);
  }
  return r;
}

/// Where the decomposition of a component starts: the face nearest (by centroid) to the deepest
/// inside voxel of the voxel region that the component's maximum-signature face reads its
/// signature from, and the core region: the faces whose centroids are within (1 + `slack`) times
/// that face's distance from the voxel (none when `slack` is 0). Falls back to the
/// maximum-signature face, with no region, when no inside voxel is in reach.
struct Core_choice
{
  std::size_t face;
  std::vector<std::size_t> region;
};

inline Core_choice deepest_voxel_core(const Dual_graph& d, const Mesh_geometry& geometry, const Voxel_grid& grid,
                                      const std::vector<double>& potential, const Voxel_regions& regions, int ring,
                                      const std::vector<double>& signature, const std::vector<char>& in_component,
                                      double slack = 0)
{
  Core_choice c{max_signature_face(signature, in_component), {}};
  if(c.face == signature.size()) return c;
  // The inside voxel of highest U around the fallback face's vertices: a voxel of the right body.
  std::size_t seed = grid.number_of_voxels();
  for(std::size_t v : geometry.faces[c.face])
    grid.for_each_voxel_near(geometry.points[v], ring, [&](std::size_t x) {
      if(grid.is_inside(x) && (seed == grid.number_of_voxels() || potential[x] > potential[seed])) seed = x;
    });
  if(seed == grid.number_of_voxels()) return c;
  const std::size_t deepest = regions.deepest[static_cast<std::size_t>(regions.region[seed])];
  const std::size_t nx = static_cast<std::size_t>(grid.size(0)), nxy = nx * static_cast<std::size_t>(grid.size(1));
  const std::array<double, 3> p = {{grid.centre(0, static_cast<int>(deepest % nx)),
                                    grid.centre(1, static_cast<int>((deepest / nx) % static_cast<std::size_t>(grid.size(1)))),
                                    grid.centre(2, static_cast<int>(deepest / nxy))}};
  auto squared_distance = [&](std::size_t f) {
    const auto q = sub(d.centroid[f], p);
    return dot3(q, q);
  };
  double best = std::numeric_limits<double>::infinity();
  for(std::size_t f = 0; f < d.number_of_faces(); ++f) {
    if(!in_component[f]) continue;
    const double s = squared_distance(f);
    if(s < best) {
      best = s;
      c.face = f;
    }
  }
  if(slack > 0)
    for(std::size_t f = 0; f < d.number_of_faces(); ++f)
      if(in_component[f] && squared_distance(f) <= best * (1 + slack) * (1 + slack)) c.region.push_back(f);
  return c;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_CORE_FACE_H
