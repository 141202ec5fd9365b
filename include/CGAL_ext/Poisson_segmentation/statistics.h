// SPDX-License-Identifier: GPL-3.0-or-later
// What the package's functions report through their `statistics`, `segmentation_statistics`
// and `decomposition_log` named parameters.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_STATISTICS_H
#define CGAL_EXT_POISSON_SEGMENTATION_STATISTICS_H

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <cstddef>
#include <vector>

namespace CGAL_ext {

/// Filled by the functions that accept the `statistics` named parameter.
struct Poisson_signature_statistics
{
  int grid_size[3] = {0, 0, 0};        ///< voxels along x, y and z
  double voxel_size = 0;               ///< edge length h of a voxel, in mesh units
  std::size_t inside_voxels = 0;       ///< voxels whose centre is inside the mesh
  int solver_iterations = 0;           ///< iterations of the iterative solvers (0 for Cholesky)
  double solver_relative_residual = 0; ///< ||b - A u|| / ||b|| reached
  double max_potential = 0;            ///< maximum of U in grid units (h = 1)
  double max_signature = 0;            ///< the largest face signature, in mesh units
  double seconds_voxelize = 0;         ///< wall-clock time of the voxelization
  double seconds_solve = 0;            ///< wall-clock time of the Poisson solve
  double seconds_signature = 0;        ///< wall-clock time of the face signature
  std::size_t holes_closed = 0;        ///< border cycles closed for the inside test
  std::size_t border_edges = 0;        ///< edges with a face on one side only
  std::size_t zero_signature_faces = 0; ///< faces thinner than a voxel (signature 0)
  double estimated_bytes = 0;          ///< the solve's memory estimate checked against `memory_limit`
  unsigned threads = 1;                ///< threads the voxelization and the signature ran on
  int resolution = 0;                  ///< voxels along the box's longest side (`voxel_resolution`; a consensus grid's own)
  Voxelizer voxelizer = defaults::voxelizer;           ///< the inside test used (`voxelizer`)
  Poisson_solver solver = defaults::poisson_solver;    ///< the solver used (`poisson_solver`)
  int ring = 0;                        ///< k of the k-ring (`signature_ring`)
  bool principal_frame = false;        ///< the grid lay in the shape's principal frame (`principal_frame`)
  bool interpolated_signature = false; ///< the signature interpolated U (`interpolated_signature`)
  bool surface_boundary = false;       ///< U = 0 on the surface (`surface_boundary`)
};

/// One pass of the decomposition loop (paper Table 1), for logs and the examples.
struct Decomposition_step
{
  std::size_t core_face = 0, far_face = 0, peak_face = 0;
  std::size_t path_length = 0; ///< faces on the geodesic path core -> far
  std::size_t high_count = 0;  ///< N1: faces of the path above Otsu's threshold
  double threshold = 0;        ///< Otsu's threshold, in signature units
  double w1 = 0, w2 = 0;       ///< mean signature above and below the threshold on the path
  double w_diff = 0;           ///< |w1 - w2| / max(w1, w2) (Eq. 12)
  bool cut = false;            ///< faces were cut off the main part
  int extends_part = 0;        ///< > 0: the cut extends this earlier part (a stump), no new part
  std::size_t part_faces = 0;  ///< faces of the part made, or of the branch given up
  /// share of the refined cut on concave creases; -1: not judged, or kept by the turning alone
  double concave_share = -1;
  double concave_turning = -1; ///< degrees the surface turns inwards across the cut; -1: not judged
  const char* reason = "";     ///< why no part was made
  int level = 1;               ///< 1 on the component, 2 within a part of level 1, ...
};

/// One label of the result as a node of the hierarchy of parts (see `max_depth`): level 1 holds
/// the component's main part and the parts cut from it, level L + 1 the parts cut from a part
/// of level L, which keeps what was not cut from it. A part at level L thus stands for its own
/// faces and those of all its descendants.
struct Segmented_part
{
  std::size_t label = 0;
  long parent = -1;        ///< the label it was cut from; -1 at level 1
  int level = 1;
  std::size_t faces = 0;   ///< faces with this very label (descendants excluded)
  double w_diff = 0;       ///< of the cut that made it (Eq. 12); 0 for a main part of level 1
  /// Grids of the consensus (`consensus_grids`) whose segmentation has this part, itself
  /// included: a part with an area Jaccard index of at least 1/2 with it; 1 with one grid.
  /// Parts that every grid makes survive noise (`doc/measurements.md`), those of one or two rarely.
  int support = 1;
};

/// What the boundary refinement (paper section 6) did to one part.
struct Refinement_report
{
  int part = 0;                ///< the part's label within its component
  std::size_t band_faces = 0;  ///< faces of the search region R_S
  std::size_t moved_to_part = 0, moved_to_main = 0;
  double flow = 0;             ///< the maximum flow, the cost of the cut
};

/// Filled by `poisson_segmentation()` through its `segmentation_statistics` named parameter.
struct Poisson_segmentation_statistics
{
  Poisson_signature_statistics signature;      ///< the signature stage
  std::size_t components = 0;                  ///< connected components segmented
  std::size_t parts = 0;                       ///< labels written (the return value)
  std::vector<std::size_t> main_part_labels;   ///< the main part's label, per component (largest first)
  std::size_t decomposition_steps = 0;         ///< passes of the decomposition loop, all components
  std::vector<Refinement_report> refinements;  ///< one per refined part, at every level
  Decomposition_strategy strategy = defaults::decomposition_strategy; ///< (`decomposition_strategy`)
  int voxel_resolution = 0;                    ///< the resolution asked for (`voxel_resolution`; the kept grid's: `consensus_resolution`)
  int max_depth = 0;                           ///< the depth asked for (`max_depth`, the strategy's by default)
  double exit_threshold = 0;                   ///< the first level's threshold (`exit_threshold`, likewise)
  int levels = 0;                              ///< the deepest level with a part
  double seconds_dual_graph = 0;               ///< building the dual graph
  /// Pairs of Taubin's steps that denoised the surface of the crease test: 6, more on a noisy
  /// mesh (`defaults::crease_noise_ratio`); for a mesh decomposed on a simplified copy, the copy's.
  int crease_denoising_steps = 0;
  double seconds_decomposition = 0;            ///< the coarse decomposition, all components
  double seconds_refinement = 0;               ///< the graph-cut refinement and the clean-up
  std::size_t consensus_grids = 1;             ///< grids whose segmentations voted (`consensus_grids`)
  int consensus_resolution = 0;                ///< the resolution of the grid whose labels were kept
  double seconds_consensus = 0;                ///< all the grids' segmentations, wall clock (0 for one grid)
  /// Mean 1 - Rand index (area-weighted) between the voting grids' labels, pair by pair (0 for
  /// one grid): how far the answer is from every decision's knife edge; a mesh whose grids
  /// disagree also changes most under noise, bending and remeshing (`doc/measurements.md`).
  double consensus_spread = 0;
  /// Faces of the simplified copy the mesh was decomposed on (`coarse_faces`), 0 when it was
  /// decomposed as it is; `seconds_simplification` made the copy and the map of faces to it.
  std::size_t simplified_faces = 0;
  double seconds_simplification = 0;
};

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_STATISTICS_H
