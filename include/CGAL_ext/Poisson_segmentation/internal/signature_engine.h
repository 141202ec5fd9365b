// SPDX-License-Identifier: GPL-3.0-or-later
// The signature stage's engine (paper 4.1-4.3): the mesh read once, voxelized, the Poisson
// equation solved and the k-ring signature taken, with the checks and reports of each step.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SIGNATURE_ENGINE_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SIGNATURE_ENGINE_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/internal/face_signature.h>
#include <CGAL_ext/Poisson_segmentation/internal/memory_estimate.h>
#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>
#include <CGAL_ext/Poisson_segmentation/internal/principal_frame.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/reporting.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/internal/surface_boundary.h>
#include <CGAL_ext/Poisson_segmentation/internal/voxelizers.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/poisson_solver.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <CGAL/Named_function_parameters.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// Everything the signature stage computes, for the library's later stages and the tools.
struct Poisson_signature_result
{
  /// Shared by the grids of a consensus: each would otherwise hold a copy of the mesh.
  std::shared_ptr<const Mesh_geometry> geometry;
  Voxel_grid grid;
  Poisson_solution solution;
  std::vector<double> face_signature; // by face index, h^2 times grid units, h in the geometry's units
  Poisson_signature_statistics statistics;

  /// The signature in the mesh's own units (`face_signature` is in the geometry's, which
  /// `normalize_scale` made of ordinary size): exact, a power of two.
  double to_mesh_units() const { return std::ldexp(1.0, -2 * geometry->scale_exponent); }
  std::vector<double> mesh_unit_signature() const
  {
    std::vector<double> w = face_signature;
    for(double& x : w) x *= to_mesh_units();
    return w;
  }
};

/// The mesh's geometry as every grid reads it: holes counted (an open mesh is refused unless
/// `close_holes`), scaled by a power of two to a size of about 1, moved to the shape's principal
/// frame unless asked otherwise.
template <typename TriangleMesh, typename NamedParameters>
Mesh_geometry signature_geometry(const TriangleMesh& tm, const NamedParameters& np, const Signature_settings& s)
{
  Mesh_geometry geometry = read_mesh_geometry(tm, np);
  if(geometry.number_of_holes > 0 && !s.close_holes)
    throw Invalid_input_error("the mesh is open: " + std::to_string(geometry.number_of_holes) + " holes, " +
                                  std::to_string(geometry.number_of_border_edges) +
                                  " border edges (refused: close_holes is false)",
                              "close_holes");
  normalize_scale(geometry);
  if(s.in_principal_frame) move_to_principal_frame(geometry);
  return geometry;
}

/// The signature on one grid (`s.resolution`) of `geometry`, which `signature_geometry` read.
/// `seconds_geometry`, the time that took, is counted in the voxelization's.
template <typename TriangleMesh, typename NamedParameters>
Poisson_signature_result signature_on_grid(const TriangleMesh& tm, const NamedParameters& np,
                                           std::shared_ptr<const Mesh_geometry> geometry,
                                           const Signature_settings& s, double seconds_geometry = 0)
{
  const Stage_reporter report(s.verbose);
  Poisson_signature_result r;
  auto start = std::chrono::steady_clock::now();
  r.geometry = std::move(geometry);
  r.statistics.holes_closed = r.geometry->number_of_holes;
  r.statistics.border_edges = r.geometry->number_of_border_edges;
  {
    // The grid's size is known from the box alone: refuse it before allocating anything.
    const Voxel_grid::Dimensions d = Voxel_grid::dimensions(r.geometry->lo, r.geometry->hi, s.resolution);
    check_memory(estimated_solve_bytes(d.voxels, 0, s.solver), s.memory_limit,
                 "a grid of " + d.to_string() + " voxels");
  }
  r.grid = Voxel_grid(r.geometry->lo, r.geometry->hi, s.resolution, s.max_voxels);
  voxelize_with(s.voxelizer, tm, *r.geometry, r.grid, np, s.threads);
  r.statistics.threads = s.threads;
  r.statistics.resolution = s.resolution;
  r.statistics.voxelizer = s.voxelizer;
  r.statistics.solver = s.solver;
  r.statistics.ring = s.ring;
  r.statistics.principal_frame = s.in_principal_frame;
  r.statistics.interpolated_signature = s.interpolated;
  r.statistics.surface_boundary = s.surface_boundary;
  r.statistics.seconds_voxelize = seconds_geometry + seconds_since(start);
  r.statistics.inside_voxels = r.grid.number_of_inside_voxels();
  for(int a = 0; a < 3; ++a) r.statistics.grid_size[a] = r.grid.size(a);
  r.statistics.voxel_size = std::ldexp(r.grid.voxel_size(), -r.geometry->scale_exponent);
  if(r.statistics.inside_voxels == 0)
    throw Invalid_input_error("no voxel centre is inside the mesh (is it closed and of some thickness? "
                              "raise voxel_resolution)",
                              "voxel_resolution");
  report("voxelize: ", r.grid.size(0), "x", r.grid.size(1), "x", r.grid.size(2), " grid, h = ", r.grid.voxel_size(), ", ",
         r.statistics.inside_voxels, " inside voxels, ", r.geometry->number_of_holes, " holes closed, ",
         r.statistics.seconds_voxelize, " s");
  r.statistics.estimated_bytes = estimated_solve_bytes(static_cast<double>(r.grid.number_of_voxels()),
                                                       static_cast<double>(r.statistics.inside_voxels), s.solver);
  check_memory(r.statistics.estimated_bytes, s.memory_limit,
               "solving on " + std::to_string(r.statistics.inside_voxels) + " inside voxels");

  start = std::chrono::steady_clock::now();
  std::vector<std::pair<std::size_t, double>> boundary_terms;
  if(s.surface_boundary)
    boundary_terms = surface_boundary_terms(*r.geometry, r.geometry->closed_triangles(), r.grid, s.threads);
  r.solution = solve_poisson(r.grid, s.solver, s.tolerance, 20000, &boundary_terms);
  r.statistics.seconds_solve = seconds_since(start);
  r.statistics.solver_iterations = r.solution.iterations;
  r.statistics.solver_relative_residual = r.solution.relative_residual;
  r.statistics.max_potential = r.solution.max_potential;
  report("solve: ", r.solution.iterations, " iterations, relative residual ", r.solution.relative_residual,
         ", max U ", r.solution.max_potential, " (grid units), memory estimate ", r.statistics.estimated_bytes / 1e6, " MB, ",
         r.statistics.seconds_solve, " s");

  start = std::chrono::steady_clock::now();
  const std::vector<double> vertex_values =
      s.interpolated ? interpolated_vertex_signature(r.geometry->points, r.grid, r.solution.potential, s.ring, s.threads)
                     : vertex_signature(r.geometry->points, r.grid, r.solution.potential, s.ring);
  r.face_signature = face_signature(*r.geometry, vertex_values);
  const double h2 = r.grid.voxel_size() * r.grid.voxel_size();
  for(double& w : r.face_signature) w *= h2;
  for(std::size_t f = 0; f < r.face_signature.size(); ++f) {
    if(r.face_signature[f] == 0 && r.geometry->faces[f].size() >= 3) ++r.statistics.zero_signature_faces;
    r.statistics.max_signature = (std::max)(r.statistics.max_signature, r.face_signature[f] * r.to_mesh_units());
  }
  report("signature: ", r.face_signature.size(), " faces, ", r.statistics.zero_signature_faces,
         " thinner than a voxel (signature 0), ", seconds_since(start), " s");
  r.statistics.seconds_signature = seconds_since(start);
  return r;
}

/// The signature on the grid `s` asks for (CGAL's maps from `np`).
template <typename TriangleMesh, typename NamedParameters>
Poisson_signature_result compute_poisson_signature(const TriangleMesh& tm, const NamedParameters& np,
                                                   const Signature_settings& s)
{
  const auto start = std::chrono::steady_clock::now();
  auto geometry = std::make_shared<const Mesh_geometry>(signature_geometry(tm, np, s));
  return signature_on_grid(tm, np, std::move(geometry), s, seconds_since(start));
}

} // namespace internal

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_SIGNATURE_ENGINE_H
