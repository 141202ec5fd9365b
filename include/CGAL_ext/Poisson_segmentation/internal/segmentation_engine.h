// SPDX-License-Identifier: GPL-3.0-or-later
// The segmentation's engine: with the settings read once (`settings.h`), every connected
// component decomposed (paper section 5), refined (section 6) and cleaned up on its own.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SEGMENTATION_ENGINE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SEGMENTATION_ENGINE_H

#include <CGAL_ext/Poisson_segmentation/internal/boundary_refinement.h>
#include <CGAL_ext/Poisson_segmentation/internal/core_face.h>
#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>
#include <CGAL_ext/Poisson_segmentation/internal/gorelick_decomposition.h>
#include <CGAL_ext/Poisson_segmentation/internal/part_merging.h>
#include <CGAL_ext/Poisson_segmentation/internal/part_hierarchy.h>
#include <CGAL_ext/Poisson_segmentation/internal/recursive_decomposition.h>
#include <CGAL_ext/Poisson_segmentation/internal/reporting.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/internal/signature_engine.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

// One connected component as a problem of its own: faces and vertices renumbered in their
// order, the dual graph's edges kept in their order.
struct Component_problem
{
  Dual_graph dual;
  Mesh_geometry geometry;
  std::vector<double> signature;
};

// `faces` ascending; `local_face` (size n, all n) and `local_vertex` (size of the points) are
// scratch maps, left as they were found.
inline void extract_component(const Dual_graph& d, const Mesh_geometry& g, const std::vector<double>& signature,
                              const std::vector<std::size_t>& faces, std::vector<std::size_t>& local_face,
                              std::vector<std::size_t>& local_vertex, Component_problem& p)
{
  restrict_dual_graph(d, faces, local_face, p.dual);
  const std::size_t m = faces.size();
  p.geometry = Mesh_geometry();
  std::vector<std::size_t> counts(m);
  for(std::size_t i = 0; i < m; ++i) counts[i] = g.faces[faces[i]].size();
  p.geometry.faces.allocate(counts);
  p.signature.resize(m);
  std::vector<std::size_t> used;
  for(std::size_t i = 0; i < m; ++i) {
    std::uint32_t* slot = p.geometry.faces.vertices_of(i);
    for(std::size_t v : g.faces[faces[i]]) {
      if(local_vertex[v] == 0) {
        used.push_back(v);
        p.geometry.points.push_back(g.points[v]);
        local_vertex[v] = p.geometry.points.size(); // 1-based: 0 is "not seen"
      }
      *slot++ = static_cast<std::uint32_t>(local_vertex[v] - 1);
    }
    p.signature[i] = signature[faces[i]];
  }
  for(std::size_t v : used) local_vertex[v] = 0;
}

// The decomposition's log of one component as one verbose line.
inline std::string describe_cuts(const std::vector<Decomposition_step>& log)
{
  std::ostringstream cuts;
  cuts.precision(3);
  std::size_t made = 0;
  for(const Decomposition_step& step : log)
    if(step.cut) {
      cuts << (made++ ? ", " : "") << step.w_diff;
      if(step.level > 1) cuts << " (level " << step.level << ")";
      if(step.extends_part > 0) cuts << " (extends part " << step.extends_part << ")";
    }
  std::ostringstream line;
  if(!log.empty()) line << "core face " << log.front().core_face << ", ";
  line << log.size() << " passes, " << made << " cuts, w_diff " << (made ? cuts.str() : std::string("-"));
  return line.str();
}

// Labels 0..k-1 (main part 0) of the faces with `in_component` of a dual graph that may hold
// other faces; returns k, with the hierarchy's node of every label in `nodes`. `local` is -1
// outside the component.
inline std::size_t segment_component(const Dual_graph& d, const Mesh_geometry& g, const std::vector<double>& signature,
                                     const std::vector<char>& in_component, std::size_t component_faces,
                                     const Poisson_signature_result& r, const Voxel_regions& regions,
                                     const Segmentation_settings& s, std::vector<int>& local, std::vector<Part_node>& nodes,
                                     std::vector<Decomposition_step>& log, Poisson_segmentation_statistics& stats)
{
  Level_parameters p;
  p.decomposition = s.decomposition;
  p.part_exit_threshold = s.part_exit_threshold;
  p.max_depth = s.max_depth;
  p.min_faces = static_cast<std::size_t>(std::ceil(s.min_part_size * component_faces));
  p.refine = s.refine;
  p.refinement = s.refinement;
  if(s.method == Segmentation_method::GORELICK) {
    const auto start = std::chrono::steady_clock::now();
    gorelick_decomposition(d, signature, in_component, s.gorelick_fraction, local);
    const std::size_t coarse = merge_small_parts(d, local, p.min_faces);
    stats.seconds_decomposition += seconds_since(start);
    nodes.assign(refine_level(d, local, coarse, p, stats), Part_node());
    return nodes.size();
  }
  // The core face and, with the package's core selection, the core region around it.
  const Core_choice core = s.core_selection == Core_face_selection::NEAREST_TO_DEEPEST_VOXEL
                               ? deepest_voxel_core(d, g, r.grid, r.solution.potential, regions, s.signature.ring, signature,
                                                    in_component, s.core_region_slack)
                               : Core_choice{max_signature_face(signature, in_component), {}};
  std::vector<double> w_diff;
  const std::size_t k = decompose_level(d, signature, in_component, core.face, 1, p, local, w_diff, log, stats, core.region);
  nodes.assign(k, Part_node());
  for(std::size_t l = 1; l < k; ++l) nodes[l].w_diff = w_diff[l];
  subdivide_parts(d, signature, local, nodes, 1, p, log, stats);
  return nodes.size();
}

// The labels by face index, every component segmented on its own; labels of different
// components are disjoint, components numbered largest first, the main part first in each.
// `prebuilt` is the dual graph of `r.geometry` when the caller has it (it does not depend on
// the grid); otherwise it is built here.
template <typename TriangleMesh, typename NamedParameters>
std::vector<int> segment_components(const TriangleMesh& tm, const Poisson_signature_result& r,
                                    const Segmentation_settings& s, const NamedParameters& np,
                                    Poisson_segmentation_statistics& stats, std::vector<Decomposition_step>* log,
                                    std::vector<Segmented_part>* hierarchy, const Dual_graph* prebuilt = nullptr)
{
  const Stage_reporter report(s.verbose);
  auto start = std::chrono::steady_clock::now();
  Dual_graph built;
  if(prebuilt == nullptr) built = build_dual_graph(tm, *r.geometry, np, s.dual_graph);
  const Dual_graph& dual = prebuilt ? *prebuilt : built;
  const std::size_t n = dual.number_of_faces();
  std::vector<char> real_face(n);
  for(std::size_t f = 0; f < n; ++f) real_face[f] = r.geometry->faces[f].size() >= 3;
  std::vector<int> component;
  const std::size_t components = dual_connected_components(dual, component, real_face);
  stats.seconds_dual_graph = seconds_since(start);
  stats.crease_denoising_steps = dual.crease_denoising_steps;
  report("dual graph: ", n, " faces, ", components, " connected components, ", dual.crease_denoising_steps,
         " pairs of denoising steps, ", stats.seconds_dual_graph, " s");

  // Components largest first; among equals, the one with the smallest face index.
  std::vector<std::vector<std::size_t>> faces_of(components);
  for(std::size_t f = 0; f < n; ++f)
    if(component[f] >= 0) faces_of[static_cast<std::size_t>(component[f])].push_back(f);
  std::vector<std::size_t> order(components);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return faces_of[a].size() > faces_of[b].size(); });

  // Several components: each is segmented as its own problem (its faces renumbered in their
  // order, so ties resolve as on the whole mesh) and costs in proportion to its size, not the
  // mesh's: a scan in hundreds of pieces stays linear. A component of most of the mesh is
  // segmented on the mesh's own graph, its faces marked, rather than on a copy of nearly all of it.
  const bool use_regions = s.method == Segmentation_method::RECURSIVE_POISSON &&
                           s.core_selection == Core_face_selection::NEAREST_TO_DEEPEST_VOXEL;
  const Voxel_regions regions = use_regions ? voxel_regions(r.grid, r.solution.potential) : Voxel_regions();
  std::vector<std::size_t> local_face(components > 1 ? n : 0, n), local_vertex(components > 1 ? r.geometry->points.size() : 0);
  Component_problem sub;

  std::vector<int> global(n, -1), local;
  std::vector<Segmented_part> parts;
  std::vector<Part_node> nodes;
  std::size_t next_label = 0;
  for(std::size_t c : order) {
    const bool whole = 2 * faces_of[c].size() > n;
    if(!whole) extract_component(dual, *r.geometry, r.face_signature, faces_of[c], local_face, local_vertex, sub);
    const Dual_graph& cd = whole ? dual : sub.dual;
    std::vector<char> in_component(cd.number_of_faces(), whole ? 0 : 1);
    if(whole)
      for(std::size_t f : faces_of[c]) in_component[f] = 1;
    auto global_face = [&](std::size_t f) { return whole ? f : faces_of[c][f]; };

    std::vector<Decomposition_step> component_log;
    const std::size_t k = segment_component(cd, whole ? *r.geometry : sub.geometry, whole ? r.face_signature : sub.signature,
                                            in_component, faces_of[c].size(), r, regions, s, local, nodes, component_log,
                                            stats);
    stats.decomposition_steps += component_log.size();
    for(Decomposition_step& step : component_log) {
      step.core_face = global_face(step.core_face);
      step.far_face = global_face(step.far_face);
      step.peak_face = global_face(step.peak_face);
    }
    if(s.method == Segmentation_method::RECURSIVE_POISSON)
      report("decomposition of component ", stats.main_part_labels.size(), " (", faces_of[c].size(), " faces): ",
             describe_cuts(component_log));
    if(log) log->insert(log->end(), component_log.begin(), component_log.end());
    if(s.refine && k > 1) report("refinement of component ", stats.main_part_labels.size(), ": ", k, " parts after merging");

    stats.main_part_labels.push_back(next_label);
    for(std::size_t l = 0; l < k; ++l) {
      Segmented_part part;
      part.label = next_label + l;
      part.parent = nodes[l].parent < 0 ? -1 : static_cast<long>(next_label) + nodes[l].parent;
      part.level = nodes[l].level;
      part.w_diff = nodes[l].w_diff;
      parts.push_back(part);
      stats.levels = (std::max)(stats.levels, part.level);
    }
    for(std::size_t f = 0; f < cd.number_of_faces(); ++f)
      if(in_component[f]) global[global_face(f)] = static_cast<int>(next_label) + local[f];
    next_label += k;
  }
  // Faces without geometry (fewer than 3 vertices) join label 0.
  for(int& l : global)
    if(l < 0) l = 0;
  if(parts.empty()) parts.push_back(Segmented_part());
  for(int l : global) ++parts[static_cast<std::size_t>(l)].faces;
  if(hierarchy) *hierarchy = parts;
  stats.components = components;
  stats.parts = (std::max)(next_label, std::size_t(1));
  report("segmentation: ", stats.parts, " parts; decomposition ", stats.seconds_decomposition, " s, refinement ",
         stats.seconds_refinement, " s");
  return global;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SEGMENTATION_ENGINE_H
