// SPDX-License-Identifier: GPL-3.0-or-later
// The method users compare against: CGAL's Shape Diameter Function segmentation
// (segmentation_via_sdf_values at CGAL's defaults), run in its two stages so that each is timed.

#ifndef CGAL_EXT_TOOLS_SDF_SEGMENTATION_H
#define CGAL_EXT_TOOLS_SDF_SEGMENTATION_H

#include <tools/input_mesh.h>

#include <cstddef>
#include <vector>

namespace tools {

struct Sdf_segmentation
{
  std::vector<std::size_t> labels; ///< per face of the mesh
  std::size_t parts = 0;
  double seconds_sdf_values = 0, seconds_segmentation = 0;
};

/// CGAL's SDF segmentation of `mesh` at CGAL's defaults, with `number_of_clusters` soft
/// clusters (CGAL's default 5; the benchmark's segment count for its "sdf-k" method).
Sdf_segmentation sdf_segmentation(Mesh& mesh, std::size_t number_of_clusters = 5);

} // namespace tools

#endif // CGAL_EXT_TOOLS_SDF_SEGMENTATION_H
