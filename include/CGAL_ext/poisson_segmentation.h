// SPDX-License-Identifier: GPL-3.0-or-later
// The package's entry point: 3D mesh segmentation by the Poisson equation (Pan, Chen and Liu,
// "3D shape recursive decomposition by Poisson equation", Pattern Recognition Letters 30, 2009).

#ifndef CGAL_EXT_POISSON_SEGMENTATION_H
#define CGAL_EXT_POISSON_SEGMENTATION_H

#include <CGAL_ext/Poisson_segmentation/internal/coarse_to_fine.h>
#include <CGAL_ext/Poisson_segmentation/internal/reporting.h>
#include <CGAL_ext/Poisson_segmentation/internal/segmentation_engine.h>
#include <CGAL_ext/Poisson_segmentation/internal/signature_engine.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>
#include <CGAL_ext/poisson_shape_signature.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL_ext {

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
/// - parts of parts: with `max_depth` > 1 every part (the main part too) is decomposed again by
///   the same loop on its own faces, from its own face of highest signature, with the same
///   signature and `part_exit_threshold`; a part keeps what is not cut from it. The hierarchy
///   (parent, level, w_diff per label) comes out through `segmentation_hierarchy`;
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
/// Those marked (experimental) are in `CGAL_ext::parameters::experimental`: research switches,
/// each default the method's measured choice (`doc/library.md`).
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
///     \cgalParamDefault{0.25 with `ALL_BRANCHES`, the paper's 0.4 with `PAPER`}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_depth}
///     \cgalParamDescription{levels of the hierarchy of parts: 1 decomposes each connected component once, as the paper does; 2 also decomposes every part of it; and so on}
///     \cgalParamType{int}
///     \cgalParamDefault{2 with `ALL_BRANCHES`, 1 with `PAPER`}
///   \cgalParamNEnd
///   \cgalParamNBegin{part_exit_threshold}
///     \cgalParamDescription{(experimental) the exit threshold at levels 2 and deeper}
///     \cgalParamType{double}
///     \cgalParamDefault{0.4}
///   \cgalParamNEnd
///   \cgalParamNBegin{core_face_selection}
///     \cgalParamDescription{(experimental) where the decomposition starts: the face of maximum signature (Eq. 10) or the face nearest the deepest voxel}
///     \cgalParamType{`CGAL_ext::Core_face_selection`}
///     \cgalParamDefault{`NEAREST_TO_DEEPEST_VOXEL` with `ALL_BRANCHES`, the paper's `MAX_SIGNATURE` with `PAPER`}
///   \cgalParamNEnd
///   \cgalParamNBegin{core_region_slack}
///     \cgalParamDescription{(experimental) with `NEAREST_TO_DEEPEST_VOXEL`: geodesic distances are measured from every face whose centroid is within 1 + this of the core face's distance to the deepest voxel (0: from the core face alone)}
///     \cgalParamType{double}
///     \cgalParamDefault{0.25}
///   \cgalParamNEnd
///   \cgalParamNBegin{peak_face_rule}
///     \cgalParamDescription{(experimental) the paper's N1-th face from the core, or the last face above Otsu's threshold}
///     \cgalParamType{`CGAL_ext::Peak_face_rule`}
///     \cgalParamDefault{`Peak_face_rule::COUNT`}
///   \cgalParamNEnd
///   \cgalParamNBegin{cut_window}
///     \cgalParamDescription{(experimental) with `ALL_BRANCHES`: a branch's cut is the shortest geodesic contour around its far face among the radii within this fraction of the peak face's (the narrowest place nearby, before the refinement moves it onto the creases); 0 keeps the peak face's contour (the paper)}
///     \cgalParamType{double, in [0, 0.9]}
///     \cgalParamDefault{0.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{concave_cut_share}
///     \cgalParamDescription{(experimental) with `ALL_BRANCHES`: a cut is kept only when, once the graph cut has refined it against the main part, at least this share of its boundary (by length) lies on concave creases: edges folded inwards by more than 5 degrees on the mesh denoised by six pairs of Taubin's steps along the normals, more on a noisy mesh (`defaults::crease_noise_ratio`; the minima rule), or when the surface turns inwards across the cut by at least 15 degrees (`defaults::concave_turning_degrees`); a refused branch stays in the main part and the search goes on to the next far face; 0 turns the test off (the paper)}
///     \cgalParamType{double, in [0, 1]}
///     \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{stump_boundary_ratio}
///     \cgalParamDescription{(experimental) with `ALL_BRANCHES`: a branch whose far face lies next to an earlier part, and whose boundary with that part is at least this fraction of its boundary with the main part, extends that part instead of making a new one (a stump left by a cut that fell short); a huge value turns this off}
///     \cgalParamType{double}
///     \cgalParamDefault{0.25}
///   \cgalParamNEnd
///   \cgalParamNBegin{min_part_size}
///     \cgalParamDescription{(experimental) parts with fewer faces than this fraction of their component are merged back}
///     \cgalParamType{double}
///     \cgalParamDefault{0.01}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_part_fraction}
///     \cgalParamDescription{(experimental) no part may take more than this fraction of its component}
///     \cgalParamType{double}
///     \cgalParamDefault{0.5}
///   \cgalParamNEnd
///   \cgalParamNBegin{refine_boundaries}
///     \cgalParamDescription{run the graph-cut boundary refinement}
///     \cgalParamType{bool}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_band}
///     \cgalParamDescription{(experimental) half-width TH of the refinement band, times the square root of the part's area}
///     \cgalParamType{double}
///     \cgalParamDefault{0.45}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_convex_weight}
///     \cgalParamDescription{(experimental) eta of Eq. 14 on convex edges (1 on concave ones)}
///     \cgalParamType{double}
///     \cgalParamDefault{0.3}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_edge_length_weighting}
///     \cgalParamDescription{(experimental) multiply capacities by the shared edge's relative length}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{refinement_denoised_creases}
///     \cgalParamDescription{(experimental) an edge's cost is the lesser of its cost on the mesh and on the surface denoised for the crease test, so that vertex noise does not steer the cut}
///     \cgalParamType{bool}
///     \cgalParamDefault{true (`PAPER`: false)}
///   \cgalParamNEnd
///   \cgalParamNBegin{denoised_geodesics}
///     \cgalParamDescription{(experimental) geodesic distances (the dual graph's edge lengths) are measured between the face centroids of the surface denoised for the crease test, so that vertex noise does not lengthen them; false: the mesh's own centroids}
///     \cgalParamType{bool}
///     \cgalParamDefault{true (`PAPER`: false)}
///   \cgalParamNEnd
///   \cgalParamNBegin{gorelick_fraction}
///     \cgalParamDescription{(experimental) with `GORELICK`: the main part's threshold as a fraction of the maximum signature}
///     \cgalParamType{double}
///     \cgalParamDefault{0.6}
///   \cgalParamNEnd
///   \cgalParamNBegin{consensus_grids}
///     \cgalParamDescription{segment on this many grids, at resolutions stepping by 1/16 of `voxel_resolution` around it (56, 60, 64, 68, 72 at 64), and keep the labels of the grid whose segmentation agrees best with the others' (area-weighted Rand index): a single grid's cuts flip on small changes of the geometry. 1: the requested grid alone. The signature (`signature_map`, `statistics`) is the requested grid's}
///     \cgalParamType{int, in [1, 15]}
///     \cgalParamDefault{5 with `ALL_BRANCHES`, 1 with `PAPER`}
///   \cgalParamNEnd
///   \cgalParamNBegin{coarse_faces}
///     \cgalParamDescription{(experimental) a triangle mesh of more than twice this many faces is decomposed on a copy simplified to about this many (shortest edges collapsed first, creases kept), each face takes the label of the copy's face it lies on, and each part's boundary is refined on the mesh itself by the same minimum cut, within two of the copy's edge lengths of it; `signature_map` is then the mesh's own signature, the statistics' signature the copy's unless it is asked for. 0 decomposes every mesh as it is}
///     \cgalParamType{std::size_t, 0 or in [1000, 1e9]}
///     \cgalParamDefault{50000}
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
///   \cgalParamNBegin{segmentation_hierarchy}
///     \cgalParamDescription{receives one `CGAL_ext::Segmented_part` per label (index = label): its parent, level, face count and the w_diff of its cut; the labels of level L are those of level <= L with every part of a deeper level replaced by its ancestor at level L}
///     \cgalParamType{`std::vector<CGAL_ext::Segmented_part>*`}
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
///   \cgalParamNBegin{voxel_resolution, voxelizer, poisson_solver, solver_tolerance, signature_ring, principal_frame, interpolated_signature, surface_boundary, maximum_voxels, close_holes, memory_limit, threads, statistics}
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
  using CGAL::parameters::get_parameter;
  using Label = typename boost::property_traits<FaceLabelMap>::value_type;
  // Parameters first: a value out of range is refused before any work.
  const internal::Segmentation_settings settings = internal::read_segmentation_settings(np);
  Poisson_segmentation_statistics stats;
  auto* log = internal::requested_output<std::vector<Decomposition_step>>(get_parameter(np, internal_np::decomposition_log));
  auto* hierarchy =
      internal::requested_output<std::vector<Segmented_part>>(get_parameter(np, internal_np::segmentation_hierarchy));
  internal::Poisson_signature_result r;
  std::vector<int> label;
  const bool coarse = internal::decomposed_coarse_to_fine(tm, settings) &&
                      internal::coarse_to_fine_segmentation(tm, settings, np, stats, log, hierarchy, r, label);
  if(!coarse)
    label = internal::segment_mesh(tm, settings, np, stats, log, hierarchy, r);
  else if(!std::is_same<decltype(get_parameter(np, internal_np::signature_map)), CGAL::internal_np::Param_not_found>::value) {
    // The signature asked for is the mesh's own, not the simplified copy's.
    r = internal::compute_poisson_signature(tm, np, settings.signature);
    stats.signature = r.statistics;
  }

  stats.strategy = settings.decomposition.strategy;
  stats.voxel_resolution = settings.signature.resolution;
  stats.max_depth = settings.max_depth;
  stats.exit_threshold = settings.decomposition.exit_threshold;

  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  for(auto f : faces(tm)) put(labels, f, static_cast<Label>(label[static_cast<std::size_t>(get(fim, f))]));
  internal::store_face_values(get_parameter(np, internal_np::signature_map), tm, fim, r.mesh_unit_signature());
  if(log)
    for(Decomposition_step& step : *log) {
      step.threshold *= r.to_mesh_units();
      step.w1 *= r.to_mesh_units();
      step.w2 *= r.to_mesh_units();
    }
  internal::store_if_requested(get_parameter(np, internal_np::statistics), r.statistics);
  internal::store_if_requested(get_parameter(np, internal_np::segmentation_statistics), stats);
  return stats.parts;
}

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_H
