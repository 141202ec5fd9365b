// SPDX-License-Identifier: GPL-3.0-or-later
// The named parameters read once: every stage's settings with the strategy's defaults and the
// range checks applied, and CGAL's maps. No other internal header reads the user's list.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SETTINGS_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SETTINGS_H

#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// A named parameter's value, or `fallback` where it is not given or is an empty
/// `std::optional` (so that a front end passes what its user set, and nothing resolves a
/// default twice).
template <typename Fallback>
Fallback setting(CGAL::internal_np::Param_not_found, const Fallback& fallback)
{
  return fallback;
}
template <typename Value, typename Fallback>
Fallback setting(const Value& value, const Fallback&)
{
  return static_cast<Fallback>(value);
}
template <typename Value, typename Fallback>
Fallback setting(const std::optional<Value>& value, const Fallback& fallback)
{
  return value ? static_cast<Fallback>(*value) : fallback;
}

/// The vertex point map of the named parameters, or the mesh's own.
template <typename TriangleMesh, typename NamedParameters>
typename CGAL::GetVertexPointMap<TriangleMesh, NamedParameters>::const_type
vertex_point_map_of(const TriangleMesh& tm, const NamedParameters& np)
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                            get_const_property_map(CGAL::vertex_point, tm));
}

/// The geometric traits of the named parameters, or the point type's kernel.
template <typename TriangleMesh, typename NamedParameters>
typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type geom_traits_of(const NamedParameters& np)
{
  using GT = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  return CGAL::parameters::choose_parameter<GT>(CGAL::parameters::get_parameter(np, CGAL::internal_np::geom_traits));
}

/// The signature stage's named parameters.
struct Signature_settings
{
  int resolution = defaults::voxel_resolution;
  Voxelizer voxelizer = defaults::voxelizer;
  Poisson_solver solver = defaults::poisson_solver;
  double tolerance = defaults::solver_tolerance;
  int ring = defaults::signature_ring;
  double max_voxels = defaults::maximum_voxels;
  bool close_holes = defaults::close_holes;
  double memory_limit = 0;
  bool in_principal_frame = defaults::principal_frame;
  bool interpolated = defaults::interpolated_signature;
  bool surface_boundary = defaults::surface_boundary;
  unsigned threads = 1;
  bool verbose = false;
};

/// The signature stage's settings. Throws `Invalid_input_error` for values out of range.
template <typename NamedParameters>
Signature_settings read_signature_settings(const NamedParameters& np)
{
  using CGAL::parameters::get_parameter;
  Signature_settings s;
  s.resolution = setting(get_parameter(np, internal_np::voxel_resolution), defaults::voxel_resolution);
  s.voxelizer = setting(get_parameter(np, internal_np::voxelizer), defaults::voxelizer);
  s.solver = setting(get_parameter(np, internal_np::poisson_solver), defaults::poisson_solver);
  s.tolerance = setting(get_parameter(np, internal_np::solver_tolerance), defaults::solver_tolerance);
  s.ring = setting(get_parameter(np, internal_np::signature_ring), defaults::signature_ring);
  s.max_voxels = setting(get_parameter(np, internal_np::maximum_voxels), defaults::maximum_voxels);
  s.close_holes = setting(get_parameter(np, internal_np::close_holes), defaults::close_holes);
  s.memory_limit = setting(get_parameter(np, internal_np::memory_limit), defaults::memory_limit());
  const Decomposition_strategy strategy =
      setting(get_parameter(np, internal_np::decomposition_strategy), defaults::decomposition_strategy);
  s.in_principal_frame =
      setting(get_parameter(np, internal_np::principal_frame), defaults::principal_frame_for(strategy));
  s.interpolated = setting(get_parameter(np, internal_np::interpolated_signature),
                                    defaults::interpolated_signature_for(strategy));
  s.surface_boundary =
      setting(get_parameter(np, internal_np::surface_boundary), defaults::surface_boundary_for(strategy));
  const int requested_threads = setting(get_parameter(np, internal_np::threads), defaults::threads);
  s.verbose = setting(get_parameter(np, CGAL::internal_np::verbose), defaults::verbose);
  if(s.ring < 0)
    throw Invalid_input_error("the signature ring must be at least 0, got " + std::to_string(s.ring), "signature_ring");
  if(requested_threads < 0)
    throw Invalid_input_error("the number of threads must be at least 0, got " + std::to_string(requested_threads),
                              "threads");
  s.threads = thread_count(requested_threads);
  if(!(s.tolerance > 0 && s.tolerance < 1))
    throw Invalid_input_error("the solver tolerance must be in (0, 1), got " + std::to_string(s.tolerance),
                              "solver_tolerance");
  return s;
}

/// Parameters of the boundary refinement.
struct Refinement_parameters
{
  /// Half-width TH of the search band around a part's boundary, as a multiple of the square
  /// root of the part's area; clamped on each side to half the deepest face of that side.
  double band = defaults::refinement_band;
  /// eta of Eq. 14 for convex edges (concave edges have 1): cuts prefer concave creases.
  double convex_weight = defaults::refinement_convex_weight;
  /// Multiply each capacity by the shared edge's length relative to the band's mean edge length,
  /// so that the cut's cost is its length too.
  bool weight_by_edge_length = defaults::refinement_edge_length_weighting;
  /// An edge's cost is the lesser of the mesh's and the denoised surface's (`Dual_edge`).
  bool denoised_creases = defaults::refinement_denoised_creases;
};

/// Parameters of the recursive decomposition.
struct Decomposition_parameters
{
  Decomposition_strategy strategy = defaults::decomposition_strategy;
  double exit_threshold = defaults::exit_threshold;       ///< a branch is cut when w_diff >= this
  double max_part_fraction = defaults::max_part_fraction; ///< no part may take more of the component's faces
  Peak_face_rule peak_rule = defaults::peak_face_rule;
  /// A branch is a stump of an earlier part when its boundary with that part is at least this
  /// fraction of its boundary with the rest of the main part.
  double stump_boundary_ratio = defaults::stump_boundary_ratio;
  /// The core face; the default (the number of faces or more) is the paper's Eq. 10.
  std::size_t core_face = std::numeric_limits<std::size_t>::max();
  /// More faces from which geodesic distances are measured, with the core face (the core region).
  std::vector<std::size_t> core_region;
  /// The cut may move from the peak face's contour (geodesic distance r_p from f_far) to the
  /// shortest contour of radius within [r_p (1 - w), r_p (1 + w)] (`ALL_BRANCHES` only).
  double cut_window = defaults::cut_window;
  /// A cut is kept only when, refined against the main part, at least this share of its
  /// boundary lies on concave creases (`ALL_BRANCHES` only; 0: no test).
  double min_concave_share = defaults::concave_cut_share;
  Refinement_parameters refinement; ///< of the refinement the crease test makes
};

/// The dual graph's settings.
struct Dual_graph_settings
{
  /// Geodesic lengths on the denoised surface (`Dual_edge::length`).
  bool denoised_geodesics = defaults::denoised_geodesics_for(defaults::decomposition_strategy);
  double memory_limit = defaults::memory_limit(); ///< bytes; the graph is refused beyond it
  unsigned threads = 1;
};

/// The segmentation's named parameters, with their defaults (some depend on the strategy).
struct Segmentation_settings
{
  Segmentation_method method = defaults::segmentation_method;
  Decomposition_parameters decomposition;
  Core_face_selection core_selection = defaults::core_face_selection;
  double min_part_size = defaults::min_part_size;
  int max_depth = defaults::max_depth;
  double core_region_slack = defaults::core_region_slack;
  double part_exit_threshold = defaults::part_exit_threshold;
  bool refine = defaults::refine_boundaries;
  Refinement_parameters refinement;
  double gorelick_fraction = defaults::gorelick_fraction;
  int consensus_grids = defaults::consensus_grids;
  std::size_t coarse_faces = defaults::coarse_faces;
  bool verbose = defaults::verbose;
  Signature_settings signature; ///< of every grid (each with its own resolution)
  Dual_graph_settings dual_graph;
};

/// The segmentation's settings, the signature's among them. Throws `Invalid_input_error` for
/// values out of range.
template <typename NamedParameters>
Segmentation_settings read_segmentation_settings(const NamedParameters& np)
{
  using CGAL::parameters::get_parameter;
  Segmentation_settings s;
  s.method = setting(get_parameter(np, internal_np::segmentation_method), defaults::segmentation_method);
  Decomposition_parameters& dp = s.decomposition;
  dp.strategy = setting(get_parameter(np, internal_np::decomposition_strategy), defaults::decomposition_strategy);
  dp.exit_threshold =
      setting(get_parameter(np, internal_np::exit_threshold), defaults::exit_threshold_for(dp.strategy));
  dp.peak_rule = setting(get_parameter(np, internal_np::peak_face_rule), defaults::peak_face_rule);
  dp.stump_boundary_ratio =
      setting(get_parameter(np, internal_np::stump_boundary_ratio), defaults::stump_boundary_ratio);
  dp.max_part_fraction = setting(get_parameter(np, internal_np::max_part_fraction), defaults::max_part_fraction);
  dp.cut_window = setting(get_parameter(np, internal_np::cut_window), defaults::cut_window);
  dp.min_concave_share =
      setting(get_parameter(np, internal_np::concave_cut_share), defaults::concave_cut_share);
  s.min_part_size = setting(get_parameter(np, internal_np::min_part_size), defaults::min_part_size);
  s.max_depth = setting(get_parameter(np, internal_np::max_depth), defaults::max_depth_for(dp.strategy));
  s.part_exit_threshold =
      setting(get_parameter(np, internal_np::part_exit_threshold), defaults::part_exit_threshold);
  s.core_region_slack = setting(get_parameter(np, internal_np::core_region_slack), defaults::core_region_slack);
  s.refine = setting(get_parameter(np, internal_np::refine_boundaries), defaults::refine_boundaries);
  Refinement_parameters& rp = s.refinement;
  rp.band = setting(get_parameter(np, internal_np::refinement_band), defaults::refinement_band);
  rp.convex_weight =
      setting(get_parameter(np, internal_np::refinement_convex_weight), defaults::refinement_convex_weight);
  rp.weight_by_edge_length = setting(get_parameter(np, internal_np::refinement_edge_length_weighting),
                                              defaults::refinement_edge_length_weighting);
  rp.denoised_creases = setting(get_parameter(np, internal_np::refinement_denoised_creases),
                                         defaults::refinement_denoised_creases_for(dp.strategy));
  dp.refinement = rp; // the crease test refines each cut it judges
  s.core_selection = setting(get_parameter(np, internal_np::core_face_selection),
                                      defaults::core_face_selection_for(dp.strategy));
  s.gorelick_fraction = setting(get_parameter(np, internal_np::gorelick_fraction), defaults::gorelick_fraction);
  s.consensus_grids =
      setting(get_parameter(np, internal_np::consensus_grids), defaults::consensus_grids_for(dp.strategy));
  s.verbose = setting(get_parameter(np, CGAL::internal_np::verbose), defaults::verbose);
  s.signature = read_signature_settings(np);
  s.dual_graph.denoised_geodesics =
      setting(get_parameter(np, internal_np::denoised_geodesics), defaults::denoised_geodesics_for(dp.strategy));
  s.dual_graph.memory_limit = s.signature.memory_limit;
  s.dual_graph.threads = s.signature.threads;
  const double coarse_faces =
      setting(get_parameter(np, internal_np::coarse_faces), static_cast<double>(defaults::coarse_faces));

  if(!(dp.exit_threshold >= 0 && dp.exit_threshold <= 1))
    throw Invalid_input_error("the exit threshold must be in [0, 1]", "exit_threshold");
  if(!(s.part_exit_threshold >= 0 && s.part_exit_threshold <= 1))
    throw Invalid_input_error("the parts' exit threshold must be in [0, 1]", "part_exit_threshold");
  if(!(s.core_region_slack >= 0 && s.core_region_slack <= 10))
    throw Invalid_input_error("the core region's slack must be in [0, 10]", "core_region_slack");
  if(s.max_depth < 1)
    throw Invalid_input_error("the depth of the hierarchy must be at least 1, got " + std::to_string(s.max_depth),
                              "max_depth");
  if(!(s.min_part_size >= 0 && s.min_part_size < 1))
    throw Invalid_input_error("the minimum part size must be in [0, 1)", "min_part_size");
  if(!(dp.cut_window >= 0 && dp.cut_window <= 0.9))
    throw Invalid_input_error("the cut window must be in [0, 0.9]", "cut_window");
  if(!(dp.min_concave_share >= 0 && dp.min_concave_share <= 1))
    throw Invalid_input_error("the concave share of a cut must be in [0, 1]", "concave_cut_share");
  if(!(dp.max_part_fraction > 0 && dp.max_part_fraction <= 1))
    throw Invalid_input_error("the largest part fraction must be in (0, 1]", "max_part_fraction");
  if(!(rp.band > 0) || !(rp.convex_weight >= 0))
    throw Invalid_input_error("the refinement band must be positive", "refinement_band");
  if(!(s.gorelick_fraction > 0 && s.gorelick_fraction < 1))
    throw Invalid_input_error("the Gorelick fraction must be in (0, 1)", "gorelick_fraction");
  if(s.consensus_grids < 1 || s.consensus_grids > 15)
    throw Invalid_input_error("the number of consensus grids must be in [1, 15], got " +
                                  std::to_string(s.consensus_grids),
                              "consensus_grids");
  if(!(coarse_faces == 0 || (coarse_faces >= 1000 && coarse_faces <= 1e9)))
    throw Invalid_input_error("the simplified copy's face count must be 0 (none) or from 1000 to 1e9", "coarse_faces");
  s.coarse_faces = static_cast<std::size_t>(coarse_faces);
  return s;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SETTINGS_H
