// SPDX-License-Identifier: GPL-3.0-or-later
// The dual graph of a mesh (faces as nodes, adjacent faces joined) and geodesic distances on it
// by Dijkstra through Boost.Graph, restricted to a subset of the faces.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_DUAL_GRAPH_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_DUAL_GRAPH_H

#include <CGAL_ext/Poisson_segmentation/internal/memory_estimate.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/detail/d_ary_heap.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/graph/two_bit_color_map.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// An edge of the dual graph: two faces sharing a mesh edge (border edges have none).
struct Dual_edge
{
  double shared_edge_length = 0; ///< length of the mesh edge they share
  double cos_angle = 1;          ///< cosine of the angle between the face normals
  bool concave = false;          ///< the faces fold inwards at the shared edge
  bool denoised_concave = false; ///< `concave` on the denoised surface (`denoised_points`)
  float denoised_cos_angle = 1;  ///< `cos_angle` there
};

/// The dual graph of a mesh by face index, with per-face centroid, unit normal and area.
struct Dual_graph
{
  using Graph = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Dual_edge>;
  Graph graph;
  std::vector<std::array<double, 3>> centroid, normal;
  std::vector<double> area;
  double length_unit = 1; ///< of the edges' lengths and so of geodesic distances (`path_length_unit`)
  int crease_denoising_steps = 0; ///< pairs of Taubin's steps of the denoised surface (`crease_denoising_steps()`)
  /// Per edge (by the graph's edge index), the distance between its faces' centroids (on the
  /// denoised surface with `denoised_geodesics`), a whole number of `length_unit` (so 4 bytes
  /// suffice). Apart from the edges' other values, which the searches do not read.
  std::vector<std::uint32_t> edge_length;

  std::size_t number_of_faces() const { return area.size(); }

  /// Calls `f(neighbour, edge)` for every dual edge out of face `face`.
  template <typename Function>
  void for_each_neighbour(std::size_t face, const Function& f) const
  {
    for(auto e : boost::make_iterator_range(boost::out_edges(face, graph)))
      f(static_cast<std::size_t>(boost::target(e, graph)), graph[e]);
  }

  /// Calls `f(neighbour, edge, length)` for every dual edge out of face `face`.
  template <typename Function>
  void for_each_neighbour_and_length(std::size_t face, const Function& f) const
  {
    for(auto e : boost::make_iterator_range(boost::out_edges(face, graph)))
      f(static_cast<std::size_t>(boost::target(e, graph)), graph[e], static_cast<double>(edge_length[e.idx]));
  }
};

// Per face, whether its shell (vertex-connected, holes closed) encloses a negative volume: its
// normals are then flipped, so that concave and convex creases do not depend on the faces'
// orientation.
inline std::vector<char> faces_of_inward_shells(const Mesh_geometry& g)
{
  std::vector<std::size_t> parent(g.points.size());
  for(std::size_t v = 0; v < parent.size(); ++v) parent[v] = v;
  auto root = [&parent](std::size_t v) {
    while(parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  // The triangles of `closed_triangles()`, in its order, without a copy of them.
  const auto for_each_triangle = [&g](const auto& use) {
    for(std::size_t face = 0; face < g.faces.size(); ++face) {
      const Face_vertex_lists::Face f = g.faces[face];
      for(std::size_t i = 1; i + 1 < f.size(); ++i) use(f[0], f[i], f[i + 1]);
    }
    for(const auto& t : g.hole_patches) use(t[0], t[1], t[2]);
  };
  for_each_triangle([&](std::size_t a, std::size_t b, std::size_t c) {
    parent[root(b)] = root(a);
    parent[root(c)] = root(a);
  });
  // Six times the signed volume, about the box's centre to keep the sums well conditioned.
  std::array<double, 3> o;
  for(int a = 0; a < 3; ++a) o[a] = 0.5 * (g.lo[a] + g.hi[a]);
  std::vector<double> volume(g.points.size(), 0.0);
  for_each_triangle([&](std::size_t a, std::size_t b, std::size_t c) {
    volume[root(a)] += dot3(sub(g.points[a], o), cross(sub(g.points[b], o), sub(g.points[c], o)));
  });
  std::vector<char> inward(g.faces.size(), 0);
  for(std::size_t f = 0; f < g.faces.size(); ++f)
    inward[f] = !g.faces[f].empty() && volume[root(g.faces[f][0])] < 0;
  return inward;
}

/// The mesh's points moved by pairs of Taubin's steps (lambda 0.5, mu -0.53, each towards the
/// mean of the vertex's neighbours along its polygons' edges), each step along the vertex's
/// normal only: a low-pass filter that removes noise along the normals and keeps a flat face
/// flat however irregular its triangles (free steps drift along the surface and fold CAD faces
/// into false creases). The creases judged by the crease test are this surface's. Each step's
/// vertices are moved on up to `threads` threads, the same points for any count. With `faces`
/// (indices, ascending), the surface of those faces alone: a vertex all of whose faces are
/// among them, and whose neighbours' are too, and so on twice the pairs in rings out, moves as
/// it does on the whole mesh; vertices of no such face stay put. The pairs can be made a few at a
/// time (`run`): the points are those of all the pairs made in one go.
class Normal_taubin_smoother
{
public:
  Normal_taubin_smoother(const Mesh_geometry& g, unsigned threads, const std::vector<std::size_t>* faces)
    : m_points(g.points), m_threads(threads)
  {
    const std::size_t m = m_points.size();
    const std::size_t face_count = faces ? faces->size() : g.faces.size();
    const auto face_ids = [&](std::size_t i) { return g.faces[faces ? (*faces)[i] : i]; };
    // Neighbours in compressed rows, one entry per polygon edge (an interior edge twice).
    m_first.assign(m + 1, 0);
    for(std::size_t face = 0; face < face_count; ++face)
      if(face_ids(face).size() >= 3)
        for(std::size_t v : face_ids(face)) m_first[v + 1] += 2;
    for(std::size_t v = 0; v < m; ++v) m_first[v + 1] += m_first[v];
    m_neighbour.resize(m_first[m]);
    std::vector<std::size_t> fill(m_first.begin(), m_first.end() - 1);
    m_normal.assign(m, {{0, 0, 0}});
    for(std::size_t face = 0; face < face_count; ++face) {
      const auto ids = face_ids(face);
      if(ids.size() < 3) continue;
      for(std::size_t i = 0; i < ids.size(); ++i) {
        m_neighbour[fill[ids[i]]++] = ids[(i + 1) % ids.size()];
        m_neighbour[fill[ids[i]]++] = ids[(i + ids.size() - 1) % ids.size()];
      }
      for(std::size_t i = 1; i + 1 < ids.size(); ++i) {
        const auto t = cross(sub(m_points[ids[i]], m_points[ids[0]]), sub(m_points[ids[i + 1]], m_points[ids[0]]));
        for(std::size_t v : ids)
          for(int a = 0; a < 3; ++a) m_normal[v][a] += t[a];
      }
    }
    for(auto& n : m_normal) {
      const double len = std::sqrt(dot3(n, n));
      if(len > 0)
        for(double& c : n) c /= len;
    }
    m_next.resize(m);
  }

  /// Moves the points by `pairs` more pairs of steps (along the normals of the points given).
  void run(int pairs)
  {
    const std::size_t m = m_points.size();
    for(int step = 0; step < 2 * pairs; ++step) {
      const double factor = step % 2 == 0 ? 0.5 : -0.53;
      for_each_range(m, m_threads, 50000, [&](std::size_t begin, std::size_t end, std::size_t) {
        for(std::size_t v = begin; v < end; ++v) {
          m_next[v] = m_points[v];
          if(m_first[v] == m_first[v + 1]) continue;
          std::array<double, 3> mean = {{0, 0, 0}};
          for(std::size_t k = m_first[v]; k < m_first[v + 1]; ++k)
            for(int a = 0; a < 3; ++a) mean[a] += m_points[m_neighbour[k]][a];
          const double count = static_cast<double>(m_first[v + 1] - m_first[v]);
          double along = 0;
          for(int a = 0; a < 3; ++a) along += (mean[a] / count - m_points[v][a]) * m_normal[v][a];
          for(int a = 0; a < 3; ++a) m_next[v][a] += factor * along * m_normal[v][a];
        }
      });
      m_points.swap(m_next);
    }
  }

  const std::vector<std::array<double, 3>>& points() const { return m_points; }
  std::vector<std::array<double, 3>> take_points() { return std::move(m_points); }

private:
  std::vector<std::array<double, 3>> m_points, m_next, m_normal;
  std::vector<std::size_t> m_first, m_neighbour;
  unsigned m_threads;
};

/// The points after `iterations` pairs of steps (`Normal_taubin_smoother`).
inline std::vector<std::array<double, 3>> denoised_points(const Mesh_geometry& g, int iterations, unsigned threads = 1,
                                                          const std::vector<std::size_t>* faces = nullptr)
{
  if(iterations <= 0) return g.points;
  Normal_taubin_smoother smoother(g, threads, faces);
  smoother.run(iterations);
  return smoother.take_points();
}

/// The pairs of Taubin's steps for the crease test's surface (`crease_noise_ratio`), from the
/// points `after_one_pair` of `g`'s after one pair: the median distance by which that pair moved a
/// vertex, over the median edge length, read as noise above `crease_noise_ratio` (one pair
/// leaves a smooth surface's curvature, and a flat face, where they are; it takes out what
/// varies from vertex to vertex). A ratio of lengths: the same for a turned, moved or scaled copy.
inline int crease_denoising_steps(const Mesh_geometry& g, const std::vector<std::array<double, 3>>& after_one_pair)
{
  const int least = defaults::crease_denoising_steps;
  if(g.points.empty()) return least;
  std::vector<double> displacement(g.points.size()), edge;
  for(std::size_t v = 0; v < g.points.size(); ++v) {
    const auto d = sub(after_one_pair[v], g.points[v]);
    displacement[v] = std::sqrt(dot3(d, d));
  }
  edge.reserve(3 * g.faces.size());
  for(std::size_t f = 0; f < g.faces.size(); ++f) {
    const Face_vertex_lists::Face ids = g.faces[f];
    for(std::size_t i = 0; i < ids.size(); ++i) {
      const auto e = sub(g.points[ids[i]], g.points[ids[(i + 1) % ids.size()]]);
      edge.push_back(std::sqrt(dot3(e, e)));
    }
  }
  const auto median = [](std::vector<double>& x) {
    std::nth_element(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2), x.end());
    return x[x.size() / 2];
  };
  if(edge.empty()) return least;
  const double edge_length = median(edge);
  const double ratio = edge_length > 0 ? median(displacement) / edge_length : 0.0;
  if(!(ratio > defaults::crease_noise_ratio)) return least;
  const double steps = least * ratio / defaults::crease_noise_ratio;
  return static_cast<int>((std::min)(static_cast<double>(defaults::max_crease_denoising_steps), std::nearbyint(steps)));
}

/// The same, one pair of steps made here.
inline int crease_denoising_steps(const Mesh_geometry& g, unsigned threads = 1)
{
  return crease_denoising_steps(g, denoised_points(g, 1, threads));
}

/// The unit in which the dual graph's lengths are counted: 2^-26 of the box's diagonal. Geodesic
/// distances are then sums of whole numbers, exact in any order (up to 2^27 box diagonals on a
/// path), so paths of equal length in a turned, moved or scaled copy stay exactly equal and
/// Dijkstra breaks their ties as it does for the original, where rounding would break them at
/// random (a fifth of the answer for PSB 310, a bust, changed with the pose). The unit scales with
/// the mesh, so the counts do not change with the scale (a power of two, as before, kept them
/// only at scales that are powers of two: PSB 142 scaled by 3.7 lost half its answer). Rounding
/// moves a distance by under 10^-8 of the diagonal per face on the path.
inline double path_length_unit(const Mesh_geometry& g)
{
  const double diagonal = std::sqrt(dot3(sub(g.hi, g.lo), sub(g.hi, g.lo)));
  return diagonal > 0 && std::isfinite(diagonal) ? std::ldexp(diagonal, -26) : 1.0;
}

/// Twice the area vector of the polygon `ids` of `points`, summed over its fan from the first
/// vertex: the face's normal, and its area (half the length).
inline std::array<double, 3> fan_normal(const Face_vertex_lists::Face& ids, const std::vector<std::array<double, 3>>& points)
{
  std::array<double, 3> n = {{0, 0, 0}};
  const auto& p0 = points[ids[0]];
  for(std::size_t i = 1; i + 1 < ids.size(); ++i) {
    const auto t = cross(sub(points[ids[i]], p0), sub(points[ids[i + 1]], p0));
    for(int a = 0; a < 3; ++a) n[a] += t[a];
  }
  return n;
}

/// The area of the polygon `ids` of `points` as `face_frames` has it (0 under three vertices).
inline double face_area(const Face_vertex_lists::Face& ids, const std::vector<std::array<double, 3>>& points)
{
  if(ids.size() < 3) return 0;
  const std::array<double, 3> n = fan_normal(ids, points);
  return std::sqrt(dot3(n, n)) / 2;
}

/// The centroid, unit normal and area of each face of `geometry` (of `subset`, by index, when
/// given), on `points` (the mesh's own or the denoised ones). With `orient_like`, each normal is
/// turned the way of the face's normal there on the mesh's own points.
struct Face_frames
{
  std::vector<std::array<double, 3>> centroid, normal;
  std::vector<double> area;
};

inline Face_frames face_frames(const Mesh_geometry& geometry, const std::vector<std::array<double, 3>>& points,
                               const std::vector<std::array<double, 3>>* orient_like, unsigned threads,
                               const std::vector<std::size_t>* subset = nullptr)
{
  const std::size_t n = subset ? subset->size() : geometry.faces.size();
  Face_frames frames;
  frames.centroid.assign(n, {{0, 0, 0}});
  frames.normal.assign(n, {{0, 0, 0}});
  frames.area.assign(n, 0.0);
  for_each_range(n, threads, 20000, [&](std::size_t begin, std::size_t end, std::size_t) {
    for(std::size_t f = begin; f < end; ++f) {
      const Face_vertex_lists::Face ids = geometry.faces[subset ? (*subset)[f] : f];
      if(ids.size() < 3) continue;
      std::array<double, 3> c = {{0, 0, 0}}, nrm = fan_normal(ids, points);
      for(std::size_t v : ids)
        for(int a = 0; a < 3; ++a) c[a] += points[v][a] / ids.size();
      const double len = std::sqrt(dot3(nrm, nrm));
      frames.area[f] = len / 2;
      if(orient_like) {
        const double sign = dot3(fan_normal(ids, geometry.points), (*orient_like)[f]) < 0 ? -1.0 : 1.0;
        if(len > 0)
          for(int a = 0; a < 3; ++a) nrm[a] *= sign / len;
      } else if(len > 0) {
        for(int a = 0; a < 3; ++a) nrm[a] /= len;
      }
      frames.centroid[f] = c;
      frames.normal[f] = nrm;
    }
  });
  return frames;
}

/// The distance between two centroids in whole numbers of `length_unit` (at most the box's
/// diagonal, 2^26 units: `path_length_unit`).
inline std::uint32_t dual_edge_length(const std::array<double, 3>& from, const std::array<double, 3>& to,
                                      double length_unit)
{
  const double units = std::nearbyint(std::sqrt(dot3(sub(to, from), sub(to, from))) / length_unit);
  return static_cast<std::uint32_t>((std::min)(units, 4294967295.0));
}

/// The dual edge between faces fi and gi of `d`, which share the mesh edge from `a` to `b`;
/// `denoised` are the faces on the denoised surface.
inline Dual_edge dual_edge(const std::array<double, 3>& a, const std::array<double, 3>& b, std::size_t fi,
                           std::size_t gi, const Dual_graph& d, const Face_frames& denoised)
{
  Dual_edge e;
  e.shared_edge_length = std::sqrt(dot3(sub(b, a), sub(b, a)));
  e.cos_angle = (std::max)(-1.0, (std::min)(1.0, dot3(d.normal[fi], d.normal[gi])));
  // The neighbour's centroid above this face's plane: the surface folds inwards.
  e.concave = dot3(d.normal[fi], sub(d.centroid[gi], d.centroid[fi])) > 0;
  // Denoising that turns a face over removes no noise: it has folded a shape of a few faces
  // (a tetrahedron's pass through each other). An edge of such a face keeps the mesh's fold.
  const auto& dn = denoised.normal;
  if(dot3(dn[fi], d.normal[fi]) > 0 && dot3(dn[gi], d.normal[gi]) > 0) {
    e.denoised_cos_angle = static_cast<float>((std::max)(-1.0, (std::min)(1.0, dot3(dn[fi], dn[gi]))));
    e.denoised_concave = dot3(dn[fi], sub(denoised.centroid[gi], denoised.centroid[fi])) > 0;
  } else {
    e.denoised_cos_angle = static_cast<float>(e.cos_angle);
    e.denoised_concave = e.concave;
  }
  return e;
}

/// The faces (indices, ascending) of every vertex within `rings` rings (through faces) of a
/// vertex of the faces `subset`.
template <typename TriangleMesh, typename NamedParameters>
std::vector<std::size_t> faces_around(const TriangleMesh& tm, const NamedParameters& np, const Mesh_geometry& geometry,
                                      const std::vector<std::size_t>& subset, int rings)
{
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex(geometry.points.size());
  for(auto v : vertices(tm)) vertex[static_cast<std::size_t>(get(vim, v))] = v;
  std::vector<char> face_in(geometry.faces.size(), 0), vertex_in(geometry.points.size(), 0);
  std::vector<std::size_t> frontier, next;
  for(std::size_t f : subset)
    for(std::size_t v : geometry.faces[f])
      if(!vertex_in[v]) {
        vertex_in[v] = 1;
        frontier.push_back(v);
      }
  // Ring by ring; the last ring's faces are the result's too.
  for(int ring = 0; ring <= rings; ++ring) {
    next.clear();
    for(std::size_t v : frontier)
      for(auto f : CGAL::faces_around_target(halfedge(vertex[v], tm), tm)) {
        if(f == boost::graph_traits<TriangleMesh>::null_face()) continue;
        const std::size_t fi = static_cast<std::size_t>(get(fim, f));
        if(face_in[fi]) continue;
        face_in[fi] = 1;
        if(ring < rings)
          for(std::size_t w : geometry.faces[fi])
            if(!vertex_in[w]) {
              vertex_in[w] = 1;
              next.push_back(w);
            }
      }
    frontier.swap(next);
  }
  std::vector<std::size_t> result;
  for(std::size_t f = 0; f < face_in.size(); ++f)
    if(face_in[f]) result.push_back(f);
  return result;
}

/// Builds the dual graph of `tm` from its geometry (read with the same named parameters, which
/// give CGAL's index maps).
/// Faces are nodes by face index; border edges and non-manifold pairings are skipped. Normals
/// point out of the volume each shell encloses, whichever way its faces are oriented. The
/// centroids, normals and areas are the mesh's own; with `denoised_geodesics` the lengths are
/// the denoised surface's. With `subset` (face indices, ascending), the graph of those faces
/// alone, node i being face `(*subset)[i]`: edges to other faces are left out, and every other
/// value (lengths, folds, the order of each face's edges) is the whole graph's, so that a search
/// that never settles a face next to the left-out ones runs as it would on the whole graph.
template <typename TriangleMesh, typename NamedParameters>
Dual_graph build_dual_graph(const TriangleMesh& tm, const Mesh_geometry& geometry, const NamedParameters& np,
                            const Dual_graph_settings& settings, const std::vector<std::size_t>* subset = nullptr)
{
  const unsigned threads = settings.threads;
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::size_t n = subset ? subset->size() : geometry.faces.size();
  check_memory(estimated_dual_graph_bytes(static_cast<double>(n), static_cast<double>(geometry.points.size())),
               settings.memory_limit,
               "the dual graph of " + std::to_string(n) + " faces", "raise memory_limit");

  Dual_graph d;
  Face_frames own = face_frames(geometry, geometry.points, nullptr, threads, subset);
  {
    const std::vector<char> inward = faces_of_inward_shells(geometry);
    for(std::size_t i = 0; i < n; ++i)
      if(inward[subset ? (*subset)[i] : i])
        for(double& c : own.normal[i]) c = -c;
  }
  // The same faces on the denoised surface, each normal turned as the face's own. For a subset,
  // the surface is denoised on the faces around it as far as the steps carry a vertex's
  // neighbours' positions, which then move as on the whole mesh; by the least number of steps,
  // as the subset's bands are too narrow to tell noise (and more steps would widen them).
  // The whole mesh's first pair of steps tells its noise, and the steps go on from there.
  int steps = defaults::crease_denoising_steps;
  const std::vector<std::size_t> around = subset ? faces_around(tm, np, geometry, *subset, 2 * steps + 1)
                                                 : std::vector<std::size_t>();
  Normal_taubin_smoother smoother(geometry, threads, subset ? &around : nullptr);
  smoother.run(1);
  if(!subset) steps = crease_denoising_steps(geometry, smoother.points());
  smoother.run(steps - 1);
  d.crease_denoising_steps = steps;
  const std::vector<std::array<double, 3>> denoised_vertices = smoother.take_points();
  const Face_frames denoised = face_frames(geometry, denoised_vertices, &own.normal, threads, subset);
  d.centroid = std::move(own.centroid);
  d.normal = std::move(own.normal);
  d.area = std::move(own.area);

  // The nodes' faces, and with a subset each face's node (`none` outside it).
  using Face = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<Face> node_faces(faces(tm).begin(), faces(tm).end());
  std::vector<std::size_t> node_of;
  if(subset) {
    std::vector<Face> by_index(node_faces.size());
    for(Face f : node_faces) by_index[static_cast<std::size_t>(get(fim, f))] = f;
    node_faces.resize(n);
    node_of.assign(by_index.size(), none);
    for(std::size_t i = 0; i < n; ++i) {
      node_faces[i] = by_index[(*subset)[i]];
      node_of[(*subset)[i]] = i;
    }
  }
  // The edges node by node, in the nodes' order: each range of nodes counts its edges, then
  // writes them at its offset (no copy of the lists, which set the peak memory here).
  const std::size_t ranges = range_count(node_faces.size(), threads, 20000);
  std::vector<std::size_t> offset(ranges + 1, 0);
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  std::vector<Dual_edge> props;
  auto for_each_edge = [&](std::size_t begin, std::size_t end, const auto& use) {
    for(std::size_t i = begin; i < end; ++i) {
      const Face f = node_faces[i];
      const std::size_t fi = static_cast<std::size_t>(get(fim, f));
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        const auto g = face(opposite(h, tm), tm);
        if(g == boost::graph_traits<TriangleMesh>::null_face()) continue;
        const std::size_t gi = static_cast<std::size_t>(get(fim, g));
        if(gi == fi) continue;
        if(!subset) use(h, fi, gi);
        else if(node_of[gi] != none) use(h, i, node_of[gi]);
      }
    }
  };
  for_each_range(node_faces.size(), static_cast<unsigned>(ranges), 20000, [&](std::size_t begin, std::size_t end, std::size_t r) {
    for_each_edge(begin, end, [&](auto, std::size_t, std::size_t) { ++offset[r + 1]; });
  });
  for(std::size_t r = 0; r < ranges; ++r) offset[r + 1] += offset[r];
  const double length_unit = path_length_unit(geometry);
  d.length_unit = length_unit;
  const bool denoised_lengths = settings.denoised_geodesics;
  const auto edge_value = [&](auto h, std::size_t fi, std::size_t gi) {
    return dual_edge(geometry.points[static_cast<std::size_t>(get(vim, source(h, tm)))],
                     geometry.points[static_cast<std::size_t>(get(vim, target(h, tm)))], fi, gi, d, denoised);
  };
  // Each edge's length from its nodes' centroids, once the graph has put the edges in its order.
  const auto measure_lengths = [&]() {
    const auto& centroid = denoised_lengths ? denoised.centroid : d.centroid;
    d.edge_length.resize(boost::num_edges(d.graph));
    for_each_range(n, static_cast<unsigned>(ranges), 20000, [&](std::size_t begin, std::size_t end, std::size_t) {
      for(std::size_t i = begin; i < end; ++i)
        for(auto e : boost::make_iterator_range(boost::out_edges(i, d.graph)))
          d.edge_length[e.idx] = dual_edge_length(centroid[i], centroid[boost::target(e, d.graph)], length_unit);
    });
  };
  // Nodes in the order of their faces' indices (always with a subset; with CGAL's own index
  // maps for the whole mesh): the edges are then sorted by source as they come, the graph takes
  // them so, and each edge's value is written into it in the same order, without a list of the
  // values beside the graph's own (a fifth of the peak memory on the dragon's band graph).
  bool sorted = true;
  if(!subset)
    for(std::size_t i = 0; i < node_faces.size() && sorted; ++i) sorted = static_cast<std::size_t>(get(fim, node_faces[i])) == i;
  ends.resize(offset[ranges]);
  if(!sorted) props.resize(offset[ranges]);
  for_each_range(node_faces.size(), static_cast<unsigned>(ranges), 20000, [&](std::size_t begin, std::size_t end, std::size_t r) {
    std::size_t k = offset[r];
    for_each_edge(begin, end, [&](auto h, std::size_t fi, std::size_t gi) {
      if(!sorted) props[k] = edge_value(h, fi, gi);
      ends[k++] = {fi, gi};
    });
  });
  if(!sorted) {
    d.graph = Dual_graph::Graph(boost::edges_are_unsorted_multi_pass, ends.begin(), ends.end(), props.begin(), n);
    measure_lengths();
    return d;
  }
  d.graph = Dual_graph::Graph(boost::edges_are_sorted, ends.begin(), ends.end(), n, ends.size());
  std::vector<std::pair<std::size_t, std::size_t>>().swap(ends);
  for_each_range(node_faces.size(), static_cast<unsigned>(ranges), 20000, [&](std::size_t begin, std::size_t end, std::size_t r) {
    std::size_t k = offset[r];
    for_each_edge(begin, end, [&](auto h, std::size_t fi, std::size_t gi) {
      d.graph[Dual_graph::Graph::edge_descriptor(fi, k++)] = edge_value(h, fi, gi);
    });
  });
  measure_lengths();
  return d;
}

/// Dijkstra's searches (Boost.Graph's) for geodesic distances on one dual graph, the sum of
/// centroid-to-centroid lengths, that keep their state from one search to the next: a search
/// resets only the faces the previous one reached, so one that stays near its sources costs in
/// proportion to what it reaches, not to the size of the mesh.
class Geodesic_search
{
  using Graph = Dual_graph::Graph;
  using Vertex = boost::graph_traits<Graph>::vertex_descriptor;
  using Index_map = boost::property_map<Graph, boost::vertex_index_t>::const_type;

  struct Radius_reached
  {};

  // Records the faces reached and settled, and ends the search once the nearest unsettled face
  // lies beyond the radius.
  struct Recorder : boost::default_dijkstra_visitor
  {
    Geodesic_search* search;
    template <typename G>
    void discover_vertex(Vertex v, const G&) const
    {
      search->m_reached.push_back(static_cast<std::uint32_t>(v));
    }
    template <typename G>
    void examine_vertex(Vertex v, const G&) const
    {
      if(search->m_distance[v] > search->m_radius) throw Radius_reached();
      search->m_settled.push_back(static_cast<std::uint32_t>(v));
    }
  };

  struct Allowed_vertex
  {
    const std::vector<char>* mask = nullptr;
    bool operator()(Vertex v) const { return (*mask)[v] != 0; }
  };

public:
  /// Faces by index, 32 bits each (as the predecessors and heap places below): a mesh of 2^32
  /// faces would not fit in memory.
  using Face_list = std::vector<std::uint32_t>;

  explicit Geodesic_search(const Dual_graph& d)
    : m_dual(&d), m_distance(d.number_of_faces(), std::numeric_limits<double>::infinity()),
      m_predecessor(d.number_of_faces()), m_colour(d.number_of_faces(), boost::get(boost::vertex_index, d.graph)),
      m_again(d.number_of_faces(), 0), m_heap_index(d.number_of_faces(), 0)
  {
    for(std::size_t f = 0; f < m_predecessor.size(); ++f) m_predecessor[f] = static_cast<std::uint32_t>(f);
  }

  /// Distances from `sources` through the faces with `allowed[f]` only, and the shortest-path
  /// tree. With `radius`, the search stops there: distances up to `radius` are exact, beyond
  /// it a face has +infinity or a value above `radius`.
  void run(const std::vector<std::size_t>& sources, const std::vector<char>& allowed,
           double radius = std::numeric_limits<double>::infinity())
  {
    for(std::size_t f : m_reached) {
      m_distance[f] = std::numeric_limits<double>::infinity();
      m_predecessor[f] = static_cast<std::uint32_t>(f);
      boost::put(m_colour, static_cast<Vertex>(f), boost::two_bit_white);
    }
    m_reached.clear();
    m_settled.clear();
    m_radius = radius;
    m_exhausted = true;
    std::vector<Vertex> starts;
    for(std::size_t s : sources)
      if(allowed[s]) {
        starts.push_back(static_cast<Vertex>(s));
        m_distance[s] = 0;
      }
    search(starts, allowed);
  }

  /// The result of `run(sources, allowed)` after faces were taken out of the set the last search
  /// ran on (`allowed` being what is left of it, `sources` the same): only the faces whose
  /// shortest path ran through a face taken out are searched again, from their neighbours whose
  /// path did not. Cutting a part off changes the paths of a few faces around it, and a full
  /// search per cut was half of the decomposition's time on a mesh with many cuts. The
  /// distances are those of a full search; among equally short paths, the tree may keep another.
  void run_after_removal(const std::vector<std::size_t>& sources, const std::vector<char>& allowed)
  {
    if(!m_exhausted) return run(sources, allowed);
    // The settled faces come after their predecessors: a face whose path runs through a face
    // taken out has such a face, or a face searched again, just before it.
    std::vector<std::size_t> again;
    for(std::size_t f : m_settled) {
      const std::size_t p = m_predecessor[f];
      if(allowed[f] && p != f && (!allowed[p] || m_again[p])) {
        m_again[f] = 1;
        again.push_back(f);
      }
    }
    const auto forget = [&](std::size_t f) {
      m_distance[f] = std::numeric_limits<double>::infinity();
      m_predecessor[f] = static_cast<std::uint32_t>(f);
      boost::put(m_colour, static_cast<Vertex>(f), boost::two_bit_white);
    };
    for(std::size_t f : m_reached)
      if(!allowed[f]) forget(f);
    for(std::size_t f : again) forget(f);
    const auto dropped = [&](std::size_t f) { return !allowed[f] || m_again[f]; };
    m_settled.erase(std::remove_if(m_settled.begin(), m_settled.end(), dropped), m_settled.end());
    m_reached.erase(std::remove_if(m_reached.begin(), m_reached.end(), dropped), m_reached.end());
    if(again.empty()) return;
    // Each face searched again starts at its best distance through a face that is not.
    std::vector<Vertex> starts;
    for(std::size_t f : again) {
      m_dual->for_each_neighbour_and_length(f, [&](std::size_t g, const Dual_edge&, double length) {
        if(!allowed[g] || m_again[g] || !(m_distance[g] + length < m_distance[f])) return;
        m_distance[f] = m_distance[g] + length;
        m_predecessor[f] = static_cast<std::uint32_t>(g);
      });
      if(m_distance[f] < std::numeric_limits<double>::infinity()) starts.push_back(static_cast<Vertex>(f));
    }
    Face_list kept;
    kept.swap(m_settled);
    search(starts, m_again);
    for(std::size_t f : again) m_again[f] = 0;
    // Both lists are by nondecreasing distance.
    Face_list settled(kept.size() + m_settled.size());
    std::merge(kept.begin(), kept.end(), m_settled.begin(), m_settled.end(), settled.begin(),
               [&](std::size_t a, std::size_t b) { return m_distance[a] < m_distance[b]; });
    m_settled.swap(settled);
  }

  /// By face index, +infinity where the last search did not reach.
  const std::vector<double>& distances() const { return m_distance; }
  double distance(std::size_t f) const { return m_distance[f]; }
  /// The faces the last search reached (a finite distance), in the order it found them.
  const Face_list& reached() const { return m_reached; }
  /// The faces whose distance is final, by non-decreasing distance: all within the radius.
  const Face_list& settled() const { return m_settled; }
  /// Whether the last search settled every face it could reach (it did not stop at its radius).
  bool exhausted() const { return m_exhausted; }

  /// The faces on the shortest path from the nearest source to `target`, source first.
  std::vector<std::size_t> path_to(std::size_t target) const
  {
    std::vector<std::size_t> path = {target};
    while(m_predecessor[path.back()] != path.back()) path.push_back(m_predecessor[path.back()]);
    return std::vector<std::size_t>(path.rbegin(), path.rend());
  }

private:
  // Dijkstra from `starts`, at the distances they have, through the faces with `allowed[f]`:
  // boost::dijkstra_shortest_paths_no_init's own steps (its 4-ary heap, visitor and
  // breadth_first_visit), with the heap's index map kept from one search to the next. That
  // function allocates and zeroes one entry per face for every search: on PSB 305 (55k faces,
  // a thousand short searches per grid) a fifth of all the work.
  void search(const std::vector<Vertex>& starts, const std::vector<char>& allowed)
  {
    if(starts.empty()) return;
    const Graph& g = m_dual->graph;
    const boost::filtered_graph<Graph, boost::keep_all, Allowed_vertex> fg(g, boost::keep_all(), Allowed_vertex{&allowed});
    const Index_map index = boost::get(boost::vertex_index, g);
    const auto distance = boost::make_iterator_property_map(m_distance.begin(), index);
    const auto predecessor = boost::make_iterator_property_map(m_predecessor.begin(), index);
    const auto length = boost::make_iterator_property_map(m_dual->edge_length.cbegin(), boost::get(boost::edge_index, g));
    using Heap_index = boost::iterator_property_map<std::vector<std::uint32_t>::iterator, Index_map>;
    using Queue = boost::d_ary_heap_indirect<Vertex, 4, Heap_index, decltype(distance), std::less<double>>;
    Queue queue(distance, Heap_index(m_heap_index.begin(), index), std::less<double>());
    boost::detail::dijkstra_bfs_visitor<Recorder, Queue, decltype(length), decltype(predecessor), decltype(distance),
                                        boost::closed_plus<double>, std::less<double>>
        visitor(Recorder{{}, this}, queue, length, predecessor, distance, boost::closed_plus<double>(),
                std::less<double>(), 0.0);
    try {
      boost::breadth_first_visit(fg, starts.begin(), starts.end(), queue, visitor, m_colour);
    } catch(const Radius_reached&) {
      m_exhausted = false;
    }
  }

  const Dual_graph* m_dual;
  std::vector<double> m_distance;
  std::vector<std::uint32_t> m_predecessor;
  boost::two_bit_color_map<Index_map> m_colour;
  Face_list m_reached, m_settled;
  std::vector<char> m_again; // the faces `run_after_removal` searches again
  std::vector<std::uint32_t> m_heap_index; // each queued face's place in the heap (only those are read)
  double m_radius = std::numeric_limits<double>::infinity();
  bool m_exhausted = true;
};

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
