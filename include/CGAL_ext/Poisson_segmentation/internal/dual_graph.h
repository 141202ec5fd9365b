// SPDX-License-Identifier: GPL-3.0-or-later
// The dual graph of a mesh (faces as nodes, adjacent faces joined) and geodesic distances on it
// by Dijkstra through Boost.Graph, restricted to a subset of the faces.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_DUAL_GRAPH_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_DUAL_GRAPH_H

#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// An edge of the dual graph: two faces sharing a mesh edge (border edges have none).
struct Dual_edge
{
  double length = 0;             ///< distance between the two faces' centroids
  double shared_edge_length = 0; ///< length of the mesh edge they share
  double cos_angle = 1;          ///< cosine of the angle between the face normals
  bool concave = false;          ///< the faces fold inwards at the shared edge
};

/// The dual graph of a mesh by face index, with per-face centroid, unit normal and area.
struct Dual_graph
{
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Dual_edge>;
  Graph graph;
  std::vector<std::array<double, 3>> centroid, normal;
  std::vector<double> area;

  std::size_t number_of_faces() const { return area.size(); }

  /// Calls `f(neighbour, edge)` for every dual edge out of face `face`.
  template <typename Function>
  void for_each_neighbour(std::size_t face, const Function& f) const
  {
    for(auto e : boost::make_iterator_range(boost::out_edges(face, graph)))
      f(static_cast<std::size_t>(boost::target(e, graph)), graph[e]);
  }
};

// Flips the normals of every shell (vertex-connected, holes closed) that encloses a negative
// volume, so that concave and convex creases do not depend on the faces' orientation.
inline void orient_normals_outwards(const Mesh_geometry& g, std::vector<std::array<double, 3>>& normal)
{
  std::vector<std::size_t> parent(g.points.size());
  for(std::size_t v = 0; v < parent.size(); ++v) parent[v] = v;
  auto root = [&parent](std::size_t v) {
    while(parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  const std::vector<std::array<std::size_t, 3>> triangles = g.closed_triangles();
  for(const auto& t : triangles) {
    parent[root(t[1])] = root(t[0]);
    parent[root(t[2])] = root(t[0]);
  }
  // Six times the signed volume, about the box's centre to keep the sums well conditioned.
  std::array<double, 3> o;
  for(int a = 0; a < 3; ++a) o[a] = 0.5 * (g.lo[a] + g.hi[a]);
  std::vector<double> volume(g.points.size(), 0.0);
  for(const auto& t : triangles)
    volume[root(t[0])] += dot3(sub(g.points[t[0]], o), cross(sub(g.points[t[1]], o), sub(g.points[t[2]], o)));
  for(std::size_t f = 0; f < g.faces.size(); ++f)
    if(!g.faces[f].empty() && volume[root(g.faces[f][0])] < 0)
      for(double& c : normal[f]) c = -c;
}

/// Builds the dual graph of `tm` from its geometry (read with the same named parameters).
/// Faces are nodes by face index; border edges and non-manifold pairings are skipped. Normals
/// point out of the volume each shell encloses, whichever way its faces are oriented.
template <typename TriangleMesh, typename NamedParameters>
Dual_graph build_dual_graph(const TriangleMesh& tm, const Mesh_geometry& geometry, const NamedParameters& np)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::size_t n = geometry.faces.size();

  Dual_graph d;
  d.centroid.assign(n, {{0, 0, 0}});
  d.normal.assign(n, {{0, 0, 0}});
  d.area.assign(n, 0.0);
  for(std::size_t f = 0; f < n; ++f) {
    const auto& ids = geometry.faces[f];
    if(ids.size() < 3) continue;
    std::array<double, 3> c = {{0, 0, 0}}, nrm = {{0, 0, 0}};
    for(std::size_t v : ids)
      for(int a = 0; a < 3; ++a) c[a] += geometry.points[v][a] / ids.size();
    const auto& p0 = geometry.points[ids[0]];
    for(std::size_t i = 1; i + 1 < ids.size(); ++i) {
      const auto t = cross(sub(geometry.points[ids[i]], p0), sub(geometry.points[ids[i + 1]], p0));
      for(int a = 0; a < 3; ++a) nrm[a] += t[a];
    }
    const double len = std::sqrt(dot3(nrm, nrm));
    d.area[f] = len / 2;
    if(len > 0)
      for(int a = 0; a < 3; ++a) nrm[a] /= len;
    d.centroid[f] = c;
    d.normal[f] = nrm;
  }

  orient_normals_outwards(geometry, d.normal);

  std::vector<std::pair<std::size_t, std::size_t>> ends;
  std::vector<Dual_edge> props;
  for(auto f : faces(tm)) {
    const std::size_t fi = static_cast<std::size_t>(get(fim, f));
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto g = face(opposite(h, tm), tm);
      if(g == boost::graph_traits<TriangleMesh>::null_face()) continue;
      const std::size_t gi = static_cast<std::size_t>(get(fim, g));
      if(gi == fi) continue;
      Dual_edge e;
      e.length = std::sqrt(dot3(sub(d.centroid[gi], d.centroid[fi]), sub(d.centroid[gi], d.centroid[fi])));
      const auto& a = geometry.points[static_cast<std::size_t>(get(vim, source(h, tm)))];
      const auto& b = geometry.points[static_cast<std::size_t>(get(vim, target(h, tm)))];
      e.shared_edge_length = std::sqrt(dot3(sub(b, a), sub(b, a)));
      e.cos_angle = (std::max)(-1.0, (std::min)(1.0, dot3(d.normal[fi], d.normal[gi])));
      // The neighbour's centroid above this face's plane: the surface folds inwards.
      e.concave = dot3(d.normal[fi], sub(d.centroid[gi], d.centroid[fi])) > 0;
      ends.emplace_back(fi, gi);
      props.push_back(e);
    }
  }
  d.graph = Dual_graph::Graph(boost::edges_are_unsorted_multi_pass, ends.begin(), ends.end(), props.begin(), n);
  return d;
}

struct Search_radius_reached
{};

// Ends Dijkstra once the nearest unsettled face lies beyond the radius.
struct Radius_visitor : boost::default_dijkstra_visitor
{
  const std::vector<double>* distance = nullptr;
  double radius = std::numeric_limits<double>::infinity();
  template <typename Vertex, typename Graph>
  void examine_vertex(Vertex v, const Graph&) const
  {
    if((*distance)[v] > radius) throw Search_radius_reached();
  }
};

/// Geodesic distances on the dual graph (sum of centroid-to-centroid lengths) from `sources`,
/// through the faces with `allowed[f]` only; unreached faces get +infinity. With `predecessor`
/// the shortest-path tree too (a source is its own predecessor). Dijkstra through Boost.Graph.
/// With `radius`, the search stops there: distances up to `radius` are exact, beyond it a face
/// has +infinity or a value above `radius`.
inline void geodesic_distances(const Dual_graph& d, const std::vector<std::size_t>& sources,
                               const std::vector<char>& allowed, std::vector<double>& distance,
                               std::vector<std::size_t>* predecessor = nullptr,
                               double radius = std::numeric_limits<double>::infinity())
{
  using Graph = Dual_graph::Graph;
  using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
  struct Allowed_vertex
  {
    const std::vector<char>* mask = nullptr;
    bool operator()(Vertex v) const { return (*mask)[v] != 0; }
  };
  const boost::filtered_graph<Graph, boost::keep_all, Allowed_vertex> fg(d.graph, boost::keep_all(), Allowed_vertex{&allowed});
  const std::size_t n = d.number_of_faces();
  distance.assign(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> local_predecessor;
  std::vector<std::size_t>& pred = predecessor ? *predecessor : local_predecessor;
  pred.resize(n);
  for(std::size_t v = 0; v < n; ++v) pred[v] = v;
  std::vector<Vertex> starts;
  for(std::size_t s : sources)
    if(allowed[s]) starts.push_back(static_cast<Vertex>(s));
  if(starts.empty()) return;
  const auto index = boost::get(boost::vertex_index, d.graph);
  Radius_visitor visitor;
  visitor.distance = &distance;
  visitor.radius = radius;
  try {
    boost::dijkstra_shortest_paths(
        fg, starts.begin(), starts.end(), boost::make_iterator_property_map(pred.begin(), index),
        boost::make_iterator_property_map(distance.begin(), index), boost::get(&Dual_edge::length, d.graph), index,
        std::less<double>(), boost::closed_plus<double>(), std::numeric_limits<double>::infinity(), 0.0, visitor);
  } catch(const Search_radius_reached&) {
  }
}

/// The faces on the shortest path from the tree's source to `target`, source first.
inline std::vector<std::size_t> shortest_path_to(const std::vector<std::size_t>& predecessor, std::size_t target)
{
  std::vector<std::size_t> path = {target};
  while(predecessor[path.back()] != path.back()) path.push_back(predecessor[path.back()]);
  return std::vector<std::size_t>(path.rbegin(), path.rend());
}

/// Connected components of the faces with `allowed[f]` (all faces when `allowed` is empty),
/// numbered in order of their smallest face index; other faces get -1. Returns their number.
inline std::size_t dual_connected_components(const Dual_graph& d, std::vector<int>& component,
                                             const std::vector<char>& allowed = {})
{
  const std::size_t n = d.number_of_faces();
  component.assign(n, -1);
  int count = 0;
  std::vector<std::size_t> stack;
  for(std::size_t s = 0; s < n; ++s) {
    if(component[s] >= 0 || (!allowed.empty() && !allowed[s])) continue;
    component[s] = count;
    stack.push_back(s);
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
        if(component[g] < 0 && (allowed.empty() || allowed[g])) {
          component[g] = count;
          stack.push_back(g);
        }
      });
    }
    ++count;
  }
  return static_cast<std::size_t>(count);
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_DUAL_GRAPH_H
