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
#include <map>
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
/// above it) onto the creases of the mesh of `d` by the refinement's minimum cut (Eq. 13-14),
/// in a band of half-width `band` (the geometry's units) on either side. Level by level from
/// the first: at level L a part and its parent trade faces only among their faces at depth L,
/// so that the labels at depth d still refine those at depth d - 1.
inline void refine_transferred_boundaries(const Dual_graph& d, std::vector<int>& label,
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
  const std::size_t n = d.number_of_faces();
  int deepest = 0;
  for(const Segmented_part& part : parts) deepest = (std::max)(deepest, part.level);
  Refinement_workspace w(d);
  std::vector<int> side(n, -1), before;
  std::vector<char> region(n, 0), mark(n, 0);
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
      for(std::size_t f : faces_of[l]) {
        side[f] = 1;
        r.part_area += d.area[f];
      }
      for(std::size_t f : faces_of[parent]) side[f] = 0;
      for(std::size_t f : both) region[f] = 1;
      r.faces[1] = faces_of[l].size();
      r.faces[0] = faces_of[parent].size();
      for(std::size_t f : both) {
        bool on_boundary = false;
        d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) { on_boundary |= side[g] >= 0 && side[g] != side[f]; });
        if(on_boundary) r.boundary.push_back(f);
      }
      if(!r.boundary.empty() && r.part_area > 0) {
        before = side;
        Refinement_parameters q = p;
        q.band = band / std::sqrt(r.part_area);
        std::vector<std::size_t> band_faces;
        Refinement_report report = refine_in_region(d, side, 1, r, q, w, &band_faces);
        join_islands(d, band_faces, side, before, mark);
        report.part = static_cast<int>(l);
        report.moved_to_part = report.moved_to_main = 0;
        for(std::size_t f : band_faces) {
          if(side[f] == before[f]) continue;
          (side[f] == 1 ? report.moved_to_part : report.moved_to_main) += 1;
          label[f] = side[f] == 1 ? static_cast<int>(l) : static_cast<int>(parent);
        }
        stats.refinements.push_back(report);
      }
      faces_of[l].clear();
      faces_of[parent].clear();
      for(std::size_t f : both) {
        (side[f] == 1 ? faces_of[l] : faces_of[parent]).push_back(f);
        side[f] = -1;
        region[f] = 0;
      }
    }
  }
}

/// Level by level from the first, keeps the largest connected piece of the faces of each part
/// at that depth (the part with its descendants); every other piece joins the part at that
/// depth with which it shares the most edges (the lowest label on ties) among those within the
/// same part one level up, so that the labels stay nested. The carried labels can leave a face
/// or two of a thin part apart from it.
inline void keep_nested_parts_connected(const Dual_graph& d, std::vector<int>& label,
                                        const std::vector<Segmented_part>& parts)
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
        d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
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
        d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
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
  const Dual_graph dual = build_dual_graph(tm, geometry, np, settings.dual_graph);
  stats.seconds_dual_graph += seconds_since(start);
  if(settings.refine) {
    start = std::chrono::steady_clock::now();
    stats.refinements.clear();
    refine_transferred_boundaries(dual, label, parts, stats.main_part_labels, 2 * copy.edge_length, settings.refinement, stats);
    stats.seconds_refinement += seconds_since(start);
  }
  keep_nested_parts_connected(dual, label, parts);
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
