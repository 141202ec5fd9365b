// SPDX-License-Identifier: GPL-3.0-or-later
// One level of the decomposition (paper section 5, then the clean-up and section 6), and parts
// of parts: every part of a level decomposed again by the same principle, on its own faces, with
// the same signature, until the exit test refuses or the depth limit is reached.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PART_HIERARCHY_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PART_HIERARCHY_H

#include <CGAL_ext/Poisson_segmentation/internal/boundary_refinement.h>
#include <CGAL_ext/Poisson_segmentation/internal/core_face.h>
#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>
#include <CGAL_ext/Poisson_segmentation/internal/part_merging.h>
#include <CGAL_ext/Poisson_segmentation/internal/recursive_decomposition.h>
#include <CGAL_ext/Poisson_segmentation/internal/reporting.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

struct Level_parameters
{
  Decomposition_parameters decomposition; ///< of the first level; `part_exit_threshold` below it
  double part_exit_threshold = defaults::part_exit_threshold;
  int max_depth = defaults::max_depth;
  std::size_t min_faces = 0; ///< parts with fewer faces are merged, at every level
  bool refine = defaults::refine_boundaries;
  Refinement_parameters refinement;
};

/// A node of the hierarchy before labels are global: by label of one problem.
struct Part_node
{
  int parent = -1;
  int level = 1;
  double w_diff = 0;
};

// The w_diff of the cut that made each part of `recursive_decomposition` (by label, 0 for the
// main part): parts are numbered in the order of the cuts that did not extend an earlier part.
inline std::vector<double> cut_w_diffs(const std::vector<Decomposition_step>& log, std::size_t labels)
{
  std::vector<double> w(labels, 0.0);
  std::size_t part = 0;
  for(const Decomposition_step& step : log)
    if(step.cut && step.extends_part == 0 && ++part < labels) w[part] = step.w_diff;
  return w;
}

// Per-label values through `merge_small_parts`' renumbering: merged labels' values are dropped.
inline std::vector<double> renumber_values(const std::vector<double>& values, const std::vector<int>& renumbered,
                                           std::size_t labels)
{
  std::vector<double> out(labels, 0.0);
  for(std::size_t l = 0; l < renumbered.size() && l < values.size(); ++l)
    if(renumbered[l] >= 0) out[renumbered[l]] = values[l];
  return out;
}

// The boundary of every part (label >= 1 of `k`) refined (paper section 6), labels made
// connected and small parts merged again; returns the number of labels, `renumbered` as
// `merge_small_parts` gives it (the identity when nothing was refined).
inline std::size_t refine_level(const Dual_graph& d, std::vector<int>& label, std::size_t k, const Level_parameters& p,
                                Poisson_segmentation_statistics& stats, std::vector<int>* renumbered = nullptr)
{
  if(renumbered) {
    renumbered->resize(k);
    for(std::size_t l = 0; l < k; ++l) (*renumbered)[l] = static_cast<int>(l);
  }
  if(!p.refine || k < 2) return k;
  const auto start = std::chrono::steady_clock::now();
  Refinement_workspace workspace(d);
  for(int part = 1; part < static_cast<int>(k); ++part)
    stats.refinements.push_back(refine_part_boundary(d, label, part, p.refinement, workspace));
  keep_parts_connected(d, label);
  k = merge_small_parts(d, label, p.min_faces, renumbered);
  stats.seconds_refinement += seconds_since(start);
  return k;
}

// One level on the faces with `in_component` (one connected piece of `d`): decomposed from
// `core`, small parts merged, every part's boundary refined, labels made connected. Returns the
// number of labels (main part 0); `w_diff` gets the w_diff of each part's cut.
inline std::size_t decompose_level(const Dual_graph& d, const std::vector<double>& signature,
                                   const std::vector<char>& in_component, std::size_t core, int level,
                                   const Level_parameters& p, std::vector<int>& label, std::vector<double>& w_diff,
                                   std::vector<Decomposition_step>& log, Poisson_segmentation_statistics& stats,
                                   std::vector<std::size_t> core_region = {})
{
  auto start = std::chrono::steady_clock::now();
  Decomposition_parameters dp = p.decomposition;
  if(level > 1) dp.exit_threshold = p.part_exit_threshold;
  dp.core_face = core;
  dp.core_region = std::move(core_region);
  std::vector<Decomposition_step> level_log;
  const std::size_t labels = recursive_decomposition(d, signature, in_component, dp, label, &level_log);
  for(Decomposition_step& step : level_log) step.level = level;
  log.insert(log.end(), level_log.begin(), level_log.end());
  std::vector<int> renumbered;
  std::size_t k = merge_small_parts(d, label, p.min_faces, &renumbered);
  w_diff = renumber_values(cut_w_diffs(level_log, labels), renumbered, k);
  stats.seconds_decomposition += seconds_since(start);

  k = refine_level(d, label, k, p, stats, &renumbered);
  w_diff = renumber_values(w_diff, renumbered, k);
  return k;
}

// The faces of `faces` (ascending) as a problem of their own: the dual graph restricted to
// them, renumbered in their order. `local_face` (size n, all n) is scratch, left as found.
inline void restrict_dual_graph(const Dual_graph& d, const std::vector<std::size_t>& faces,
                                std::vector<std::size_t>& local_face, Dual_graph& sub)
{
  const std::size_t m = faces.size(), none = local_face.size();
  for(std::size_t i = 0; i < m; ++i) local_face[faces[i]] = i;
  sub.centroid.resize(m);
  sub.normal.resize(m);
  sub.area.resize(m);
  sub.length_unit = d.length_unit;
  sub.crease_denoising_steps = d.crease_denoising_steps;
  // Counted first, so that the edge lists are allocated once at their size: at this stage they
  // set the peak memory.
  std::size_t edges = 0;
  for(std::size_t f : faces)
    d.for_each_neighbour(f, [&](std::size_t h, const Dual_edge&) { edges += local_face[h] != none; });
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  std::vector<Dual_edge> props;
  ends.reserve(edges);
  props.reserve(edges);
  sub.edge_length.clear();
  sub.edge_length.reserve(edges);
  for(std::size_t i = 0; i < m; ++i) {
    const std::size_t f = faces[i];
    sub.centroid[i] = d.centroid[f];
    sub.normal[i] = d.normal[f];
    sub.area[i] = d.area[f];
    d.for_each_neighbour_and_length(f, [&](std::size_t h, const Dual_edge& e, double length) {
      if(local_face[h] == none) return;
      ends.emplace_back(i, local_face[h]);
      props.push_back(e);
      sub.edge_length.push_back(static_cast<std::uint32_t>(length));
    });
  }
  sub.graph = Dual_graph::Graph(boost::edges_are_sorted, ends.begin(), ends.end(), props.begin(), m, edges);
  for(std::size_t f : faces) local_face[f] = none;
}

// Decomposes every label of `label` (`nodes` of them, of level `level`) again, within its own
// faces and from its own face of highest signature. A part keeps what is not cut from it; the
// parts cut get the next labels, their nodes appended with the part as parent. Steps go to
// `log` with faces in `d`'s numbering.
inline void subdivide_parts(const Dual_graph& d, const std::vector<double>& signature, std::vector<int>& label,
                            std::vector<Part_node>& nodes, int level, const Level_parameters& p,
                            std::vector<Decomposition_step>& log, Poisson_segmentation_statistics& stats)
{
  if(level >= p.max_depth) return;
  const std::size_t n = d.number_of_faces(), parts = nodes.size();
  std::vector<std::vector<std::size_t>> faces_of(parts);
  for(std::size_t f = 0; f < n; ++f)
    if(label[f] >= 0) faces_of[label[f]].push_back(f);
  std::vector<std::size_t> local_face(n, n);
  for(std::size_t part = 0; part < parts; ++part) {
    const std::vector<std::size_t>& faces = faces_of[part];
    if(faces.size() < 2 * p.min_faces || faces.size() < 2) continue; // no two parts could survive
    // A part of most of the graph is decomposed on the graph itself, its faces marked: a copy
    // would hold nearly the whole graph twice (8 MB of PSB 305's peak, 55k faces). Either way
    // the faces keep their order, so every tie resolves alike and the labels are the same.
    const bool in_place = 2 * faces.size() > n;
    Dual_graph sub;
    std::vector<double> sub_signature;
    std::vector<char> in_part;
    if(in_place) {
      in_part.assign(n, 0);
      for(std::size_t f : faces) in_part[f] = 1;
    } else {
      restrict_dual_graph(d, faces, local_face, sub);
      sub_signature.resize(faces.size());
      for(std::size_t i = 0; i < faces.size(); ++i) sub_signature[i] = signature[faces[i]];
      in_part.assign(faces.size(), 1);
    }
    const Dual_graph& pd = in_place ? d : sub;
    const std::vector<double>& part_signature = in_place ? signature : sub_signature;
    const auto face_of = [&](std::size_t f) { return in_place ? f : faces[f]; };
    std::vector<int> sub_label;
    std::vector<double> w_diff;
    std::vector<Decomposition_step> sub_log;
    const std::size_t first_refinement = stats.refinements.size();
    const std::size_t k = decompose_level(pd, part_signature, in_part, max_signature_face(part_signature, in_part),
                                          level + 1, p, sub_label, w_diff, sub_log, stats);
    for(Decomposition_step& step : sub_log) {
      step.core_face = face_of(step.core_face);
      step.far_face = face_of(step.far_face);
      step.peak_face = face_of(step.peak_face);
    }
    log.insert(log.end(), sub_log.begin(), sub_log.end());
    if(k < 2) continue;
    std::vector<Part_node> sub_nodes(k);
    for(std::size_t q = 1; q < k; ++q) sub_nodes[q] = {0, level + 1, w_diff[q]};
    subdivide_parts(pd, part_signature, sub_label, sub_nodes, level + 1, p, log, stats);
    // Sub-label 0 stays `part`; sub-label q becomes the next free label.
    const int first_new = static_cast<int>(nodes.size()) - 1;
    for(std::size_t i = first_refinement; i < stats.refinements.size(); ++i)
      stats.refinements[i].part = stats.refinements[i].part > 0 ? first_new + stats.refinements[i].part : static_cast<int>(part);
    for(std::size_t i = 0; i < pd.number_of_faces(); ++i)
      if(sub_label[i] > 0) label[face_of(i)] = first_new + sub_label[i];
    for(std::size_t q = 1; q < sub_nodes.size(); ++q) {
      Part_node node = sub_nodes[q];
      node.parent = node.parent == 0 ? static_cast<int>(part) : first_new + node.parent;
      nodes.push_back(node);
    }
  }
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PART_HIERARCHY_H
