// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh's geometry read once through its vertex point map, as doubles.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_GEOMETRY_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_GEOMETRY_H

#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

inline std::array<double, 3> sub(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}};
}
inline double dot3(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

/// The vertex indices of every face in one array, face by face, 32 bits each: 16 bytes a
/// triangle with its offset, where a vector per face takes 56 (its header and a heap block).
class Face_vertex_lists
{
public:
  /// One face's vertex indices, as a read-only range.
  class Face
  {
  public:
    Face(const std::uint32_t* begin, const std::uint32_t* end) : begin_(begin), end_(end) {}
    const std::uint32_t* begin() const { return begin_; }
    const std::uint32_t* end() const { return end_; }
    std::size_t size() const { return static_cast<std::size_t>(end_ - begin_); }
    bool empty() const { return begin_ == end_; }
    std::size_t operator[](std::size_t i) const { return begin_[i]; }

  private:
    const std::uint32_t* begin_;
    const std::uint32_t* end_;
  };

  std::size_t size() const { return first_.empty() ? 0 : first_.size() - 1; }
  Face operator[](std::size_t f) const { return Face(vertex_.data() + first_[f], vertex_.data() + first_[f + 1]); }

  /// Lists of `counts[f]` vertices for each face f, to be filled by `vertices_of`.
  void allocate(const std::vector<std::size_t>& counts)
  {
    std::size_t total = 0;
    for(std::size_t c : counts) total += c;
    if(total > (std::numeric_limits<std::uint32_t>::max)())
      throw Invalid_input_error("the mesh has more than 2^32 - 1 vertex indices in its faces");
    first_.assign(counts.size() + 1, 0);
    for(std::size_t f = 0; f < counts.size(); ++f) first_[f + 1] = first_[f] + static_cast<std::uint32_t>(counts[f]);
    vertex_.assign(total, 0);
  }
  /// The first of face f's slots, in the order of its vertices.
  std::uint32_t* vertices_of(std::size_t f) { return vertex_.data() + first_[f]; }
  /// Appends a face (a mesh built face by face; `allocate` lays out a whole mesh's at once).
  void push_back(std::initializer_list<std::size_t> vertices)
  {
    for(std::size_t v : vertices) vertex_.push_back(static_cast<std::uint32_t>(v));
    first_.push_back(static_cast<std::uint32_t>(vertex_.size()));
  }

private:
  std::vector<std::uint32_t> first_{0}; // face f's indices are vertex_[first_[f]] to vertex_[first_[f + 1]]
  std::vector<std::uint32_t> vertex_;
};

/// Points of the vertices (by vertex index), the faces as vertex index lists (by face index),
/// and the bounding box. Coordinates are read with the traits' `Compute_x_3` and friends.
/// Holes (border cycles) are closed for the inside test only: `hole_patches` fans each from the
/// centre of its border, a point appended to `points` after the mesh's own vertices.
struct Mesh_geometry
{
  std::vector<std::array<double, 3>> points;
  Face_vertex_lists faces;
  std::array<double, 3> lo = {{0, 0, 0}}, hi = {{0, 0, 0}};
  std::size_t number_of_holes = 0;                      // border cycles
  std::size_t number_of_border_edges = 0;               // edges on one face only
  std::vector<std::array<std::size_t, 3>> hole_patches; // oriented as the faces around them
  // The points are `frame_origin + sum_i q_i frame_axes[i]` in the mesh's own coordinates: the
  // identity as read, the shape's principal frame after `move_to_principal_frame()`.
  std::array<double, 3> frame_origin = {{0, 0, 0}};
  std::array<std::array<double, 3>, 3> frame_axes = {{{{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}};
  // ... all times 2^scale_exponent (`normalize_scale()`): lengths in the geometry's units are
  // 2^scale_exponent times the mesh's, areas and signatures 2^(2 scale_exponent) times.
  int scale_exponent = 0;

  /// A point of the geometry's frame in the mesh's own coordinates.
  std::array<double, 3> to_mesh_coordinates(const std::array<double, 3>& q) const
  {
    std::array<double, 3> p = frame_origin;
    for(int i = 0; i < 3; ++i)
      for(int a = 0; a < 3; ++a) p[a] += q[i] * frame_axes[i][a];
    for(double& x : p) x = std::ldexp(x, -scale_exponent);
    return p;
  }

  /// Triangles of a fan triangulation of every face (a triangle mesh keeps its faces).
  std::vector<std::array<std::size_t, 3>> triangles() const
  {
    std::vector<std::array<std::size_t, 3>> result;
    result.reserve(faces.size());
    for(std::size_t face = 0; face < faces.size(); ++face) {
      const Face_vertex_lists::Face f = faces[face];
      for(std::size_t i = 1; i + 1 < f.size(); ++i)
        result.push_back({{f[0], f[i], f[i + 1]}});
    }
    return result;
  }

  /// The triangles with the hole patches: a closed surface, whose winding number is defined.
  std::vector<std::array<std::size_t, 3>> closed_triangles() const
  {
    std::vector<std::array<std::size_t, 3>> result = triangles();
    result.insert(result.end(), hole_patches.begin(), hole_patches.end());
    return result;
  }
};

/// Scales the points by the power of two that brings the box's longest side into [1, 2): a
/// mesh of 1e-200 or 1e200 units is then computed with as one of 1 (the squares of its lengths
/// would underflow or overflow), and since a power of two scales every rounding exactly, a mesh
/// of ordinary size gets the very labels it would get unscaled. Call it before the frame moves.
inline void normalize_scale(Mesh_geometry& g)
{
  double extent = 0, magnitude = 0;
  for(int a = 0; a < 3; ++a) {
    extent = (std::max)(extent, g.hi[a] / 2 - g.lo[a] / 2); // halves: no overflow
    magnitude = (std::max)({magnitude, std::abs(g.lo[a]), std::abs(g.hi[a])});
  }
  if(!(extent > 0) || !std::isfinite(magnitude)) return;
  // Far from the origin for its size, the coordinates themselves must stay finite.
  const int k = (std::min)(-std::ilogb(extent) - 1, 1000 - std::ilogb(magnitude));
  if(k == 0) return;
  g.scale_exponent = k;
  for(auto& p : g.points)
    for(double& x : p) x = std::ldexp(x, k);
  for(int a = 0; a < 3; ++a) {
    g.lo[a] = std::ldexp(g.lo[a], k);
    g.hi[a] = std::ldexp(g.hi[a], k);
  }
}

/// Area of each face (a fan from its first vertex; 0 for fewer than 3 vertices).
inline std::vector<double> face_areas(const Mesh_geometry& g)
{
  std::vector<double> area(g.faces.size(), 0.0);
  for(std::size_t f = 0; f < g.faces.size(); ++f) {
    const Face_vertex_lists::Face ids = g.faces[f];
    for(std::size_t i = 1; i + 1 < ids.size(); ++i) {
      const auto c = cross(sub(g.points[ids[i]], g.points[ids[0]]), sub(g.points[ids[i + 1]], g.points[ids[0]]));
      area[f] += 0.5 * std::sqrt(dot3(c, c));
    }
  }
  return area;
}

/// Fans every border cycle of `tm` from the centre of its border (the length-weighted mean of
/// its edges' midpoints). Any patch closes the surface for a winding-number test; a fan is O(n),
/// deterministic and never fails, unlike an optimal patch (O(n^3)) on the large holes of scans.
template <typename TriangleMesh, typename VertexIndexMap>
void close_holes(const TriangleMesh& tm, const VertexIndexMap& vim, Mesh_geometry& g)
{
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  std::vector<halfedge_descriptor> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(tm, std::back_inserter(cycles));
  for(halfedge_descriptor start : cycles) {
    std::vector<std::pair<std::size_t, std::size_t>> edges;
    std::array<double, 3> centre = {{0, 0, 0}};
    double length = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(start, tm)) {
      const std::size_t a = static_cast<std::size_t>(get(vim, source(h, tm)));
      const std::size_t b = static_cast<std::size_t>(get(vim, target(h, tm)));
      edges.emplace_back(a, b);
      double l2 = 0;
      for(int c = 0; c < 3; ++c) l2 += (g.points[b][c] - g.points[a][c]) * (g.points[b][c] - g.points[a][c]);
      const double l = std::sqrt(l2);
      for(int c = 0; c < 3; ++c) centre[c] += l * 0.5 * (g.points[a][c] + g.points[b][c]);
      length += l;
    }
    g.number_of_border_edges += edges.size();
    ++g.number_of_holes;
    if(edges.size() < 3) continue; // a two-edge cycle is closed already: its edges cancel
    if(length > 0)
      for(double& x : centre) x /= length;
    else
      centre = g.points[edges[0].first];
    const std::size_t c = g.points.size();
    g.points.push_back(centre);
    for(const auto& e : edges) g.hole_patches.push_back({{e.first, e.second, c}});
  }
}

/// Reads the geometry of `tm`; throws `Invalid_input_error` on an empty mesh or on
/// non-finite coordinates.
template <typename TriangleMesh, typename NamedParameters>
Mesh_geometry read_mesh_geometry(const TriangleMesh& tm, const NamedParameters& np)
{
  const auto gt = geom_traits_of<TriangleMesh>(np);
  const auto vpm = vertex_point_map_of(tm, np);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const auto x = gt.compute_x_3_object();
  const auto y = gt.compute_y_3_object();
  const auto z = gt.compute_z_3_object();

  Mesh_geometry g;
  if(CGAL::is_empty(tm) || faces(tm).empty())
    throw Invalid_input_error("the mesh has no faces");
  g.lo.fill(std::numeric_limits<double>::infinity());
  g.hi.fill(-std::numeric_limits<double>::infinity());
  g.points.resize(num_vertices(tm));
  for(auto v : vertices(tm)) {
    const std::size_t id = static_cast<std::size_t>(get(vim, v));
    if(id >= g.points.size()) g.points.resize(id + 1); // indices with holes (removed elements)
    const auto& p = get(vpm, v);
    const std::array<double, 3> q = {{CGAL::to_double(x(p)), CGAL::to_double(y(p)), CGAL::to_double(z(p))}};
    for(double c : q)
      if(!std::isfinite(c))
        throw Invalid_input_error("the mesh has a non-finite vertex coordinate");
    g.points[id] = q;
    for(int a = 0; a < 3; ++a) {
      g.lo[a] = (std::min)(g.lo[a], q[a]);
      g.hi[a] = (std::max)(g.hi[a], q[a]);
    }
  }
  if(g.points.size() > (std::numeric_limits<std::uint32_t>::max)())
    throw Invalid_input_error("the mesh has more than 2^32 - 1 vertices");
  std::vector<std::size_t> counts(num_faces(tm), 0);
  for(auto f : faces(tm)) {
    const std::size_t id = static_cast<std::size_t>(get(fim, f));
    if(id >= counts.size()) counts.resize(id + 1, 0); // indices with holes (removed elements)
    const auto around = CGAL::vertices_around_face(halfedge(f, tm), tm);
    counts[id] = static_cast<std::size_t>(std::distance(around.begin(), around.end()));
  }
  g.faces.allocate(counts);
  for(auto f : faces(tm)) {
    std::uint32_t* slot = g.faces.vertices_of(static_cast<std::size_t>(get(fim, f)));
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) *slot++ = static_cast<std::uint32_t>(get(vim, v));
  }
  close_holes(tm, vim, g);
  return g;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_GEOMETRY_H
