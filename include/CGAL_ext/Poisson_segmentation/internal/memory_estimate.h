// SPDX-License-Identifier: GPL-3.0-or-later
// What the signature stage will allocate, so that a grid too large is refused before it is.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MEMORY_ESTIMATE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MEMORY_ESTIMATE_H

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

namespace CGAL_ext {
namespace internal {

/// Peak bytes of the solve, measured (README, issue 2): the dense per-voxel arrays (inside flag,
/// unknown number, potential, and their multigrid levels) plus, per unknown, the solver's
/// vectors and stencil; sparse Cholesky's fill grows like n^(4/3) on a 3D grid.
inline double estimated_solve_bytes(double voxels, double unknowns, Poisson_solver solver)
{
  double bytes = 14.0 * voxels + 300.0 * unknowns;
  if(solver == Poisson_solver::CHOLESKY) bytes += 75.0 * unknowns * std::cbrt(unknowns);
  return bytes;
}

inline std::string gigabytes(double bytes)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f GB", bytes / 1e9);
  return buffer;
}

/// Peak bytes of the dual graph and the arrays built with it, counted from them: per face the
/// centroid, normal and area, the denoised surface's centroid and normal, the denoising's
/// neighbour lists and about three edges (the graph's and the lists it is built from); per
/// vertex the denoised point, its normal and the step's copy.
inline double estimated_dual_graph_bytes(double faces, double vertices) { return 420.0 * faces + 80.0 * vertices; }

/// Throws `Invalid_input_error` naming the estimate, the limit and what to change.
inline void check_memory(double bytes, double limit, const std::string& what,
                         const std::string& advice = "lower voxel_resolution, or raise memory_limit")
{
  if(bytes > limit)
    throw Invalid_input_error(what + " would need about " + gigabytes(bytes) + ", over the memory limit of " +
                                  gigabytes(limit) + " (" + advice + ")",
                              "memory_limit");
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MEMORY_ESTIMATE_H
