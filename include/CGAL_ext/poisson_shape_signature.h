// SPDX-License-Identifier: GPL-3.0-or-later
// The Poisson shape signature of Pan, Chen and Liu (2009), sections 4.1-4.3: voxelize,
// solve Delta U = -1, and take the k-ring maximum of U around each face's vertices.

#ifndef CGAL_EXT_POISSON_SHAPE_SIGNATURE_H
#define CGAL_EXT_POISSON_SHAPE_SIGNATURE_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/face_signature.h>
#include <CGAL_ext/Poisson_segmentation/internal/memory_estimate.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_triangles.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/poisson_solver.h>
#include <CGAL_ext/Poisson_segmentation/voxelize.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <chrono>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL_ext {
namespace internal {

inline double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One line per stage on std::cerr, written whole so that lines of parallel runs stay apart.
class Stage_reporter
{
public:
  explicit Stage_reporter(bool on) : m_on(on) {}
  bool on() const { return m_on; }
  template <typename... Parts>
  void operator()(const Parts&... parts) const
  {
    if(!m_on) return;
    std::ostringstream line;
    line.precision(4);
    line << "[CGAL_ext] ";
    (line << ... << parts);
    line << '\n';
    std::cerr << line.str() << std::flush;
  }

private:
  bool m_on;
};

// Writes statistics where the caller asked for them through the `statistics` named parameter.
inline void store_statistics(CGAL::internal_np::Param_not_found, const Poisson_signature_statistics&) {}
inline void store_statistics(Poisson_signature_statistics* target, const Poisson_signature_statistics& s)
{
  if(target != nullptr) *target = s;
}

/// Everything the signature stage computes, for the library's later stages and the tools.
struct Poisson_signature_result
{
  Mesh_geometry geometry;
  Voxel_grid grid;
  Poisson_solution solution;
  std::vector<double> face_signature; // by face index, in mesh units (h^2 times grid units)
  Poisson_signature_statistics statistics;
};

template <typename TriangleMesh, typename NamedParameters>
Poisson_signature_result compute_poisson_signature(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const int resolution = choose_parameter(get_parameter(np, internal_np::voxel_resolution), defaults::voxel_resolution);
  const Voxelizer method = choose_parameter(get_parameter(np, internal_np::voxelizer), defaults::voxelizer);
  const Poisson_solver solver = choose_parameter(get_parameter(np, internal_np::poisson_solver), defaults::poisson_solver);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::solver_tolerance), defaults::solver_tolerance);
  const int ring = choose_parameter(get_parameter(np, internal_np::signature_ring), defaults::signature_ring);
  const double max_voxels = choose_parameter(get_parameter(np, internal_np::maximum_voxels), defaults::maximum_voxels);
  const bool close_holes = choose_parameter(get_parameter(np, internal_np::close_holes), defaults::close_holes);
  const double memory_limit = choose_parameter(get_parameter(np, internal_np::memory_limit), default_memory_limit());
  const Stage_reporter report(choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false));
  if(ring < 0) throw Invalid_input_error("the signature ring must be at least 0, got " + std::to_string(ring));
  if(!(tolerance > 0 && tolerance < 1))
    throw Invalid_input_error("the solver tolerance must be in (0, 1), got " + std::to_string(tolerance));

  Poisson_signature_result r;
  auto start = std::chrono::steady_clock::now();
  r.geometry = read_mesh_geometry(tm, np);
  r.statistics.holes_closed = r.geometry.number_of_holes;
  r.statistics.border_edges = r.geometry.number_of_border_edges;
  if(r.geometry.number_of_holes > 0 && !close_holes)
    throw Invalid_input_error("the mesh is open: " + std::to_string(r.geometry.number_of_holes) + " holes, " +
                              std::to_string(r.geometry.number_of_border_edges) +
                              " border edges (refused: close_holes is false, --refuse-open)");
  {
    // The grid's size is known from the box alone: refuse it before allocating anything.
    const Voxel_grid::Dimensions d = Voxel_grid::dimensions(r.geometry.lo, r.geometry.hi, resolution);
    check_memory(estimated_solve_bytes(d.voxels, 0, solver), memory_limit,
                 "a grid of " + d.to_string() + " voxels");
  }
  r.grid = Voxel_grid(r.geometry.lo, r.geometry.hi, resolution, max_voxels);
  voxelize_with(method, tm, r.geometry, r.grid, np);
  r.statistics.seconds_voxelize = seconds_since(start);
  r.statistics.inside_voxels = r.grid.number_of_inside_voxels();
  for(int a = 0; a < 3; ++a) r.statistics.grid_size[a] = r.grid.size(a);
  r.statistics.voxel_size = r.grid.voxel_size();
  if(r.statistics.inside_voxels == 0)
    throw Invalid_input_error("no voxel centre is inside the mesh (is it closed and of some thickness? "
                              "raise the voxel resolution)");
  report("voxelize: ", r.grid.size(0), "x", r.grid.size(1), "x", r.grid.size(2), " grid, h = ", r.grid.voxel_size(), ", ",
         r.statistics.inside_voxels, " inside voxels, ", r.geometry.number_of_holes, " holes closed, ",
         r.statistics.seconds_voxelize, " s");
  r.statistics.estimated_bytes = estimated_solve_bytes(static_cast<double>(r.grid.number_of_voxels()),
                                                       static_cast<double>(r.statistics.inside_voxels), solver);
  check_memory(r.statistics.estimated_bytes, memory_limit,
               "solving on " + std::to_string(r.statistics.inside_voxels) + " inside voxels");

  start = std::chrono::steady_clock::now();
  r.solution = solve_poisson(r.grid, solver, tolerance);
  r.statistics.seconds_solve = seconds_since(start);
  r.statistics.solver_iterations = r.solution.iterations;
  r.statistics.solver_relative_residual = r.solution.relative_residual;
  r.statistics.max_potential = r.solution.max_potential;
  report("solve: ", r.solution.iterations, " iterations, relative residual ", r.solution.relative_residual,
         ", max U ", r.solution.max_potential, " (grid units), memory estimate ", r.statistics.estimated_bytes / 1e6, " MB, ",
         r.statistics.seconds_solve, " s");

  start = std::chrono::steady_clock::now();
  r.face_signature = face_signature(r.geometry, vertex_signature(r.geometry.points, r.grid, r.solution.potential, ring));
  const double h2 = r.grid.voxel_size() * r.grid.voxel_size();
  for(double& w : r.face_signature) w *= h2;
  for(std::size_t f = 0; f < r.face_signature.size(); ++f)
    if(r.face_signature[f] == 0 && r.geometry.faces[f].size() >= 3) ++r.statistics.zero_signature_faces;
  report("signature: ", r.face_signature.size(), " faces, ", r.statistics.zero_signature_faces,
         " thinner than a voxel (signature 0), ", seconds_since(start), " s");
  r.statistics.seconds_signature = seconds_since(start);
  return r;
}

} // namespace internal

/// \ingroup PkgPoissonSegmentationRef
/// Computes the Poisson shape signature of every face of `tm` (Pan, Chen and Liu 2009, Eq. 6):
/// the mesh is voxelized, `Delta U = -1` is solved on the inside voxels with `U = 0` outside,
/// and the signature of a face is the mean over its vertices of the maximum of U over the
/// (2k+1)^3 voxels around the vertex's voxel. Values are in squared mesh units (U of the
/// continuous equation, grid values times h^2), so scaling the mesh by s scales them by s^2.
/// Faces with no inside voxel in reach (parts thinner than a voxel) get 0.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
/// \tparam FaceSignatureMap a writable property map from faces to `double`
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{voxel_resolution}
///     \cgalParamDescription{voxels along the longest side of the bounding box (2 of margin on each end)}
///     \cgalParamType{int, at least 8}
///     \cgalParamDefault{64}
///   \cgalParamNEnd
///   \cgalParamNBegin{voxelizer}
///     \cgalParamDescription{the inside test: ray parity through an AABB tree, the paper's Z-buffer, or `Side_of_triangle_mesh`}
///     \cgalParamType{`CGAL_ext::Voxelizer`}
///     \cgalParamDefault{`Voxelizer::AABB_RAY_PARITY`}
///   \cgalParamNEnd
///   \cgalParamNBegin{poisson_solver}
///     \cgalParamDescription{multigrid-preconditioned CG, plain CG, or the paper's sparse Cholesky}
///     \cgalParamType{`CGAL_ext::Poisson_solver`}
///     \cgalParamDefault{`Poisson_solver::MULTIGRID`}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver_tolerance}
///     \cgalParamDescription{relative residual ||b - A u|| / ||b|| the iterative solvers reach}
///     \cgalParamType{double in (0, 1)}
///     \cgalParamDefault{1e-6}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_ring}
///     \cgalParamDescription{k of the k-ring voxel maximum of Eq. 6}
///     \cgalParamType{int, at least 0}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_voxels}
///     \cgalParamDescription{grids with more voxels are refused up front}
///     \cgalParamType{double}
///     \cgalParamDefault{1.2e9}
///   \cgalParamNEnd
///   \cgalParamNBegin{close_holes}
///     \cgalParamDescription{an open mesh (border edges) is closed for the inside test, each hole by a fan of triangles from the centre of its border; with `false` it is refused}
///     \cgalParamType{bool}
///     \cgalParamDefault{true}
///   \cgalParamNEnd
///   \cgalParamNBegin{memory_limit}
///     \cgalParamDescription{bytes the solve may use: a grid whose estimate (about 14 bytes per voxel and 300 per inside voxel, more for Cholesky) exceeds it is refused before it is allocated}
///     \cgalParamType{double}
///     \cgalParamDefault{three quarters of the physical memory (16 GiB where the system does not tell)}
///   \cgalParamNEnd
///   \cgalParamNBegin{verbose}
///     \cgalParamDescription{one line per stage on `std::cerr`, with its time and key numbers (CGAL's own `CGAL::parameters::verbose`)}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{statistics}
///     \cgalParamDescription{filled with the grid size, inside voxels, solver iterations, residual and stage times}
///     \cgalParamType{`CGAL_ext::Poisson_signature_statistics*`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{its `Compute_x_3` (y, z) read coordinates; `Side_of_triangle_mesh` uses it}
///     \cgalParamDefault{the kernel of the vertex point map's value type}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map, face_index_map}
///     \cgalParamDescription{as in CGAL}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Open meshes: each hole (border cycle) is closed, for the inside test only, by a fan of
/// triangles from the centre of its border; the faces and their signatures are the mesh's own.
/// Overlapping shells and self-intersections: the union of what they enclose is inside (winding
/// number); the orientation of the faces does not matter.
///
/// \throws CGAL_ext::Invalid_input_error for an empty mesh, non-finite coordinates, a grid over
/// `maximum_voxels` or a solve over `memory_limit`, an open mesh with `close_holes(false)`, or a
/// mesh with no inside voxel (no volume, or thinner than a voxel everywhere).
template <typename TriangleMesh, typename FaceSignatureMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
void poisson_shape_signature(const TriangleMesh& tm, FaceSignatureMap signature,
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::get_parameter;
  const internal::Poisson_signature_result r = internal::compute_poisson_signature(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  for(auto f : faces(tm)) put(signature, f, r.face_signature[static_cast<std::size_t>(get(fim, f))]);
  internal::store_statistics(get_parameter(np, internal_np::statistics), r.statistics);
}

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SHAPE_SIGNATURE_H
