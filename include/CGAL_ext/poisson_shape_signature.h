// SPDX-License-Identifier: GPL-3.0-or-later
// The Poisson shape signature of Pan, Chen and Liu (2009), sections 4.1-4.3: voxelize,
// solve Delta U = -1, and take the k-ring maximum of U around each face's vertices.

#ifndef CGAL_EXT_POISSON_SHAPE_SIGNATURE_H
#define CGAL_EXT_POISSON_SHAPE_SIGNATURE_H

#include <CGAL_ext/Poisson_segmentation/internal/signature_engine.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Named_function_parameters.h>

#include <cstddef>

namespace CGAL_ext {

/// \ingroup PkgPoissonSegmentationRef
/// Computes the Poisson shape signature of every face of `tm` (Pan, Chen and Liu 2009, Eq. 6):
/// the mesh is voxelized (in its principal frame, see `principal_frame`), `Delta U = -1` is
/// solved on the inside voxels with `U = 0` outside, and the signature of a face is the mean
/// over its vertices of the maximum of U around the vertex (see `interpolated_signature`).
/// Values are in squared mesh units (U of the continuous equation, grid values times h^2), so
/// scaling the mesh by s scales them by s^2.
/// Faces with no inside voxel in reach (parts thinner than a voxel) get 0.
///
/// \tparam TriangleMesh a model of `FaceListGraph` (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`)
/// \tparam FaceSignatureMap a writable property map from faces to `double`
///
/// Those marked (experimental) are in `CGAL_ext::parameters::experimental`: research switches,
/// each default the method's measured choice (`doc/library.md`).
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{voxel_resolution}
///     \cgalParamDescription{voxels along the longest side of the bounding box (2 of margin on each end)}
///     \cgalParamType{int, at least 8}
///     \cgalParamDefault{64}
///   \cgalParamNEnd
///   \cgalParamNBegin{voxelizer}
///     \cgalParamDescription{(experimental) the inside test: ray parity through an AABB tree, the paper's Z-buffer, or `Side_of_triangle_mesh`}
///     \cgalParamType{`CGAL_ext::Voxelizer`}
///     \cgalParamDefault{`Voxelizer::AABB_RAY_PARITY`}
///   \cgalParamNEnd
///   \cgalParamNBegin{poisson_solver}
///     \cgalParamDescription{(experimental) multigrid-preconditioned CG, plain CG, or the paper's sparse Cholesky}
///     \cgalParamType{`CGAL_ext::Poisson_solver`}
///     \cgalParamDefault{`Poisson_solver::MULTIGRID`}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver_tolerance}
///     \cgalParamDescription{(experimental) relative residual ||b - A u|| / ||b|| the iterative solvers reach}
///     \cgalParamType{double in (0, 1)}
///     \cgalParamDefault{1e-6}
///   \cgalParamNEnd
///   \cgalParamNBegin{signature_ring}
///     \cgalParamDescription{(experimental) k of the k-ring voxel maximum of Eq. 6}
///     \cgalParamType{int, at least 0}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{principal_frame}
///     \cgalParamDescription{(experimental) lay the grid in the shape's principal frame (area-weighted principal axes of the surface about its centroid, signs by the third moment), so that a turned or moved mesh gets the same grid; `false`: along the mesh's own axes}
///     \cgalParamType{bool}
///     \cgalParamDefault{true; false with `decomposition_strategy(PAPER)`, as the paper voxelizes the bounding box}
///   \cgalParamNEnd
///   \cgalParamNBegin{interpolated_signature}
///     \cgalParamDescription{(experimental) a vertex's signature is the maximum of U interpolated trilinearly at (2k+2)^3 samples one voxel apart around it, reaching k + 1/2 voxels, so that it moves continuously with the vertex; `false`: the maximum over the (2k+1)^3 voxels around the vertex's voxel (Eq. 6), which jumps when a vertex crosses a voxel boundary}
///     \cgalParamType{bool}
///     \cgalParamDefault{true; false with `decomposition_strategy(PAPER)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{surface_boundary}
///     \cgalParamDescription{(experimental) `U = 0` on the surface, where it crosses the axis between an inside voxel's centre and an outside neighbour's (Gibou et al. 2002's symmetric discretization), rather than at the outside centres (the paper's): U is far nearer the exact solution and moves smoothly with the surface, so the signature moves 2-8x less under noise of a tenth of a voxel}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_voxels}
///     \cgalParamDescription{(experimental) grids with more voxels are refused up front}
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
///   \cgalParamNBegin{threads}
///     \cgalParamDescription{threads of the voxelization (by grid columns) and of the signature (by vertices), started with `std::thread`; every count gives the same result}
///     \cgalParamType{int, at least 0}
///     \cgalParamDefault{0: every core (`std::thread::hardware_concurrency()`)}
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
  const internal::Poisson_signature_result r = internal::compute_poisson_signature(tm, np, internal::read_signature_settings(np));
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const double unit = r.to_mesh_units();
  for(auto f : faces(tm)) put(signature, f, unit * r.face_signature[static_cast<std::size_t>(get(fim, f))]);
  internal::store_if_requested(get_parameter(np, internal_np::statistics), r.statistics);
}

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SHAPE_SIGNATURE_H
