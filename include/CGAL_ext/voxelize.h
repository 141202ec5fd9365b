// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1 (paper 4.2): the voxel grid of a mesh with the voxels inside it marked. An entry point
// like poisson_shape_signature.h and poisson_segmentation.h: the three are the only public
// headers over the engine in Poisson_segmentation/internal/.

#ifndef CGAL_EXT_VOXELIZE_H
#define CGAL_EXT_VOXELIZE_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/internal/voxelizers.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <CGAL/Named_function_parameters.h>

namespace CGAL_ext {

/// The oracle: `CGAL::Side_of_triangle_mesh` queried at every voxel centre inside the mesh's
/// bounding box. Honours the named parameters `vertex_point_map` and `geom_traits`.
/// Throws `Invalid_input_error` when `tm` is not a triangle mesh.
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
void voxelize_by_side_of_triangle_mesh(const TriangleMesh& tm, Voxel_grid& grid,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::voxelize_by_side_of_triangle_mesh(tm, internal::read_mesh_geometry(tm, np), grid, np);
}

/// \ingroup PkgPoissonSegmentationRef
/// Stage 1: the voxel grid of `tm` with its inside voxels marked, along the mesh's own axes
/// (`poisson_shape_signature()` and `poisson_segmentation()` lay theirs in the shape's principal
/// frame unless `principal_frame(false)`).
///
/// Those marked (experimental) are in `CGAL_ext::parameters::experimental`: research switches,
/// each default the method's measured choice (`doc/library.md`).
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{voxel_resolution}
///     \cgalParamDescription{voxels along the longest side of the bounding box, two of margin on each end}
///     \cgalParamType{int}
///     \cgalParamDefault{`CGAL_ext::defaults::voxel_resolution` (64)}
///   \cgalParamNEnd
///   \cgalParamNBegin{voxelizer}
///     \cgalParamDescription{(experimental) the inside test}
///     \cgalParamType{`CGAL_ext::Voxelizer`}
///     \cgalParamDefault{`Voxelizer::AABB_RAY_PARITY`}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_voxels}
///     \cgalParamDescription{(experimental) grids with more voxels are refused with `Invalid_input_error`}
///     \cgalParamType{double}
///     \cgalParamDefault{1.2e9}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map, geom_traits, vertex_index_map, face_index_map}
///     \cgalParamDescription{as in CGAL}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// Throws `Invalid_input_error` for an empty mesh, non-finite coordinates or a grid too large.
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
Voxel_grid voxelize(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Signature_settings s = internal::read_signature_settings(np);
  const internal::Mesh_geometry geometry = internal::read_mesh_geometry(tm, np);
  Voxel_grid grid(geometry.lo, geometry.hi, s.resolution, s.max_voxels);
  internal::voxelize_with(s.voxelizer, tm, geometry, grid, np);
  return grid;
}

} // namespace CGAL_ext

#endif // CGAL_EXT_VOXELIZE_H
