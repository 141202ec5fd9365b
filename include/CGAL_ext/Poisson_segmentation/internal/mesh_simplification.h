// SPDX-License-Identifier: GPL-3.0-or-later
// A simplified copy of a large mesh for the decomposition, and which of its faces each face of
// the mesh lies on: the volume grid is 64 voxels whatever the face count, so only the cuts'
// boundaries need the full mesh (`coarse_to_fine.h`).

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_SIMPLIFICATION_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_SIMPLIFICATION_H

#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL_ext {
namespace internal {

using Simplification_kernel = CGAL::Simple_cartesian<double>;
using Simplified_surface = CGAL::Surface_mesh<Simplification_kernel::Point_3>;

/// The simplified copy: `mesh` in the mesh's own coordinates, its faces numbered 0..m-1;
/// `coarse_face[f]` is the copy's face that face `f` of the mesh lies on; `origin[c]` is the
/// mesh's face that the copy's face `c` was before the collapses moved its corners.
/// `edge_length` is the copy's mean edge length, in the units of the geometry it was made from.
struct Simplified_copy
{
  Simplified_surface mesh;
  std::vector<std::size_t> coarse_face, origin;
  double edge_length = 0;
};

/// Garland and Heckbert's quadric: the sum of the squared distances to a set of planes, each
/// weighted by its face's area.
struct Plane_quadric
{
  std::array<double, 10> q = {{0, 0, 0, 0, 0, 0, 0, 0, 0, 0}};

  void add_plane(const std::array<double, 3>& n, double d, double weight)
  {
    const double c[4] = {n[0], n[1], n[2], d};
    int k = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i; j < 4; ++j) q[k++] += weight * c[i] * c[j];
  }
  void add(const Plane_quadric& o)
  {
    for(int k = 0; k < 10; ++k) q[k] += o.q[k];
  }
  double error(const Simplification_kernel::Point_3& p) const
  {
    const double x = p.x(), y = p.y(), z = p.z();
    return q[0] * x * x + 2 * q[1] * x * y + 2 * q[2] * x * z + 2 * q[3] * x + q[4] * y * y + 2 * q[5] * y * z +
           2 * q[6] * y + q[7] * z * z + 2 * q[8] * z + q[9];
  }
};

// The link condition of an interior edge (a, b) of a closed triangle neighbourhood (Dey et al.):
// a and b have no common neighbour but the two opposite corners x and y, and the triangles
// (a, x, y) and (b, x, y) are not both there (a tetrahedron, whose collapse leaves two faces
// on one another). `stamp` (by vertex) holds no `round` before the call.
inline bool satisfies_link_condition(const Simplified_surface& m, Simplified_surface::Halfedge_index ab,
                                     std::vector<std::size_t>& stamp, std::size_t round)
{
  const auto a = m.source(ab), b = m.target(ab);
  if(m.target(m.next(ab)) == m.target(m.next(m.opposite(ab)))) return false;
  std::size_t valence_a = 0, valence_b = 0, common = 0;
  for(auto v : CGAL::vertices_around_target(m.halfedge(a), m)) {
    stamp[v] = round;
    ++valence_a;
  }
  for(auto v : CGAL::vertices_around_target(m.halfedge(b), m)) {
    ++valence_b;
    if(stamp[v] == round) ++common;
  }
  return common == 2 && (valence_a > 3 || valence_b > 3);
}

// Whether moving vertex `v` to `p` keeps every face around it that survives the collapse of
// `v` with `other` within 60 degrees of its normal and of some area.
inline bool keeps_faces_upright(const Simplified_surface& m, Simplified_surface::Vertex_index v,
                                Simplified_surface::Vertex_index other, const Simplification_kernel::Point_3& p)
{
  for(auto h : CGAL::halfedges_around_target(m.halfedge(v), m)) {
    if(m.is_border(h)) continue;
    const auto x = m.source(h), y = m.target(m.next(h)); // the face (x, v, y)
    if(x == other || y == other) continue;               // it goes with the edge
    const auto& px = m.point(x);
    const auto& py = m.point(y);
    const auto before = CGAL::cross_product(m.point(v) - px, py - px);
    const auto after = CGAL::cross_product(p - px, py - px);
    const double lb = before.squared_length(), la = after.squared_length();
    if(!(la > 1e-12 * lb) || before * after < 0.5 * std::sqrt(lb * la)) return false;
  }
  return true;
}

/// Collapses the shortest interior edges of `m` until it has at most `target_faces` faces, or
/// no edge can go: passes over the shortest quarter of the edges, each vertex collapsed at most
/// once a pass
/// (so that the triangles grow evenly), the link condition kept (the topology stays), no face
/// turned by more than 60 degrees, the surviving vertex placed at whichever end the merged
/// quadric prefers (a crease keeps its vertices), border vertices kept. Lengths are compared
/// in whole units of `length_unit`, so that a copy of the mesh in another frame collapses the
/// same edges. Returns, per vertex, the vertex it was merged into (itself if it stayed).
inline std::vector<std::size_t> collapse_short_edges(Simplified_surface& m, std::size_t target_faces, double length_unit)
{
  using Vertex = Simplified_surface::Vertex_index;
  using Edge = Simplified_surface::Edge_index;
  const std::size_t nv = m.number_of_vertices();
  std::vector<std::size_t> merged_into(nv);
  std::iota(merged_into.begin(), merged_into.end(), std::size_t(0));
  std::vector<Plane_quadric> quadric(nv);
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const auto& p = m.point(m.source(h));
    const auto n = CGAL::cross_product(m.point(m.target(h)) - p, m.point(m.target(m.next(h))) - p);
    const double length = std::sqrt(n.squared_length());
    if(!(length > 0)) continue;
    const std::array<double, 3> unit = {{n.x() / length, n.y() / length, n.z() / length}};
    const double d = -(unit[0] * p.x() + unit[1] * p.y() + unit[2] * p.z());
    for(auto v : CGAL::vertices_around_face(h, m)) quadric[v].add_plane(unit, d, 0.5 * length);
  }
  struct Candidate
  {
    double length;
    Edge edge;
  };
  auto shorter = [](const Candidate& a, const Candidate& b) {
    return a.length < b.length || (a.length == b.length && a.edge < b.edge);
  };
  // Collapses of interior edges between interior vertices make no vertex a border one.
  std::vector<char> on_border(nv, 0);
  for(auto h : m.halfedges())
    if(m.is_border(h)) on_border[m.target(h)] = on_border[m.source(h)] = 1;
  std::vector<Candidate> candidates;
  std::vector<char> collapsed_this_pass(nv, 0);
  std::vector<std::size_t> stamp(nv, 0);
  std::size_t round = 0;
  std::size_t faces = m.number_of_faces();
  while(faces > target_faces) {
    candidates.clear();
    for(Edge e : m.edges()) {
      const auto h = m.halfedge(e);
      if(on_border[m.source(h)] || on_border[m.target(h)]) continue;
      const double l = std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
      candidates.push_back({std::nearbyint(l / length_unit), e});
    }
    // Each collapse takes two faces; the shortest quarter of the edges (at least what is
    // needed) are tried. On a large mesh in the order of the edges, which keeps the walk through
    // memory local (shortest first, the random order of a scan's edges cost a third more time);
    // near the target shortest first, so that the last collapses are spread evenly.
    const std::size_t needed = (faces - target_faces + 1) / 2;
    const std::size_t tried = (std::max)(needed, candidates.size() / 4);
    if(candidates.size() > tried) {
      if(faces > 4 * target_faces) {
        std::vector<double> lengths(candidates.size());
        for(std::size_t i = 0; i < candidates.size(); ++i) lengths[i] = candidates[i].length;
        std::nth_element(lengths.begin(), lengths.begin() + static_cast<long>(tried), lengths.end());
        const double longest = lengths[tried];
        candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                        [&](const Candidate& c) { return c.length > longest; }),
                         candidates.end());
      } else {
        std::nth_element(candidates.begin(), candidates.begin() + static_cast<long>(tried), candidates.end(), shorter);
        candidates.resize(tried);
      }
    }
    if(faces <= 4 * target_faces) std::sort(candidates.begin(), candidates.end(), shorter);
    std::fill(collapsed_this_pass.begin(), collapsed_this_pass.end(), 0);
    std::size_t done = 0;
    for(const Candidate& c : candidates) {
      if(done >= needed) break;
      if(m.is_removed(c.edge)) continue;
      const auto h = m.halfedge(c.edge);
      const Vertex a = m.source(h), b = m.target(h);
      if(collapsed_this_pass[a] || collapsed_this_pass[b]) continue;
      if(!satisfies_link_condition(m, h, stamp, ++round)) continue;
      Plane_quadric q = quadric[a];
      q.add(quadric[b]);
      const double ea = q.error(m.point(a)), eb = q.error(m.point(b));
      const Simplification_kernel::Point_3 place = ea < eb || (ea == eb && a < b) ? m.point(a) : m.point(b);
      if(!keeps_faces_upright(m, a, b, place) || !keeps_faces_upright(m, b, a, place)) continue;
      const Vertex kept = CGAL::Euler::collapse_edge(c.edge, m);
      merged_into[kept == a ? b : a] = kept;
      m.point(kept) = place;
      quadric[kept] = q;
      collapsed_this_pass[a] = collapsed_this_pass[b] = 1;
      faces -= 2;
      ++done;
    }
    if(done == 0) break;
  }
  // Chains of merges end at a vertex that stayed.
  for(std::size_t v = 0; v < nv; ++v) {
    std::size_t r = v;
    while(merged_into[r] != r) r = merged_into[r];
    merged_into[v] = r;
  }
  return merged_into;
}

/// The copy's face nearest (centroid to centroid) to each face of `g`, among the faces around
/// the vertices its corners were merged into (the lowest index among equals); a face that
/// survived is its own. The distance to the triangle chose better only where the copy's faces
/// are needles, and the refinement on the mesh moves the boundaries by more than that.
inline std::vector<std::size_t> nearest_surviving_faces(const Simplified_surface& m, const Mesh_geometry& g,
                                                        const std::vector<std::size_t>& merged_into, unsigned threads)
{
  using Face = Simplified_surface::Face_index;
  using Vertex = Simplified_surface::Vertex_index;
  const std::size_t n = g.faces.size();
  // Each vertex's faces with their centroids, once: most of the mesh's faces are gone and look
  // up the same few around them.
  struct Incident_face
  {
    std::size_t face;
    Simplification_kernel::Point_3 centroid;
  };
  const std::size_t vertex_slots = m.number_of_vertices() + m.number_of_removed_vertices();
  std::vector<std::size_t> first(vertex_slots + 1, 0);
  std::vector<Incident_face> incident;
  incident.reserve(3 * m.number_of_faces());
  for(std::size_t v = 0; v < vertex_slots; ++v) {
    const Vertex r(static_cast<Simplified_surface::size_type>(v));
    if(!m.is_removed(r) && m.halfedge(r) != Simplified_surface::null_halfedge())
      for(Face h : CGAL::faces_around_target(m.halfedge(r), m)) {
        if(h == Simplified_surface::null_face()) continue;
        const auto e = m.halfedge(h);
        incident.push_back({static_cast<std::size_t>(h), CGAL::centroid(m.point(m.source(e)), m.point(m.target(e)),
                                                                         m.point(m.target(m.next(e))))});
      }
    first[v + 1] = incident.size();
  }
  std::vector<std::size_t> nearest(n, 0);
  for_each_range(n, threads, 20000, [&](std::size_t begin, std::size_t end, std::size_t) {
    for(std::size_t f = begin; f < end; ++f) {
      const auto corners = g.faces[f];
      // The copy was made face for face from `g`: face f of the mesh is face f of the copy.
      if(!m.is_removed(Face(static_cast<Simplified_surface::size_type>(f)))) {
        nearest[f] = f;
        continue;
      }
      std::array<double, 3> c = {{0, 0, 0}};
      for(std::size_t v : corners)
        for(int a = 0; a < 3; ++a) c[a] += g.points[v][a] / corners.size();
      const Simplification_kernel::Point_3 p(c[0], c[1], c[2]);
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t v : corners) {
        const std::size_t r = merged_into[v];
        for(std::size_t k = first[r]; k < first[r + 1]; ++k) {
          const std::size_t h = incident[k].face;
          const double d = CGAL::squared_distance(p, incident[k].centroid);
          if(d < best || (d == best && h < nearest[f])) {
            best = d;
            nearest[f] = h;
          }
        }
      }
    }
  });
  return nearest;
}

/// A copy of the triangle mesh of `g` (faces by index, every one a triangle; the geometry's
/// own frame) simplified to about `target_faces` faces, in the mesh's own coordinates, the faces
/// mapped on `threads` threads. Returns
/// false, leaving `out` empty, when `g` is not a triangle mesh that a `Surface_mesh` can hold.
inline bool simplified_copy(const Mesh_geometry& g, std::size_t target_faces, unsigned threads, Simplified_copy& out)
{
  using Vertex = Simplified_surface::Vertex_index;
  using Face = Simplified_surface::Face_index;
  Simplified_surface m;
  m.reserve(static_cast<Simplified_surface::size_type>(g.points.size()),
            static_cast<Simplified_surface::size_type>(3 * g.faces.size() / 2 + 3),
            static_cast<Simplified_surface::size_type>(g.faces.size()));
  for(const auto& p : g.points) m.add_vertex(Simplification_kernel::Point_3(p[0], p[1], p[2]));
  for(std::size_t f = 0; f < g.faces.size(); ++f) {
    const auto c = g.faces[f];
    if(c.size() != 3) return false;
    const Face added = m.add_face(Vertex(static_cast<Simplified_surface::size_type>(c[0])),
                                  Vertex(static_cast<Simplified_surface::size_type>(c[1])),
                                  Vertex(static_cast<Simplified_surface::size_type>(c[2])));
    if(added != Face(static_cast<Simplified_surface::size_type>(f))) return false;
  }
  const double diagonal = std::sqrt(dot3(sub(g.hi, g.lo), sub(g.hi, g.lo)));
  const std::vector<std::size_t> merged_into = collapse_short_edges(m, target_faces, std::ldexp(diagonal, -26));
  const std::vector<std::size_t> nearest = nearest_surviving_faces(m, g, merged_into, threads);

  // The copy, compacted, its elements in the order of their indices.
  std::vector<std::size_t> vertex_of(m.number_of_vertices() + m.number_of_removed_vertices(), 0);
  std::vector<std::size_t> face_of(m.number_of_faces() + m.number_of_removed_faces(), 0);
  Simplified_copy c;
  for(Vertex v : m.vertices()) {
    if(m.halfedge(v) == Simplified_surface::null_halfedge()) continue; // a hole's centre, or unused
    vertex_of[v] = c.mesh.number_of_vertices();
    const auto q = g.to_mesh_coordinates({{m.point(v).x(), m.point(v).y(), m.point(v).z()}});
    c.mesh.add_vertex(Simplification_kernel::Point_3(q[0], q[1], q[2]));
  }
  double length = 0;
  std::size_t edges = 0;
  for(auto e : m.edges()) {
    length += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
    ++edges;
  }
  c.edge_length = edges ? length / edges : 0;
  for(Face f : m.faces()) {
    std::array<Vertex, 3> corners;
    int i = 0;
    for(Vertex v : CGAL::vertices_around_face(m.halfedge(f), m))
      corners[i++] = Vertex(static_cast<Simplified_surface::size_type>(vertex_of[v]));
    face_of[f] = c.mesh.number_of_faces();
    if(c.mesh.add_face(corners[0], corners[1], corners[2]) == Simplified_surface::null_face()) return false;
    c.origin.push_back(static_cast<std::size_t>(f));
  }
  c.coarse_face.resize(nearest.size());
  for(std::size_t f = 0; f < nearest.size(); ++f) c.coarse_face[f] = face_of[nearest[f]];
  out = std::move(c);
  return true;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MESH_SIMPLIFICATION_H
