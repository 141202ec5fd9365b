// SPDX-License-Identifier: GPL-3.0-or-later
// Named parameters of the Poisson segmentation package, in the style of CGAL's.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_PARAMETERS_H
#define CGAL_EXT_POISSON_SEGMENTATION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

#include <stdexcept>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace CGAL_ext {

/// How inside voxels are found (see `voxelize()`).
enum class Voxelizer {
  /// Rays through one `CGAL::AABB_tree`, one per grid column, counting signed crossings: the
  /// winding number, which is ray parity on a clean closed mesh, and the union of the shells
  /// where they overlap or pass through themselves. Exact (exact predicates, no perturbation).
  AABB_RAY_PARITY,
  /// The paper's depth-buffer method (Karabassi et al. 1999, paper Eq. 5): inside the first and
  /// last surface hit along all three axes. Over-fills concavities that no axis sees.
  Z_BUFFER,
  /// `CGAL::Side_of_triangle_mesh` voxel by voxel: slow, the reference for tests.
  SIDE_OF_TRIANGLE_MESH
};

/// How the discrete Poisson equation is solved (see `solve_poisson()`).
enum class Poisson_solver {
  /// Conjugate gradients preconditioned by one geometric multigrid V-cycle, matrix-free.
  MULTIGRID,
  /// Plain matrix-free conjugate gradients (the 7-point stencil has a constant diagonal, so
  /// Jacobi preconditioning is the identity).
  CONJUGATE_GRADIENT,
  /// The paper's method: sparse Cholesky (`Eigen::SimplicialLDLT`) of the assembled matrix.
  CHOLESKY
};

/// The decomposition method of `poisson_segmentation()`.
enum class Segmentation_method {
  /// Pan, Chen and Liu (2009): recursive binary decomposition along geodesics (the default).
  RECURSIVE_POISSON,
  /// Gorelick et al.'s baseline (paper Fig. 7): the main part where the signature reaches a
  /// fixed fraction of its maximum (`gorelick_fraction`), each remaining piece a part.
  GORELICK
};

/// How the core face is chosen.
enum class Core_face_selection {
  /// The paper's Eq. 10: the face of maximum signature. At a concave junction the k-ring
  /// maximum reaches deep into the body, so this face often sits where a limb meets the torso.
  MAX_SIGNATURE,
  /// The face nearest to the deepest voxel (maximum of U) of the volume the component encloses:
  /// the middle of the main body.
  NEAREST_TO_DEEPEST_VOXEL
};

/// How the recursive decomposition ends.
enum class Decomposition_strategy {
  /// The paper's Table 1 exactly: the first failed exit test ends the loop.
  PAPER,
  /// The package's default: a branch whose exit test fails stays in the main part and is no
  /// longer a candidate far face; the loop goes on until no candidate is left.
  ALL_BRANCHES
};

/// Where along the geodesic path core -> far the peak face f_p lies.
enum class Peak_face_rule {
  /// The paper's 5.2: the N1-th face from the core, N1 the number of faces above Otsu's threshold.
  COUNT,
  /// The last face above the threshold, counted from the core: where the signature finally
  /// drops, so that a limb is not cut short when the path runs long over the body.
  LAST_HIGH
};

/// Thrown by the library for input it cannot process (empty mesh, non-finite coordinates,
/// non-triangle faces where triangles are needed, no inside voxel, a grid too large) and for
/// named parameters out of range. `parameter()` names the named parameter that would change
/// the outcome, where there is one (`memory_limit`, `close_holes`, `voxel_resolution`, ...).
class Invalid_input_error : public std::invalid_argument
{
public:
  explicit Invalid_input_error(const std::string& what, const std::string& parameter = std::string())
    : std::invalid_argument(what), m_parameter(parameter)
  {}
  const std::string& parameter() const { return m_parameter; }

private:
  std::string m_parameter;
};

namespace internal_np {

// Tags of the package's own named parameters.
enum voxel_resolution_t { voxel_resolution };
enum voxelizer_t { voxelizer };
enum poisson_solver_t { poisson_solver };
enum solver_tolerance_t { solver_tolerance };
enum signature_ring_t { signature_ring };
enum statistics_t { statistics };
enum maximum_voxels_t { maximum_voxels };
enum segmentation_method_t { segmentation_method };
enum decomposition_strategy_t { decomposition_strategy };
enum exit_threshold_t { exit_threshold };
enum min_part_size_t { min_part_size };
enum max_part_fraction_t { max_part_fraction };
enum refine_boundaries_t { refine_boundaries };
enum refinement_band_t { refinement_band };
enum refinement_convex_weight_t { refinement_convex_weight };
enum refinement_edge_length_weighting_t { refinement_edge_length_weighting };
enum refinement_denoised_creases_t { refinement_denoised_creases };
enum denoised_geodesics_t { denoised_geodesics };
enum gorelick_fraction_t { gorelick_fraction };
enum segmentation_statistics_t { segmentation_statistics };
enum decomposition_log_t { decomposition_log };
enum signature_map_t { signature_map };
enum core_face_selection_t { core_face_selection };
enum peak_face_rule_t { peak_face_rule };
enum stump_boundary_ratio_t { stump_boundary_ratio };
enum close_holes_t { close_holes };
enum memory_limit_t { memory_limit };
enum principal_frame_t { principal_frame };
enum interpolated_signature_t { interpolated_signature };
enum surface_boundary_t { surface_boundary };
enum max_depth_t { max_depth };
enum core_region_slack_t { core_region_slack };
enum part_exit_threshold_t { part_exit_threshold };
enum segmentation_hierarchy_t { segmentation_hierarchy };
enum threads_t { threads };
enum consensus_grids_t { consensus_grids };
enum cut_window_t { cut_window };
enum concave_cut_share_t { concave_cut_share };
enum coarse_faces_t { coarse_faces };

// Rebuilds the chain `b` on top of the chain `a`, so that both are searched.
template <typename A, typename T, typename Tag>
CGAL::Named_function_parameters<T, Tag, A>
combine_parameters(const A& a, const CGAL::Named_function_parameters<T, Tag, CGAL::internal_np::No_property>& b)
{
  return CGAL::Named_function_parameters<T, Tag, A>(b.v, a);
}

template <typename A, typename T, typename Tag, typename Base>
auto combine_parameters(const A& a, const CGAL::Named_function_parameters<T, Tag, Base>& b)
{
  auto rest = combine_parameters(a, static_cast<const Base&>(b));
  return CGAL::Named_function_parameters<T, Tag, decltype(rest)>(b.v, rest);
}

/// Combines two lists of named parameters (CGAL's and the package's) into one:
/// `CGAL_ext::parameters::voxel_resolution(96) | CGAL::parameters::vertex_point_map(vpm)`.
/// Found by argument-dependent lookup when either side holds one of the package's parameters.
template <typename T1, typename Tag1, typename Base1, typename T2, typename Tag2, typename Base2>
auto operator|(const CGAL::Named_function_parameters<T1, Tag1, Base1>& a,
               const CGAL::Named_function_parameters<T2, Tag2, Base2>& b)
{
  return combine_parameters(a, b);
}

} // namespace internal_np

namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::default_values;
using CGAL::parameters::get_parameter;
using CGAL::parameters::verbose;
using internal_np::operator|;

#define CGAL_EXT_NAMED_PARAMETER(NAME)                                                  \
  template <typename T>                                                                 \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& value)        \
  {                                                                                     \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(value);            \
  }

CGAL_EXT_NAMED_PARAMETER(voxel_resolution)
CGAL_EXT_NAMED_PARAMETER(statistics)
CGAL_EXT_NAMED_PARAMETER(segmentation_method)
CGAL_EXT_NAMED_PARAMETER(decomposition_strategy)
CGAL_EXT_NAMED_PARAMETER(exit_threshold)
CGAL_EXT_NAMED_PARAMETER(refine_boundaries)
CGAL_EXT_NAMED_PARAMETER(segmentation_statistics)
CGAL_EXT_NAMED_PARAMETER(decomposition_log)
CGAL_EXT_NAMED_PARAMETER(signature_map)
CGAL_EXT_NAMED_PARAMETER(close_holes)
CGAL_EXT_NAMED_PARAMETER(memory_limit)
CGAL_EXT_NAMED_PARAMETER(max_depth)
CGAL_EXT_NAMED_PARAMETER(segmentation_hierarchy)
CGAL_EXT_NAMED_PARAMETER(threads)
CGAL_EXT_NAMED_PARAMETER(consensus_grids)

/// The research switches: the choices the defaults were measured against (`doc/measurements.md`),
/// read by the benchmarks and the tests. Each default is a fixed choice of the method; a user
/// has no reason to set these, and they may change or go without notice.
namespace experimental {

CGAL_EXT_NAMED_PARAMETER(voxelizer)
CGAL_EXT_NAMED_PARAMETER(poisson_solver)
CGAL_EXT_NAMED_PARAMETER(solver_tolerance)
CGAL_EXT_NAMED_PARAMETER(signature_ring)
CGAL_EXT_NAMED_PARAMETER(maximum_voxels)
CGAL_EXT_NAMED_PARAMETER(min_part_size)
CGAL_EXT_NAMED_PARAMETER(max_part_fraction)
CGAL_EXT_NAMED_PARAMETER(refinement_band)
CGAL_EXT_NAMED_PARAMETER(refinement_convex_weight)
CGAL_EXT_NAMED_PARAMETER(refinement_edge_length_weighting)
CGAL_EXT_NAMED_PARAMETER(refinement_denoised_creases)
CGAL_EXT_NAMED_PARAMETER(denoised_geodesics)
CGAL_EXT_NAMED_PARAMETER(gorelick_fraction)
CGAL_EXT_NAMED_PARAMETER(core_face_selection)
CGAL_EXT_NAMED_PARAMETER(peak_face_rule)
CGAL_EXT_NAMED_PARAMETER(stump_boundary_ratio)
CGAL_EXT_NAMED_PARAMETER(cut_window)
CGAL_EXT_NAMED_PARAMETER(concave_cut_share)
CGAL_EXT_NAMED_PARAMETER(principal_frame)
CGAL_EXT_NAMED_PARAMETER(interpolated_signature)
CGAL_EXT_NAMED_PARAMETER(surface_boundary)
CGAL_EXT_NAMED_PARAMETER(core_region_slack)
CGAL_EXT_NAMED_PARAMETER(part_exit_threshold)
CGAL_EXT_NAMED_PARAMETER(coarse_faces)

} // namespace experimental

#undef CGAL_EXT_NAMED_PARAMETER

} // namespace parameters

/// Defaults of the named parameters, in one place: the library, the tools and the benchmarks
/// read them here.
namespace defaults {
constexpr Segmentation_method segmentation_method = Segmentation_method::RECURSIVE_POISSON;
constexpr Decomposition_strategy decomposition_strategy = Decomposition_strategy::ALL_BRANCHES;
constexpr Peak_face_rule peak_face_rule = Peak_face_rule::COUNT;
/// Voxels along the bounding box's longest side. Chosen on the PSB development split (README).
constexpr int voxel_resolution = 64;
constexpr Voxelizer voxelizer = Voxelizer::AABB_RAY_PARITY;
constexpr Poisson_solver poisson_solver = Poisson_solver::MULTIGRID;
/// Relative residual ||b - A u|| / ||b|| every solver reaches.
constexpr double solver_tolerance = 1e-6;
/// k of the paper's k-ring maximum (Eq. 6).
constexpr int signature_ring = 2;
/// Grids with more voxels are refused up front (see also `memory_limit`: about 14 bytes per voxel
/// plus 300 per inside voxel).
constexpr double maximum_voxels = 1.2e9;
/// The grid is laid in the shape's principal frame (area-weighted principal axes of the surface
/// about its centroid), so that a turned or moved mesh gets the same grid; `false` lays it along
/// the mesh's own axes, as the paper does.
constexpr bool principal_frame = true;
/// A vertex's signature is the maximum of U interpolated trilinearly at samples one voxel apart
/// around it (it moves continuously with the vertex); `false` takes the maximum over the voxels
/// of its k-ring, as the paper's Eq. 6 does, which jumps as a vertex crosses a voxel boundary.
constexpr bool interpolated_signature = true;
/// `true` puts U = 0 on the surface, where it crosses the axis between an inside voxel's centre
/// and an outside neighbour's (Gibou et al. 2002), rather than at the outside centres as the
/// paper does: on a ball U is 30-80x nearer the exact solution, and a face's signature moves
/// 2-8x less under a tenth of a voxel of noise. Off by default: the segmentations it gives are
/// no steadier and score no better on the PSB (doc/measurements.md, "U on the surface").
constexpr bool surface_boundary = false;
/// Open meshes are closed for the inside test (each hole fanned from its centre); `false`
/// refuses them with `Invalid_input_error`.
constexpr bool close_holes = true;
/// The exit threshold of the package's strategy (`ALL_BRANCHES`), chosen by 5-fold
/// cross-validation on the PSB (a plateau from 0.15 to 0.2, whose gains are most uniform at 0.2:
/// doc/measurements.md)
/// together with the crease test (`concave_cut_share`), which refuses the weak cuts a threshold
/// this low lets through where they lie on no concave crease (0.3 without the test).
constexpr double exit_threshold = 0.2;
/// The core face of the package's strategy: robust to junction spikes (README).
constexpr Core_face_selection core_face_selection = Core_face_selection::NEAREST_TO_DEEPEST_VOXEL;
/// With `NEAREST_TO_DEEPEST_VOXEL`, a positive value measures geodesic distances from every face
/// whose centroid is within 1 + this of the core face's distance to the deepest voxel, not from
/// the core face alone: on a round body many faces are nearly as near the deepest voxel, and
/// which one is nearest flips with a tenth of a voxel of noise (doc/measurements.md).
constexpr double core_region_slack = 0.25;
/// The paper's exit threshold, the default of the `PAPER` strategy.
constexpr double paper_exit_threshold = 0.4;
/// The exit threshold's default depends on the strategy: the paper's is the paper's own.
constexpr double exit_threshold_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? paper_exit_threshold : exit_threshold;
}
/// Likewise the frame of the grid: the paper's is the mesh's bounding box.
constexpr bool principal_frame_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? false : principal_frame;
}
/// Likewise the signature: the paper's is the k-ring voxel maximum of Eq. 6.
constexpr bool interpolated_signature_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? false : interpolated_signature;
}
/// Likewise the boundary condition: the paper's is at the outside voxels' centres.
constexpr bool surface_boundary_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? false : surface_boundary;
}
/// Likewise the core face: the paper's strategy is the paper's throughout (Eq. 10).
constexpr Core_face_selection core_face_selection_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? Core_face_selection::MAX_SIGNATURE : core_face_selection;
}
/// Levels of the hierarchy of parts: 1 decomposes the component only (the paper), 2 also each
/// part of it, and so on. Chosen on the PSB development split (README).
constexpr int max_depth = 2;
/// Likewise the depth: the paper decomposes the component only.
constexpr int max_depth_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? 1 : max_depth;
}
/// The exit threshold within a part (levels 2 and deeper), stricter than the component's: within
/// a limb of even thickness the signature still falls from the junction to the tip (w_diff up to
/// 0.55 on the generated shapes, which have no parts of parts). Such a cut lies on no concave
/// crease and the crease test refuses it (the generated shapes' test checks that their limbs stay
/// whole); without the test (`concave_cut_share` 0) 0.6 is needed.
constexpr double part_exit_threshold = 0.4;
/// Parts with fewer faces than this fraction of their connected component are merged back.
constexpr double min_part_size = 0.01;
/// A branch cut next to an earlier part extends it when their shared boundary is at least this
/// fraction of the branch's boundary with the main part (`ALL_BRANCHES` only).
constexpr double stump_boundary_ratio = 0.25;
/// A cut moves from the peak face's geodesic contour around the far face to the shortest contour
/// whose radius is within this fraction of the peak face's (`ALL_BRANCHES` only; 0: the peak
/// face's, the paper). Chosen on the PSB (README).
constexpr double cut_window = 0.1;
/// A cut is kept only when at least this share of its boundary, once refined, lies on concave
/// creases (`ALL_BRANCHES` only; 0: no test, the paper). Chosen on the PSB (README).
constexpr double concave_cut_share = 0.3;
/// An edge is a concave crease when its faces fold inwards by more than this many degrees on the
/// mesh denoised by this many pairs of Taubin's steps along the normals (vertex noise far below
/// the features would otherwise crease every flat face).
constexpr double concave_crease_degrees = 5;
/// A cut the share refuses is kept all the same when the surface turns inwards across it by at
/// least this many degrees, on average along it, within a strip of `concave_turning_window`
/// times the square root of the branch's area somewhere in the refinement's band: a fillet or a
/// crease whose single edges fold too little (a CAD block's boss, a hip). Chosen on the PSB by
/// 5-fold cross-validation (doc/measurements.md, "The crease test").
constexpr double concave_turning_degrees = 15;
constexpr double concave_turning_window = 0.05;
/// The least number of pairs of Taubin's steps that denoise the surface of the crease test (and
/// of the refinement's cost and the geodesics). A noisier mesh gets more
/// (`crease_noise_ratio`).
constexpr int crease_denoising_steps = 6;
/// A mesh whose vertices one pair of Taubin's steps moves by more than this fraction of its edge
/// length (medians over the mesh) is noisy: it gets `crease_denoising_steps` times its ratio to
/// this, at most `max_crease_denoising_steps` pairs, so that noise of a tenth of an edge does not
/// crease a wall where the clean mesh has none. The 190 development meshes of the PSB lie below
/// it but two (0.000-0.010); their copies with vertex noise of 0.1% of the diagonal at
/// 0.016-0.045 (doc/measurements.md, "Denoising by the mesh's own noise").
constexpr double crease_noise_ratio = 0.012;
constexpr int max_crease_denoising_steps = 24;
/// No part may take more than this fraction of its connected component.
constexpr double max_part_fraction = 0.5;
constexpr bool refine_boundaries = true;
/// Half-width of the refinement band, as a multiple of the square root of the part's area.
constexpr double refinement_band = 0.45;
/// eta of Eq. 14 for convex edges (1 for concave ones).
constexpr double refinement_convex_weight = 0.3;
constexpr bool refinement_edge_length_weighting = false;
/// The refinement's edge cost (Eq. 13-14) is the lesser of the mesh's and that of the surface
/// denoised for the crease test (`concave_crease_degrees`): vertex noise of 0.1% of the diagonal
/// folds a fine mesh's edges by 10 degrees and more, and the cut then followed the noise. Chosen
/// on the PSB and the stability benchmark (README).
constexpr bool refinement_denoised_creases = true;
/// Likewise the refinement's folds: the paper's are the mesh's own.
constexpr bool refinement_denoised_creases_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? false : refinement_denoised_creases;
}
/// The dual graph's edge lengths, and so every geodesic distance, are those between the face
/// centroids of that same denoised surface: vertex noise along the normals lengthens the mesh's
/// own by its zigzag. Chosen on the PSB and the stability benchmark (doc/measurements.md).
constexpr bool denoised_geodesics = true;
/// The paper's geodesics are the mesh's own.
constexpr bool denoised_geodesics_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? false : denoised_geodesics;
}
/// Gorelick et al.'s threshold: 60% of the maximum signature (paper Fig. 7).
constexpr double gorelick_fraction = 0.6;
constexpr bool verbose = false;
/// Threads of the stages that run in parallel: 0 for every core.
constexpr int threads = 0;
/// Grids whose segmentations vote: the labels are those of the grid whose segmentation is
/// nearest (area-weighted Rand index) to all the others'. The grids' resolutions step by 1/16
/// of `voxel_resolution` around it (56, 60, 64, 68, 72 at 64). One grid decides each cut on a
/// knife edge; five score better on the PSB and are steadier under noise (README).
constexpr int consensus_grids = 5;
/// Likewise the grids: the paper segments on one.
constexpr int consensus_grids_for(Decomposition_strategy strategy)
{
  return strategy == Decomposition_strategy::PAPER ? 1 : consensus_grids;
}
/// A mesh of more than twice this many faces is decomposed on a copy simplified to about this
/// many (the volume grid has 64 voxels along its longest side whatever the face count) and only
/// the parts' boundaries are refined on the mesh itself; 0 decomposes every mesh as it is.
constexpr std::size_t coarse_faces = 50000;
/// Bytes the solve may use: three quarters of the physical memory where the system tells it,
/// else 16 GiB.
inline double memory_limit()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if(pages > 0 && page > 0) return 0.75 * static_cast<double>(pages) * static_cast<double>(page);
#endif
  return 16.0 * (1u << 30);
}
} // namespace defaults

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_PARAMETERS_H
