// SPDX-License-Identifier: GPL-3.0-or-later
// The package's entry point: 3D mesh segmentation by the Poisson equation (Pan, Chen and Liu,
// "3D shape recursive decomposition by Poisson equation", Pattern Recognition Letters 30, 2009).

#ifndef CGAL_EXT_POISSON_SEGMENTATION_H
#define CGAL_EXT_POISSON_SEGMENTATION_H

#include <CGAL_ext/Poisson_segmentation/boundary_refinement.h>
#include <CGAL_ext/Poisson_segmentation/core_face.h>
#include <CGAL_ext/Poisson_segmentation/dual_graph.h>
#include <CGAL_ext/Poisson_segmentation/gorelick_decomposition.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/recursive_decomposition.h>
#include <CGAL_ext/poisson_shape_signature.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_ext {

/// Filled by `poisson_segmentation()` through its `segmentation_statistics` named parameter.
struct Poisson_segmentation_statistics
{
  Poisson_signature_statistics signature;      ///< the signature stage
  std::size_t components = 0;                  ///< connected components segmented
  std::size_t parts = 0;                       ///< labels written (the return value)
  std::vector<std::size_t> main_part_labels;   ///< the main part's label, per component (largest first)
  std::size_t decomposition_steps = 0;         ///< passes of the decomposition loop, all components
  std::vector<Refinement_report> refinements;  ///< one per refined part
  double seconds_dual_graph = 0;               ///< building the dual graph
  double seconds_decomposition = 0;            ///< the coarse decomposition, all components
  double seconds_refinement = 0;               ///< the graph-cut refinement and the clean-up
};

namespace internal {

inline void store_segmentation_statistics(CGAL::internal_np::Param_not_found, const Poisson_segmentation_statistics&) {}
inline void store_segmentation_statistics(Poisson_segmentation_statistics* target, const Poisson_segmentation_statistics& s)
{
  if(target != nullptr) *target = s;
}
template <typename TriangleMesh, typename FaceIndexMap>
void store_signature(CGAL::internal_np::Param_not_found, const TriangleMesh&, const FaceIndexMap&, const std::vector<double>&)
{}
template <typename SignatureMap, typename TriangleMesh, typename FaceIndexMap>
void store_signature(SignatureMap map, const TriangleMesh& tm, const FaceIndexMap& fim, const std::vector<double>& w)
{
  for(auto f : faces(tm)) put(map, f, w[static_cast<std::size_t>(get(fim, f))]);
}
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
  const std::size_t m = faces.size(), none = local_face.size();
  for(std::size_t i = 0; i < m; ++i) local_face[faces[i]] = i;
  p.geometry = Mesh_geometry();
  p.geometry.faces.resize(m);
  p.signature.resize(m);
  p.dual.centroid.resize(m);
  p.dual.normal.resize(m);
  p.dual.area.resize(m);
  std::vector<std::size_t> used;
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  std::vector<Dual_edge> props;
  for(std::size_t i = 0; i < m; ++i) {
    const std::size_t f = faces[i];
    for(std::size_t v : g.faces[f]) {
      if(local_vertex[v] == 0) {
        used.push_back(v);
        p.geometry.points.push_back(g.points[v]);
        local_vertex[v] = p.geometry.points.size(); // 1-based: 0 is "not seen"
      }
      p.geometry.faces[i].push_back(local_vertex[v] - 1);
    }
    p.signature[i] = signature[f];
    p.dual.centroid[i] = d.centroid[f];
    p.dual.normal[i] = d.normal[f];
    p.dual.area[i] = d.area[f];
    d.for_each_neighbour(f, [&](std::size_t h, const Dual_edge& e) {
      if(local_face[h] == none) return;
      ends.emplace_back(i, local_face[h]);
      props.push_back(e);
    });
  }
  p.dual.graph = Dual_graph::Graph(boost::edges_are_sorted, ends.begin(), ends.end(), props.begin(), m);
  for(std::size_t v : used) local_vertex[v] = 0;
  for(std::size_t f : faces) local_face[f] = none;
}

inline std::vector<Decomposition_step>* decomposition_log_target(CGAL::internal_np::Param_not_found) { return nullptr; }
inline std::vector<Decomposition_step>* decomposition_log_target(std::vector<Decomposition_step>* log) { return log; }

} // namespace internal

/// \ingroup PkgPoissonSegmentationRef
/// Segments `tm` into parts, a main part (the torso) and the parts attached to it (limbs, head,
/// tail), by the method of Pan, Chen and Liu (2009):
/// 1. the Poisson shape signature of every face (see `poisson_shape_signature()`);
/// 2. recursive binary decomposition: from the face of highest signature (the core), the
///    farthest face by dual-graph geodesic distance gives a geodesic path; Otsu's threshold on
///    the signature along it locates the peak face f_p; when the two classes differ enough
///    (`w_diff >= exit_threshold`), the faces closer to the far face than f_p is become a part;
/// 3. each part's boundary with the main part is moved onto concave creases by a minimum cut
///    (`boost::boykov_kolmogorov_max_flow`) in a band around it (paper Eq. 13-14).
///
/// Decisions the paper leaves open, as implemented:
/// - each connected component is segmented on its own; labels of different components are
///   disjoint; components are numbered largest first, the main part first within each, so
///   label 0 is the main part of the largest component (see `main_part_labels` in the statistics);
/// - a part is not decomposed further (parts of parts: the design study measured no gain);
/// - a cut that would take more than `max_part_fraction` of the component is refused (the branch
///   is treated as a failed exit test); the core face is never cut off (f_p lies between);
/// - faces with signature 0 (thinner than a voxel) take part like any other: along a path they
///   fall in the low class; a component whose signature is 0 everywhere stays one part;
/// - parts smaller than `min_part_size` (fraction of the component's faces) are merged into the
///   neighbouring label they share most edges with, and every label is made connected.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
/// \tparam FaceLabelMap a writable property map from faces to an integer type
///
/// \returns the number of parts K; `labels` holds 0..K-1.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{segmentation_method}
///     \cgalParamDescription{the paper's recursive decomposition, or Gorelick et al.'s baseline}
///     \cgalParamType{`CGAL_ext::Segmentation_method`}
///     \cgalParamDefault{`Segmentation_method::RECURSIVE_POISSON`}
///   \cgalParamNEnd
///   \cgalParamNBegin{decomposition_strategy}
///     \cgalParamDescription{`PAPER`: the first failed exit test ends the loop; `ALL_BRANCHES`: every branch is tested}
///     \cgalParamType{`CGAL_ext::Decomposition_strategy`}
///     \cgalParamDefault{`Decomposition_strategy::ALL_BRANCHES`}
///   \cgalParamNEnd
///   \cgalParamNBegin{exit_threshold}
///     \cgalParamDescription{a branch becomes a part when w_diff (Eq. 12) reaches it}
///     \cgalParamType{double}
///     \cgalParamDefault{0.3 with `ALL_BRANCHES`, the paper's 0.4 with `PAPER`}
///   \cgalParamNEnd
///   \cgalParamNBegin{core_face_selection}
///     \cgalParamDescription{where the decomposition starts: the face of maximum signature (Eq. 10) or the face nearest the deepest voxel}
///     \cgalParamType{`CGAL_ext::Core_face_selection`}
///     \cgalParamDefault{`NEAREST_TO_DEEPEST_VOXEL` with `ALL_BRANCHES`, the paper's `MAX_SIGNATURE` with `PAPER`}
///   \cgalParamNEnd
///   \cgalParamNBegin{peak_face_rule}
///     \cgalParamDescription{the paper's N1-th face from the core, or the last face above Otsu's threshold}
///     \cgalParamType{`CGAL_ext::Peak_face_rule`}
///     \cgalParamDefault{`Peak_face_rule::COUNT`}
///   \cgalParamNEnd
///   \cgalParamNBegin{stump_boundary_ratio}
///     \cgalParamDescription{with `ALL_BRANCHES`: a branch whose far face lies next to an earlier part, and whose boundary with that part is at least this fraction of its boundary with the main part, extends that part instead of making a new one (a stump left by a cut that fell short); a huge value turns this off}
///     \cgalParamType{double}
///     \cgalParamDefault{0.25}
///   \cgalParamNEnd
///   \cgalParamNBegin{min_part_size}
///     \cgalParamDescription{parts with fewer faces than this fraction of their component are merged back}
///     \cgalParamType{double}
///     \cgalParamDefault{0.01}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_part_fraction}
///     \cgalParamDescription{no part may take more than this fraction of its component}
///     \cgalParamType{double}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{refine_boundaries}
///     \cgalParamDescription{run the graph-cut boundary refinement}
///     \cgalParamType{bool}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_band}
///     \cgalParamDescription{half-width TH of the refinement band, times the square root of the part's area}
///     \cgalParamType{double}
///     \cgalParamDefault{0.45}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_convex_weight}
///     \cgalParamDescription{eta of Eq. 14 on convex edges (1 on concave ones)}
///     \cgalParamType{double}
///     \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_edge_length_weighting}
///     \cgalParamDescription{multiply capacities by the shared edge's relative length}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{gorelick_fraction}
///     \cgalParamDescription{with `GORELICK`: the main part's threshold as a fraction of the maximum signature}
///     \cgalParamType{double}
///     \cgalParamDefault{0.6}
///   \cgalParamNEnd
///   \cgalParamNBegin{segmentation_statistics}
///     \cgalParamDescription{filled with counts, main-part labels and stage times}
///     \cgalParamType{`CGAL_ext::Poisson_segmentation_statistics*`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_map}
///     \cgalParamDescription{receives the Poisson signature of every face, as `poisson_shape_signature()` computes it}
///     \cgalParamType{a writable property map from faces to `double`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{decomposition_log}
///     \cgalParamDescription{receives every pass of the decomposition loop}
///     \cgalParamType{`std::vector<CGAL_ext::Decomposition_step>*`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{verbose}
///     \cgalParamDescription{one line per stage on `std::cerr`: the grid and inside voxels, solver iterations and residual, the parts found per component with their w_diff, times}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{voxel_resolution, voxelizer, poisson_solver, solver_tolerance, signature_ring, maximum_voxels, close_holes, memory_limit, statistics}
///     \cgalParamDescription{the signature stage's, see `poisson_shape_signature()`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map, geom_traits, vertex_index_map, face_index_map}
///     \cgalParamDescription{as in CGAL}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws CGAL_ext::Invalid_input_error as `poisson_shape_signature()` does, and for parameter
/// values out of range.
template <typename TriangleMesh, typename FaceLabelMap, typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::size_t poisson_segmentation(const TriangleMesh& tm, FaceLabelMap labels,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Label = typename boost::property_traits<FaceLabelMap>::value_type;

  const Segmentation_method method =
      choose_parameter(get_parameter(np, internal_np::segmentation_method), Segmentation_method::RECURSIVE_POISSON);
  Decomposition_parameters dp;
  dp.strategy = choose_parameter(get_parameter(np, internal_np::decomposition_strategy), Decomposition_strategy::ALL_BRANCHES);
  dp.exit_threshold = choose_parameter(get_parameter(np, internal_np::exit_threshold),
                                       dp.strategy == Decomposition_strategy::PAPER ? defaults::paper_exit_threshold
                                                                                    : defaults::exit_threshold);
  dp.peak_rule = choose_parameter(get_parameter(np, internal_np::peak_face_rule), Peak_face_rule::COUNT);
  dp.stump_boundary_ratio =
      choose_parameter(get_parameter(np, internal_np::stump_boundary_ratio), defaults::stump_boundary_ratio);
  dp.max_part_fraction = choose_parameter(get_parameter(np, internal_np::max_part_fraction), defaults::max_part_fraction);
  const double min_part_size = choose_parameter(get_parameter(np, internal_np::min_part_size), defaults::min_part_size);
  const bool refine = choose_parameter(get_parameter(np, internal_np::refine_boundaries), defaults::refine_boundaries);
  Refinement_parameters rp;
  rp.band = choose_parameter(get_parameter(np, internal_np::refinement_band), defaults::refinement_band);
  rp.convex_weight = choose_parameter(get_parameter(np, internal_np::refinement_convex_weight), defaults::refinement_convex_weight);
  rp.weight_by_edge_length = choose_parameter(get_parameter(np, internal_np::refinement_edge_length_weighting),
                                              defaults::refinement_edge_length_weighting);
  // The paper's strategy is the paper's throughout: Eq. 10's core face.
  const Core_face_selection core_selection =
      choose_parameter(get_parameter(np, internal_np::core_face_selection),
                       dp.strategy == Decomposition_strategy::PAPER ? Core_face_selection::MAX_SIGNATURE
                                                                    : defaults::core_face_selection);
  const int ring = choose_parameter(get_parameter(np, internal_np::signature_ring), defaults::signature_ring);
  const double gorelick_fraction = choose_parameter(get_parameter(np, internal_np::gorelick_fraction), defaults::gorelick_fraction);
  std::vector<Decomposition_step>* log = internal::decomposition_log_target(get_parameter(np, internal_np::decomposition_log));
  const internal::Stage_reporter report(choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false));

  if(!(dp.exit_threshold >= 0 && dp.exit_threshold <= 1))
    throw Invalid_input_error("the exit threshold must be in [0, 1]");
  if(!(min_part_size >= 0 && min_part_size < 1)) throw Invalid_input_error("the minimum part size must be in [0, 1)");
  if(!(dp.max_part_fraction > 0 && dp.max_part_fraction <= 1))
    throw Invalid_input_error("the largest part fraction must be in (0, 1]");
  if(!(rp.band > 0) || !(rp.convex_weight >= 0)) throw Invalid_input_error("the refinement band must be positive");
  if(!(gorelick_fraction > 0 && gorelick_fraction < 1)) throw Invalid_input_error("the Gorelick fraction must be in (0, 1)");

  Poisson_segmentation_statistics stats;
  const internal::Poisson_signature_result r = internal::compute_poisson_signature(tm, np);
  stats.signature = r.statistics;

  auto start = std::chrono::steady_clock::now();
  const Dual_graph dual = build_dual_graph(tm, r.geometry, np);
  const std::size_t n = dual.number_of_faces();
  std::vector<char> real_face(n);
  for(std::size_t f = 0; f < n; ++f) real_face[f] = r.geometry.faces[f].size() >= 3;
  std::vector<int> component;
  const std::size_t components = dual_connected_components(dual, component, real_face);
  stats.seconds_dual_graph = internal::seconds_since(start);
  report("dual graph: ", n, " faces, ", components, " connected components, ", stats.seconds_dual_graph, " s");

  // Components largest first; among equals, the one with the smallest face index.
  std::vector<std::size_t> component_size(components, 0);
  for(int c : component)
    if(c >= 0) ++component_size[c];
  std::vector<std::size_t> order(components);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return component_size[a] > component_size[b]; });

  // Several components: each is segmented as its own problem (its faces renumbered in their
  // order, so ties resolve as on the whole mesh) and costs in proportion to its size, not the
  // mesh's: a scan in hundreds of pieces stays linear. One component uses the whole mesh's.
  std::vector<std::vector<std::size_t>> faces_of(components);
  for(std::size_t f = 0; f < n; ++f)
    if(component[f] >= 0) faces_of[static_cast<std::size_t>(component[f])].push_back(f);
  const bool use_regions =
      method == Segmentation_method::RECURSIVE_POISSON && core_selection == Core_face_selection::NEAREST_TO_DEEPEST_VOXEL;
  const Voxel_regions regions = use_regions ? voxel_regions(r.grid, r.solution.potential) : Voxel_regions();
  std::vector<std::size_t> local_face(components > 1 ? n : 0, n), local_vertex(components > 1 ? r.geometry.points.size() : 0);
  internal::Component_problem sub;

  std::vector<int> global(n, -1), local;
  std::size_t next_label = 0;
  for(std::size_t c : order) {
    const bool whole = components == 1;
    if(!whole) internal::extract_component(dual, r.geometry, r.face_signature, faces_of[c], local_face, local_vertex, sub);
    const Dual_graph& cd = whole ? dual : sub.dual;
    const internal::Mesh_geometry& cg = whole ? r.geometry : sub.geometry;
    const std::vector<double>& cw = whole ? r.face_signature : sub.signature;
    std::vector<char> mask(cd.number_of_faces(), whole ? 0 : 1);
    if(whole)
      for(std::size_t f : faces_of[c]) mask[f] = 1;
    auto global_face = [&](std::size_t f) { return whole ? f : faces_of[c][f]; };
    const std::size_t min_faces = static_cast<std::size_t>(std::ceil(min_part_size * component_size[c]));

    start = std::chrono::steady_clock::now();
    if(method == Segmentation_method::GORELICK)
      gorelick_decomposition(cd, cw, mask, gorelick_fraction, local);
    else {
      std::vector<Decomposition_step> component_log;
      dp.core_face = use_regions ? deepest_voxel_core_face(cd, cg, r.grid, r.solution.potential, regions, ring, cw, mask)
                                 : max_signature_face(cw, mask);
      recursive_decomposition(cd, cw, mask, dp, local, &component_log);
      stats.decomposition_steps += component_log.size();
      for(Decomposition_step& step : component_log) {
        step.core_face = global_face(step.core_face);
        step.far_face = global_face(step.far_face);
        step.peak_face = global_face(step.peak_face);
      }
      if(report.on()) {
        std::ostringstream cuts;
        cuts.precision(3);
        std::size_t made = 0;
        for(const Decomposition_step& step : component_log)
          if(step.cut) {
            cuts << (made++ ? ", " : "") << step.w_diff;
            if(step.extends_part > 0) cuts << " (extends part " << step.extends_part << ")";
          }
        report("decomposition of component ", stats.main_part_labels.size(), " (", component_size[c], " faces): ",
               component_log.size(), " passes, ", made, " cuts, w_diff ", made ? cuts.str() : std::string("-"));
      }
      if(log) log->insert(log->end(), component_log.begin(), component_log.end());
    }
    std::size_t k = merge_small_parts(cd, local, min_faces);
    stats.seconds_decomposition += internal::seconds_since(start);

    start = std::chrono::steady_clock::now();
    if(refine && k > 1) {
      for(int part = 1; part < static_cast<int>(k); ++part) stats.refinements.push_back(refine_part_boundary(cd, local, part, rp));
      keep_parts_connected(cd, local);
      k = merge_small_parts(cd, local, min_faces);
    }
    stats.seconds_refinement += internal::seconds_since(start);
    if(refine && k > 1) report("refinement of component ", stats.main_part_labels.size(), ": ", k, " parts after merging");

    stats.main_part_labels.push_back(next_label);
    for(std::size_t f = 0; f < cd.number_of_faces(); ++f)
      if(mask[f]) global[global_face(f)] = static_cast<int>(next_label) + local[f];
    next_label += k;
  }
  // Faces without geometry (fewer than 3 vertices) join label 0.
  for(int& l : global)
    if(l < 0) l = 0;

  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  for(auto f : faces(tm)) put(labels, f, static_cast<Label>(global[static_cast<std::size_t>(get(fim, f))]));
  internal::store_signature(get_parameter(np, internal_np::signature_map), tm, fim, r.face_signature);
  stats.components = components;
  stats.parts = (std::max)(next_label, std::size_t(1));
  report("segmentation: ", stats.parts, " parts; decomposition ", stats.seconds_decomposition, " s, refinement ",
         stats.seconds_refinement, " s");
  internal::store_statistics(get_parameter(np, internal_np::statistics), r.statistics);
  internal::store_segmentation_statistics(get_parameter(np, internal_np::segmentation_statistics), stats);
  return stats.parts;
}

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_H
