// SPDX-License-Identifier: GPL-3.0-or-later
// Large meshes, coarse to fine: the decomposition runs on a simplified copy
// (`mesh_simplification.h`), each face takes the label of the copy's face it lies on, and each
// part's boundary moves onto the full mesh's creases by a minimum cut in a narrow band.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_COARSE_TO_FINE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_COARSE_TO_FINE_H

#include <CGAL_ext/Poisson_segmentation/internal/boundary_refinement.h>
#include <CGAL_ext/Poisson_segmentation/internal/consensus.h>
#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_simplification.h>
#include <CGAL_ext/Poisson_segmentation/internal/reporting.h>
#include <CGAL_ext/Poisson_segmentation/internal/segmentation_engine.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/internal/signature_engine.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// Whether `tm` is decomposed on a simplified copy: more than twice `coarse_faces` faces.
template <typename TriangleMesh>
bool decomposed_coarse_to_fine(const TriangleMesh& tm, const Segmentation_settings& s)
{
  return s.coarse_faces > 0 && s.method == Segmentation_method::RECURSIVE_POISSON &&
         static_cast<double>(num_faces(tm)) > 2.0 * static_cast<double>(s.coarse_faces);
}

/// The faces next to each face of a triangle mesh, three per face by index (`none` across a
/// border): all that the labels' clean-up needs of the whole mesh, a tenth of its dual graph.
struct Face_adjacency
{
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> neighbour;

  std::size_t number_of_faces() const { return neighbour.size() / 3; }

  /// Calls `f(neighbour, slot)` for every face next to face `face`.
  template <typename Function>
  void for_each_neighbour(std::size_t face, const Function& f) const
  {
    for(std::size_t k = 3 * face; k < 3 * face + 3; ++k)
      if(neighbour[k] != none) f(static_cast<std::size_t>(neighbour[k]), k);
  }
};

template <typename TriangleMesh, typename NamedParameters>
Face_adjacency face_adjacency(const TriangleMesh& tm, const NamedParameters& np, unsigned threads)
{
  using Face = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::vector<Face> all(faces(tm).begin(), faces(tm).end());
  Face_adjacency a;
  a.neighbour.assign(3 * all.size(), Face_adjacency::none);
  for_each_range(all.size(), threads, 20000, [&](std::size_t begin, std::size_t end, std::size_t) {
    for(std::size_t i = begin; i < end; ++i) {
      const std::size_t fi = static_cast<std::size_t>(get(fim, all[i]));
      std::size_t k = 3 * fi;
      for(auto h : CGAL::halfedges_around_face(halfedge(all[i], tm), tm)) {
        if(k == 3 * fi + 3) break; // a triangle mesh: `simplified_copy` checked
        const auto g = face(opposite(h, tm), tm);
        if(g != boost::graph_traits<TriangleMesh>::null_face() && static_cast<std::size_t>(get(fim, g)) != fi)
          a.neighbour[k] = static_cast<std::uint32_t>(get(fim, g));
        ++k;
      }
    }
  });
  return a;
}

/// The dual graph of the faces near the carried boundaries, on which their refinement runs
/// (`build_dual_graph` on a subset): each node's face, each face's node (`none` outside), and
/// the nodes next to a face left out. `closed`: no node is, so that every search runs on it as
/// on the whole mesh's graph.
struct Band_graph
{
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  Dual_graph dual;
  std::vector<std::size_t> face_of_node, node_of_face;
  std::vector<char> next_to_outside;
  bool closed = true;
};

/// The band graph of the faces within `radius` (along paths between centroids, the dual graph's
/// lengths up to the denoising) of a face whose neighbour has another label, and of the faces
/// next to those.
template <typename TriangleMesh, typename NamedParameters>
Band_graph band_graph(const TriangleMesh& tm, const Mesh_geometry& g, const NamedParameters& np,
                      const Dual_graph_settings& settings, const Face_adjacency& a, const std::vector<int>& label,
                      double radius)
{
  const std::size_t n = a.number_of_faces();
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  for(std::size_t f = 0; f < n; ++f) {
    bool boundary = false;
    a.for_each_neighbour(f, [&](std::size_t h, std::size_t) { boundary |= label[h] != label[f]; });
    if(boundary) {
      distance[f] = 0;
      queue.push({0.0, f});
    }
  }
  const auto centroid = [&](std::size_t f) {
    std::array<double, 3> c = {{0, 0, 0}};
    for(std::size_t v : g.faces[f])
      for(int k = 0; k < 3; ++k) c[k] += g.points[v][k] / 3;
    return c;
  };
  while(!queue.empty()) {
    const auto [d, f] = queue.top();
    queue.pop();
    if(d > radius) break;
    if(d > distance[f]) continue; // an older entry
    const std::array<double, 3> c = centroid(f);
    a.for_each_neighbour(f, [&, d = d](std::size_t h, std::size_t) {
      const std::array<double, 3> e = sub(centroid(h), c);
      const double through = d + std::sqrt(dot3(e, e));
      if(through < distance[h]) {
        distance[h] = through;
        queue.push({through, h});
      }
    });
  }
  Band_graph b;
  b.node_of_face.assign(n, Band_graph::none);
  for(std::size_t f = 0; f < n; ++f)
    if(distance[f] < std::numeric_limits<double>::infinity()) {
      b.node_of_face[f] = b.face_of_node.size();
      b.face_of_node.push_back(f);
    }
  b.next_to_outside.assign(b.face_of_node.size(), 0);
  for(std::size_t i = 0; i < b.face_of_node.size(); ++i)
    a.for_each_neighbour(b.face_of_node[i], [&](std::size_t h, std::size_t) {
      if(b.node_of_face[h] == Band_graph::none) b.next_to_outside[i] = 1;
    });
  b.closed = std::find(b.next_to_outside.begin(), b.next_to_outside.end(), 1) == b.next_to_outside.end();
  b.dual = build_dual_graph(tm, g, np, settings, &b.face_of_node);
  return b;
}

// Whether the refinement just made with workspace `w` searched as it would on the whole mesh's
// dual graph: it settled no node next to a face left out, and `band_half_widths` did not need
// the region's connected components, which the band graph does not hold whole.
inline bool searched_as_on_the_whole_mesh(const Band_graph& b, const Refinement_workspace& w)
{
  if(b.closed) return true;
  for(std::size_t f : w.search.settled())
    if(b.next_to_outside[f]) return false;
  return !w.components_needed;
}

// Band faces (`band`, by index) of side 0 or 1 of `side` that no face of their side outside the
// band reaches through their side's faces join the other side, so that the cut leaves no island;
// a side without faces outside the band is reached from the band faces that kept it.
inline void join_islands(const Dual_graph& d, const std::vector<std::size_t>& band, std::vector<int>& side,
                         const std::vector<int>& before, std::vector<char>& mark)
{
  for(std::size_t f : band) mark[f] = 1; // in the band
  for(int s = 0; s < 2; ++s) {
    std::vector<std::size_t> stack;
    for(std::size_t f : band) {
      if(side[f] != s) continue;
      bool rim = false;
      d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) { rim |= mark[g] == 0 && side[g] == s; });
      if(rim) stack.push_back(f);
    }
    if(stack.empty())
      for(std::size_t f : band)
        if(side[f] == s && before[f] == s) stack.push_back(f);
    for(std::size_t f : stack) mark[f] = 2;
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
        if(mark[g] == 1 && side[g] == s) {
          mark[g] = 2;
          stack.push_back(g);
        }
      });
    }
    for(std::size_t f : band)
      if(side[f] == s && mark[f] == 1) side[f] = 1 - s;
    for(std::size_t f : band) mark[f] = 1;
  }
  for(std::size_t f : band) mark[f] = 0;
}

/// Moves the boundary of every part with its parent (`parts`, by label, parents first; the
/// parent of a part of level 1 is its component's main part, the greatest of `main_parts` not
/// above it) onto the creases of the mesh by the refinement's minimum cut (Eq. 13-14), in a
/// band of half-width `band` (the geometry's units) on either side, on the band graph `b`;
/// `area` by face. Level by level from the first: at level L a part and its parent trade faces
/// only among their faces at depth L, so that the labels at depth d still refine those at depth
/// d - 1. Returns false, the labels then half refined, when a search left the band graph.
inline bool refine_transferred_boundaries(const Band_graph& b, const std::vector<double>& area, std::vector<int>& label,
                                          const std::vector<Segmented_part>& parts,
                                          const std::vector<std::size_t>& main_parts, double band,
                                          const Refinement_parameters& p, Poisson_segmentation_statistics& stats)
{
  auto parent_of = [&](std::size_t l) -> long {
    if(parts[l].parent >= 0) return parts[l].parent;
    long main = -1;
    for(std::size_t m : main_parts)
      if(m <= l) main = (std::max)(main, static_cast<long>(m));
    return main == static_cast<long>(l) ? -1 : main;
  };
  const Dual_graph& d = b.dual;
  const std::size_t n = label.size(), m = d.number_of_faces();
  int deepest = 0;
  for(const Segmented_part& part : parts) deepest = (std::max)(deepest, part.level);
  Refinement_workspace w(d);
  std::vector<int> side(m, -1), before; // by node
  std::vector<char> region(m, 0), mark(m, 0);
  std::vector<std::size_t> nodes;
  for(int level = 1; level <= deepest; ++level) {
    const std::vector<int> territory = labels_at_depth(label, parts, level);
    std::vector<std::vector<std::size_t>> faces_of(parts.size());
    for(std::size_t f = 0; f < n; ++f) faces_of[static_cast<std::size_t>(territory[f])].push_back(f);
    for(std::size_t l = 0; l < parts.size(); ++l) {
      if(parts[l].level != level || parent_of(l) < 0) continue;
      const std::size_t parent = static_cast<std::size_t>(parent_of(l));
      std::vector<std::size_t> both;
      std::merge(faces_of[l].begin(), faces_of[l].end(), faces_of[parent].begin(), faces_of[parent].end(),
                 std::back_inserter(both));
      Refinement_region r;
      r.region = &region;
      for(std::size_t f : faces_of[l]) r.part_area += area[f];
      r.faces[1] = faces_of[l].size();
      r.faces[0] = faces_of[parent].size();
      nodes.clear();
      for(std::size_t f : both) {
        const std::size_t i = b.node_of_face[f];
        if(i == Band_graph::none) continue;
        nodes.push_back(i);
        side[i] = territory[f] == static_cast<int>(l) ? 1 : 0;
        region[i] = 1;
      }
      for(std::size_t i : nodes) {
        bool on_boundary = false;
        d.for_each_neighbour(i, [&](std::size_t j, const Dual_edge&) { on_boundary |= side[j] >= 0 && side[j] != side[i]; });
        if(on_boundary) r.boundary.push_back(i);
      }
      if(!r.boundary.empty() && r.part_area > 0) {
        before = side;
        Refinement_parameters q = p;
        q.band = band / std::sqrt(r.part_area);
        std::vector<std::size_t> band_nodes;
        Refinement_report report = refine_in_region(d, side, 1, r, q, w, &band_nodes);
        if(!searched_as_on_the_whole_mesh(b, w)) return false;
        join_islands(d, band_nodes, side, before, mark);
        report.part = static_cast<int>(l);
        report.moved_to_part = report.moved_to_main = 0;
        for(std::size_t i : band_nodes) {
          if(side[i] == before[i]) continue;
          (side[i] == 1 ? report.moved_to_part : report.moved_to_main) += 1;
          label[b.face_of_node[i]] = side[i] == 1 ? static_cast<int>(l) : static_cast<int>(parent);
        }
        stats.refinements.push_back(report);
      }
      faces_of[l].clear();
      faces_of[parent].clear();
      for(std::size_t f : both) {
        const std::size_t i = b.node_of_face[f];
        const bool in_part = i == Band_graph::none ? territory[f] == static_cast<int>(l) : side[i] == 1;
        (in_part ? faces_of[l] : faces_of[parent]).push_back(f);
      }
      for(std::size_t i : nodes) {
        side[i] = -1;
        region[i] = 0;
      }
    }
  }
  return true;
}

/// Level by level from the first, keeps the largest connected piece of the faces of each part
/// at that depth (the part with its descendants); every other piece joins the part at that
/// depth with which it shares the most edges (the lowest label on ties) among those within the
/// same part one level up, so that the labels stay nested. The carried labels can leave a face
/// or two of a thin part apart from it.
template <typename Graph>
void keep_nested_parts_connected(const Graph& d, std::vector<int>& label, const std::vector<Segmented_part>& parts)
{
  const std::size_t n = d.number_of_faces();
  int deepest = 0;
  for(const Segmented_part& part : parts) deepest = (std::max)(deepest, part.level);
  std::vector<int> piece(n);
  std::vector<std::size_t> stack, order; // `order`: the faces piece by piece
  for(int level = 1; level <= deepest; ++level) {
    std::vector<int> t = labels_at_depth(label, parts, level);
    const std::vector<int> up = level > 1 ? labels_at_depth(label, parts, level - 1) : std::vector<int>(n, 0);
    // The pieces, and the largest of each part (the first found on ties).
    std::fill(piece.begin(), piece.end(), -1);
    std::vector<std::size_t> size, first;
    order.clear();
    std::vector<long> largest(parts.size(), -1);
    for(std::size_t s0 = 0; s0 < n; ++s0) {
      if(piece[s0] >= 0) continue;
      const int id = static_cast<int>(size.size());
      size.push_back(0);
      first.push_back(order.size());
      piece[s0] = id;
      stack.assign(1, s0);
      while(!stack.empty()) {
        const std::size_t f = stack.back();
        stack.pop_back();
        ++size[id];
        order.push_back(f);
        d.for_each_neighbour(f, [&](std::size_t g, const auto&) {
          if(piece[g] < 0 && t[g] == t[s0]) {
            piece[g] = id;
            stack.push_back(g);
          }
        });
      }
      long& best = largest[static_cast<std::size_t>(t[s0])];
      if(best < 0 || size[id] > size[static_cast<std::size_t>(best)]) best = id;
    }
    for(std::size_t id = 0; id < size.size(); ++id) {
      const auto begin = order.begin() + static_cast<long>(first[id]), end = begin + static_cast<long>(size[id]);
      const int own = t[*begin];
      if(largest[static_cast<std::size_t>(own)] == static_cast<long>(id)) continue;
      const std::vector<std::size_t> members(begin, end);
      std::map<int, std::size_t> shared;
      for(std::size_t f : members)
        d.for_each_neighbour(f, [&](std::size_t g, const auto&) {
          if(t[g] != own && up[g] == up[f]) ++shared[t[g]];
        });
      int target = -1;
      std::size_t most = 0;
      for(const auto& [l, count] : shared)
        if(count > most) {
          most = count;
          target = l;
        }
      if(target < 0) continue;
      for(std::size_t f : members) {
        label[f] = target;
        t[f] = target;
      }
    }
  }
}

/// The segmentation of a large mesh on a copy simplified to about `settings.coarse_faces`
/// faces, its labels carried to the mesh and each part's boundary refined on the mesh within
/// two of the copy's edge lengths of it. Returns false (and does nothing else) when `tm` is not
/// a triangle mesh; the caller then segments the mesh itself. `r` receives the copy's signature.
template <typename TriangleMesh, typename NamedParameters>
bool coarse_to_fine_segmentation(const TriangleMesh& tm, const Segmentation_settings& settings,
                                 const NamedParameters& np, Poisson_segmentation_statistics& stats,
                                 std::vector<Decomposition_step>* log, std::vector<Segmented_part>* hierarchy,
                                 Poisson_signature_result& r, std::vector<int>& label)
{
  const Stage_reporter report(settings.verbose);
  auto start = std::chrono::steady_clock::now();
  const Mesh_geometry geometry = signature_geometry(tm, np, settings.signature);
  Simplified_copy copy;
  if(!simplified_copy(geometry, settings.coarse_faces, settings.signature.threads, copy)) return false;
  const double seconds_simplification = seconds_since(start);
  report("simplification: ", geometry.faces.size(), " faces to ", copy.mesh.number_of_faces(), ", mean edge ",
         copy.edge_length, ", ", seconds_simplification, " s");

  std::vector<Segmented_part> parts;
  std::vector<Decomposition_step> steps;
  const std::vector<int> coarse_label =
      segment_mesh(copy.mesh, settings, CGAL::parameters::default_values(), stats, &steps, &parts, r);

  start = std::chrono::steady_clock::now();
  label.resize(copy.coarse_face.size());
  for(std::size_t f = 0; f < label.size(); ++f) label[f] = coarse_label[copy.coarse_face[f]];
  const Face_adjacency adjacency = face_adjacency(tm, np, settings.signature.threads);
  stats.seconds_dual_graph += seconds_since(start);
  if(settings.refine) {
    // The refinement's searches reach twice its band from a boundary. The band graph holds the
    // faces somewhat farther from the carried boundaries (a boundary moved at one level is
    // searched from at the next); in the rare case that a search leaves it, a wider one is built
    // and the refinement made again, so the labels are those of the whole mesh's dual graph.
    const double band = 2 * copy.edge_length;
    std::vector<double> area(label.size());
    for(std::size_t f = 0; f < area.size(); ++f) area[f] = face_area(geometry.faces[f], geometry.points);
    const std::vector<int> carried = label;
    for(double radius = 3 * band;; radius *= 2) {
      start = std::chrono::steady_clock::now();
      const Band_graph b = band_graph(tm, geometry, np, settings.dual_graph, adjacency, label, radius);
      stats.seconds_dual_graph += seconds_since(start);
      report("band graph: ", b.face_of_node.size(), " faces within ", radius, " of the carried boundaries, ",
             seconds_since(start), " s");
      start = std::chrono::steady_clock::now();
      stats.refinements.clear();
      const bool done =
          refine_transferred_boundaries(b, area, label, parts, stats.main_part_labels, band, settings.refinement, stats);
      stats.seconds_refinement += seconds_since(start);
      if(done) break;
      label = carried;
    }
  }
  keep_nested_parts_connected(adjacency, label, parts);
  for(Segmented_part& part : parts) part.faces = 0;
  for(int l : label) ++parts[static_cast<std::size_t>(l)].faces;
  for(Decomposition_step& step : steps) {
    step.core_face = copy.origin[step.core_face];
    step.far_face = copy.origin[step.far_face];
    step.peak_face = copy.origin[step.peak_face];
  }
  stats.simplified_faces = copy.mesh.number_of_faces();
  stats.seconds_simplification = seconds_simplification;
  report("coarse to fine: the copy's labels on ", label.size(), " faces, boundaries refined, ",
         seconds_since(start), " s");
  if(log) *log = std::move(steps);
  if(hierarchy) *hierarchy = std::move(parts);
  return true;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_COARSE_TO_FINE_H
