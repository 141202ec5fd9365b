// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh's geometry read once through its vertex point map, as doubles.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_TRIANGLES_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_TRIANGLES_H

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// Points of the vertices (by vertex index), the faces as vertex index lists (by face index),
/// and the bounding box. Coordinates are read with the traits' `Compute_x_3` and friends.
struct Mesh_geometry
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
  std::array<double, 3> lo = {{0, 0, 0}}, hi = {{0, 0, 0}};

  /// Triangles of a fan triangulation of every face (a triangle mesh keeps its faces).
  std::vector<std::array<std::size_t, 3>> triangles() const
  {
    std::vector<std::array<std::size_t, 3>> result;
    result.reserve(faces.size());
    for(const auto& f : faces)
      for(std::size_t i = 1; i + 1 < f.size(); ++i)
        result.push_back({{f[0], f[i], f[i + 1]}});
    return result;
  }
};

/// Reads the geometry of `tm`; throws `Invalid_input_error` on an empty mesh or on
/// non-finite coordinates.
template <typename TriangleMesh, typename NamedParameters>
Mesh_geometry read_mesh_geometry(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GT = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using VPM = typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type;

  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  const VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                   get_const_property_map(CGAL::vertex_point, tm));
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
  g.faces.resize(num_faces(tm));
  for(auto f : faces(tm)) {
    const std::size_t id = static_cast<std::size_t>(get(fim, f));
    if(id >= g.faces.size()) g.faces.resize(id + 1);
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      g.faces[id].push_back(static_cast<std::size_t>(get(vim, v)));
  }
  return g;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_TRIANGLES_H
