// SPDX-License-Identifier: GPL-3.0-or-later
// What the signature stage will allocate, so that a grid too large is refused before it is.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MEMORY_ESTIMATE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MEMORY_ESTIMATE_H

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace CGAL_ext {
namespace internal {

/// Three quarters of the machine's physical memory where the system tells it, else 16 GiB.
inline double default_memory_limit()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if(pages > 0 && page > 0) return 0.75 * static_cast<double>(pages) * static_cast<double>(page);
#endif
  return 16.0 * (1u << 30);
}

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

/// Throws `Invalid_input_error` naming the estimate, the limit and the parameter to change.
inline void check_memory(double bytes, double limit, const std::string& what)
{
  if(bytes > limit)
    throw Invalid_input_error(what + " would need about " + gigabytes(bytes) + ", over the memory limit of " +
                              gigabytes(limit) + " (lower the voxel resolution, or raise memory_limit, --memory-limit)");
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_MEMORY_ESTIMATE_H
