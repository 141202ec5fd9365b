// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 (paper 4.2): which voxel centres lie inside the mesh, by three independent methods.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_VOXELIZERS_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_VOXELIZERS_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/internal/aabb_tree.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL_ext {
namespace internal {

using Voxelizer_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// A triangle projected along `axis` onto the plane of the two other axes (u, v), with its
// vertices ordered counterclockwise there and their depths along `axis`.
struct Projected_triangle
{
  std::array<double, 3> u, v, depth;
  bool degenerate; // the triangle is parallel to the axis: its projection has no area
  int facing;      // +1 when its normal points along +axis (a ray along +axis leaves there), else -1
  int axis;
  std::array<std::size_t, 3> vertices; // as given, before the counterclockwise reordering

  Projected_triangle(const Mesh_geometry& g, const std::array<std::size_t, 3>& t, int projection_axis)
    : axis(projection_axis), vertices(t)
  {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    for(int i = 0; i < 3; ++i) {
      u[i] = g.points[t[i]][a];
      v[i] = g.points[t[i]][b];
      depth[i] = g.points[t[i]][axis];
    }
    const CGAL::Orientation o = orientation_at(0, 1, 2);
    degenerate = (o == CGAL::COLLINEAR);
    facing = o == CGAL::NEGATIVE ? -1 : 1;
    if(o == CGAL::NEGATIVE) {
      std::swap(u[1], u[2]);
      std::swap(v[1], v[2]);
      std::swap(depth[1], depth[2]);
    }
  }

  // Exact orientation of three projected vertices.
  CGAL::Orientation orientation_at(int i, int j, int k) const
  {
    using P = Voxelizer_kernel::Point_2;
    return CGAL::orientation(P(u[i], v[i]), P(u[j], v[j]), P(u[k], v[k]));
  }

  // Whether (pu, pv) is covered under the top-left rule: a point on an edge shared by two
  // triangles that lie on both sides of it belongs to exactly one of them, so a ray through an
  // edge or a vertex is counted once and ray parity stays exact without perturbing the ray.
  bool covers_half_open(double pu, double pv) const
  {
    using P = Voxelizer_kernel::Point_2;
    const P p(pu, pv);
    for(int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      const CGAL::Orientation o = CGAL::orientation(P(u[i], v[i]), P(u[j], v[j]), p);
      if(o == CGAL::NEGATIVE) return false;
      if(o == CGAL::COLLINEAR) {
        // The sign of a difference of doubles is exact.
        const double du = u[j] - u[i], dv = v[j] - v[i];
        const bool top_left = dv < 0 || (dv == 0 && du < 0);
        if(!top_left) return false;
      }
    }
    return true;
  }

  // Whether (pu, pv) lies in the closed triangle.
  bool covers_closed(double pu, double pv) const
  {
    using P = Voxelizer_kernel::Point_2;
    const P p(pu, pv);
    for(int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if(CGAL::orientation(P(u[i], v[i]), P(u[j], v[j]), p) == CGAL::NEGATIVE) return false;
    }
    return true;
  }

  // Exactly whether point p lies beyond the triangle's plane along +axis: the sign of
  // orient3d(a, b, c, p) equals that of the normal's axis component (the sign of the projected
  // orientation of a, b, c as given). A point on the plane is not beyond it.
  bool is_beyond(const Mesh_geometry& g, const std::array<double, 3>& p) const
  {
    using K = Voxelizer_kernel;
    auto point = [&g](std::size_t i) { return K::Point_3(g.points[i][0], g.points[i][1], g.points[i][2]); };
    const CGAL::Orientation side = CGAL::orientation(point(vertices[0]), point(vertices[1]), point(vertices[2]),
                                                     K::Point_3(p[0], p[1], p[2]));
    if(side == CGAL::COPLANAR) return false;
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    using P = K::Point_2;
    auto q = [&](std::size_t i) { return P(g.points[vertices[i]][a], g.points[vertices[i]][b]); };
    return side == CGAL::orientation(q(0), q(1), q(2));
  }

  // Depth along the axis of the triangle's plane at (pu, pv), by barycentric interpolation.
  double depth_at(double pu, double pv) const
  {
    double w[3];
    double sum = 0;
    for(int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3, k = (i + 2) % 3;
      w[i] = (u[j] - pu) * (v[k] - pv) - (u[k] - pu) * (v[j] - pv);
      sum += w[i];
    }
    if(sum == 0) return (depth[0] + depth[1] + depth[2]) / 3;
    return (w[0] * depth[0] + w[1] * depth[1] + w[2] * depth[2]) / sum;
  }
};

// A grid column's line along x, at (y, z), as a query of the AABB tree.
struct Column_query
{
  double y, z;
};

// Collects the primitives whose box the column's line meets: two comparisons per node, where a
// `CGAL::Ray_3` query would evaluate a filtered ray-box predicate. The box test is exact in
// doubles; the caller's exact projected test decides each candidate.
template <typename Primitive>
struct Column_traversal
{
  std::vector<typename Primitive::Id>* hits;
  constexpr bool go_further() const { return true; }
  void intersection(const Column_query&, const Primitive& primitive) const { hits->push_back(primitive.id()); }
  template <typename Node>
  bool do_intersect(const Column_query& q, const Node& node) const
  {
    const CGAL::Bbox_3& b = node.bbox();
    return b.ymin() <= q.y && q.y <= b.ymax() && b.zmin() <= q.z && q.z <= b.zmax();
  }
};

// Whether a centre of the grid's voxels along `axis` lies in [lo, hi].
inline bool has_centre_within(const Voxel_grid& grid, int axis, double lo, double hi)
{
  const double h = grid.voxel_size();
  // The first centre at or above lo, found from a guess one voxel low (rounding).
  int i = (std::max)(0, static_cast<int>(std::floor((lo - grid.origin()[axis]) / h - 0.5)) - 1);
  if(!(i < grid.size(axis))) return false;
  while(i < grid.size(axis) && grid.centre(axis, i) < lo) ++i;
  return i < grid.size(axis) && grid.centre(axis, i) <= hi;
}

/// Marks the voxels of `grid` whose centre is inside the closed surface made of `triangles`:
/// one line along x per grid column, its crossings collected with one `CGAL::AABB_tree` of the
/// triangles whose projected box holds a column's centre (the others meet no column: on a fine
/// mesh that is most of them), each candidate tested exactly in projection under the top-left
/// rule and sorted; a centre is inside when the winding number there, the signed count of the
/// crossings before it, is not 0. On a closed surface without self-intersections this is ray
/// parity; where shells overlap or a surface passes through itself, the union of what they
/// enclose is inside, and the orientation (outward or inward) does not matter. A column whose
/// crossings do not sum to 0 crosses an open surface: its last crossing is ignored.
inline void voxelize_by_ray_parity(const Mesh_geometry& geometry,
                                   const std::vector<std::array<std::size_t, 3>>& triangles,
                                   Voxel_grid& grid, unsigned threads = 1)
{
  using K = Voxelizer_kernel;
  using Triangle_list = std::vector<K::Triangle_3>;
  using Primitive = AABB_triangle_primitive<K, Triangle_list::const_iterator>;
  using Tree = CGAL::AABB_tree<AABB_traits<K, Primitive>>;

  const int axis = 0;
  const std::vector<Projected_triangle> projected = concatenate_ranges<Projected_triangle>(
      triangles.size(), threads, 20000, [&](std::size_t begin, std::size_t end, std::vector<Projected_triangle>& out) {
        for(std::size_t i = begin; i < end; ++i) {
          Projected_triangle pt(geometry, triangles[i], axis);
          if(pt.degenerate) continue; // parallel to the rays: never crossed, only touched
          if(!has_centre_within(grid, 1, (std::min)({pt.u[0], pt.u[1], pt.u[2]}), (std::max)({pt.u[0], pt.u[1], pt.u[2]})) ||
             !has_centre_within(grid, 2, (std::min)({pt.v[0], pt.v[1], pt.v[2]}), (std::max)({pt.v[0], pt.v[1], pt.v[2]})))
            continue;
          out.push_back(pt);
        }
      });
  Triangle_list tree_triangles;
  tree_triangles.reserve(projected.size());
  for(const Projected_triangle& pt : projected) {
    const auto& p = geometry.points;
    const auto& t = pt.vertices;
    tree_triangles.emplace_back(K::Point_3(p[t[0]][0], p[t[0]][1], p[t[0]][2]),
                                K::Point_3(p[t[1]][0], p[t[1]][1], p[t[1]][2]),
                                K::Point_3(p[t[2]][0], p[t[2]][1], p[t[2]][2]));
  }
  std::fill(grid.inside_flags().begin(), grid.inside_flags().end(), 0);
  if(tree_triangles.empty()) return;
  Tree tree(tree_triangles.begin(), tree_triangles.end());
  tree.build(); // now, not lazily under a lock by the first query of each thread

  const int nx = grid.size(0), ny = grid.size(1), nz = grid.size(2);
  // Interpolated depths are inexact: a voxel centre this close to one is decided exactly.
  const double tie = 1e-6 * grid.voxel_size();
  // Columns are independent and write their own voxels.
  for_each_range(static_cast<std::size_t>(ny) * nz, threads, 64, [&](std::size_t begin, std::size_t end, std::size_t) {
    std::vector<Triangle_list::const_iterator> hit_primitives;
    Column_traversal<Primitive> traversal{&hit_primitives};
    std::vector<std::pair<double, std::size_t>> crossings; // depth, triangle
    for(std::size_t column = begin; column < end; ++column) {
      const int j = static_cast<int>(column % static_cast<std::size_t>(ny)), k = static_cast<int>(column / static_cast<std::size_t>(ny));
      const double y = grid.centre(1, j), z = grid.centre(2, k);
      hit_primitives.clear();
      crossings.clear();
      tree.traversal(Column_query{y, z}, traversal);
      for(auto it : hit_primitives) {
        const std::size_t t = static_cast<std::size_t>(it - tree_triangles.cbegin());
        if(projected[t].covers_half_open(y, z)) crossings.emplace_back(projected[t].depth_at(y, z), t);
      }
      if(crossings.size() < 2) continue;
      std::sort(crossings.begin(), crossings.end());
      int total = 0;
      for(const auto& crossing : crossings) total -= projected[crossing.second].facing;
      const std::size_t counted = total == 0 ? crossings.size() : crossings.size() - 1;
      std::size_t c = 0;
      int winding = 0;
      for(int i = 0; i < nx; ++i) {
        const double x = grid.centre(0, i);
        auto passed = [&](const std::pair<double, std::size_t>& crossing) {
          if(crossing.first < x - tie) return true;
          if(crossing.first > x + tie) return false;
          return projected[crossing.second].is_beyond(geometry, {{x, y, z}});
        };
        for(; c < counted && passed(crossings[c]); ++c) winding -= projected[crossings[c].second].facing;
        if(winding != 0 && c < counted) grid.set_inside(grid.index(i, j, k), true);
      }
    }
  });
}

/// The paper's voxelizer (Karabassi et al. 1999, paper Eq. 5): depth buffers along x, y and z
/// hold, per grid column, the first and last surface crossing; a voxel is inside when its centre
/// lies within the crossings of all three of its columns. Software rasterization, independent of
/// the AABB tree. Exact on convex shapes; fills concavities that none of the axes sees.
inline void voxelize_by_z_buffer(const Mesh_geometry& geometry,
                                 const std::vector<std::array<std::size_t, 3>>& triangles,
                                 Voxel_grid& grid)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double h = grid.voxel_size();
  std::array<std::vector<double>, 3> first, last;
  for(int axis = 0; axis < 3; ++axis) {
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const int na = grid.size(a), nb = grid.size(b);
    first[axis].assign(static_cast<std::size_t>(na) * nb, inf);
    last[axis].assign(static_cast<std::size_t>(na) * nb, -inf);
    for(const auto& t : triangles) {
      const Projected_triangle pt(geometry, t, axis);
      if(pt.degenerate) continue;
      const double umin = (std::min)({pt.u[0], pt.u[1], pt.u[2]}), umax = (std::max)({pt.u[0], pt.u[1], pt.u[2]});
      const double vmin = (std::min)({pt.v[0], pt.v[1], pt.v[2]}), vmax = (std::max)({pt.v[0], pt.v[1], pt.v[2]});
      // Columns whose centre may fall in the projected box.
      const int i0 = (std::max)(0, static_cast<int>(std::ceil((umin - grid.origin()[a]) / h - 0.5)));
      const int i1 = (std::min)(na - 1, static_cast<int>(std::floor((umax - grid.origin()[a]) / h - 0.5)));
      const int j0 = (std::max)(0, static_cast<int>(std::ceil((vmin - grid.origin()[b]) / h - 0.5)));
      const int j1 = (std::min)(nb - 1, static_cast<int>(std::floor((vmax - grid.origin()[b]) / h - 0.5)));
      for(int j = j0; j <= j1; ++j)
        for(int i = i0; i <= i1; ++i) {
          const double pu = grid.centre(a, i), pv = grid.centre(b, j);
          if(!pt.covers_closed(pu, pv)) continue;
          const double d = pt.depth_at(pu, pv);
          const std::size_t c = static_cast<std::size_t>(i) + static_cast<std::size_t>(na) * j;
          first[axis][c] = (std::min)(first[axis][c], d);
          last[axis][c] = (std::max)(last[axis][c], d);
        }
    }
  }
  const int nx = grid.size(0), ny = grid.size(1), nz = grid.size(2);
  for(int k = 0; k < nz; ++k)
    for(int j = 0; j < ny; ++j)
      for(int i = 0; i < nx; ++i) {
        const double x = grid.centre(0, i), y = grid.centre(1, j), z = grid.centre(2, k);
        // Column of axis x is indexed (y, z), of y (z, x), of z (x, y).
        const std::size_t cx = static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * k;
        const std::size_t cy = static_cast<std::size_t>(k) + static_cast<std::size_t>(nz) * i;
        const std::size_t cz = static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * j;
        const bool inside = first[0][cx] <= x && x <= last[0][cx] && first[1][cy] <= y && y <= last[1][cy] &&
                            first[2][cz] <= z && z <= last[2][cz];
        grid.set_inside(grid.index(i, j, k), inside);
      }
}

// The oracle's loop, with the mesh's geometry already read (for its bounding box).
template <typename TriangleMesh, typename NamedParameters>
void voxelize_by_side_of_triangle_mesh(const TriangleMesh& tm, const Mesh_geometry& geometry, Voxel_grid& grid,
                                       const NamedParameters& np)
{
  using GT = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using VPM = typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;
  if(!CGAL::is_triangle_mesh(tm))
    throw Invalid_input_error("Side_of_triangle_mesh needs a triangle mesh");
  const GT gt = geom_traits_of<TriangleMesh>(np);
  const VPM vpm = vertex_point_map_of(tm, np);
  CGAL::Side_of_triangle_mesh<TriangleMesh, GT, VPM> side(tm, vpm, gt);
  std::fill(grid.inside_flags().begin(), grid.inside_flags().end(), 0);
  for(int k = 0; k < grid.size(2); ++k)
    for(int j = 0; j < grid.size(1); ++j)
      for(int i = 0; i < grid.size(0); ++i) {
        const double x = grid.centre(0, i), y = grid.centre(1, j), z = grid.centre(2, k);
        if(x < geometry.lo[0] || x > geometry.hi[0] || y < geometry.lo[1] || y > geometry.hi[1] ||
           z < geometry.lo[2] || z > geometry.hi[2])
          continue;
        // The grid lies in the geometry's frame; the mesh is queried in its own coordinates.
        const std::array<double, 3> p = geometry.to_mesh_coordinates({{x, y, z}});
        if(side(typename GT::Point_3(p[0], p[1], p[2])) == CGAL::ON_BOUNDED_SIDE)
          grid.set_inside(grid.index(i, j, k), true);
      }
}

// Marks the inside voxels of `grid` with the chosen method.
template <typename TriangleMesh, typename NamedParameters>
void voxelize_with(Voxelizer method, const TriangleMesh& tm, const Mesh_geometry& geometry, Voxel_grid& grid,
                   const NamedParameters& np, unsigned threads = 1)
{
  switch(method) {
  case Voxelizer::AABB_RAY_PARITY:
    voxelize_by_ray_parity(geometry, geometry.closed_triangles(), grid, threads);
    break;
  case Voxelizer::Z_BUFFER:
    voxelize_by_z_buffer(geometry, geometry.closed_triangles(), grid);
    break;
  case Voxelizer::SIDE_OF_TRIANGLE_MESH:
    if(geometry.number_of_holes > 0)
      throw Invalid_input_error("Side_of_triangle_mesh needs a closed mesh; this one has " +
                                std::to_string(geometry.number_of_holes) + " holes (use the default voxelizer)");
    voxelize_by_side_of_triangle_mesh(tm, geometry, grid, np);
    break;
  }
}

} // namespace internal

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_VOXELIZERS_H
