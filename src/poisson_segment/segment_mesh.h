// SPDX-License-Identifier: GPL-3.0-or-later
// One mesh through poisson_segment: read, one library call (or CGAL's SDF), write.

#ifndef CGAL_EXT_POISSON_SEGMENT_SEGMENT_MESH_H
#define CGAL_EXT_POISSON_SEGMENT_SEGMENT_MESH_H

#include "options.h"

#include <tools/input_mesh.h>

#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <cstddef>
#include <string>
#include <vector>

namespace poisson_segment {

/// What one mesh gave, for the reports.
struct Mesh_result
{
  std::size_t faces = 0, triangles = 0, vertices = 0; ///< of the input and of its triangulation
  tools::Input_repairs repairs;
  std::size_t parts = 0;
  CGAL_ext::Poisson_segmentation_statistics statistics;
  std::vector<CGAL_ext::Segmented_part> hierarchy; ///< one per label (empty with --method sdf)
  double max_signature = 0;
  std::size_t self_intersections = 0; ///< with --check
  double peak_memory_mb = 0; ///< the process's peak resident memory at the end
  double seconds_read = 0, seconds_write = 0, seconds_total = 0;
  double seconds_sdf_values = 0, seconds_sdf_segmentation = 0; ///< with --method sdf
};

/// Segments `o.mesh` (the generated shape when empty) and writes the files `o` asks for, all
/// or none; throws with the reason (`CGAL_ext::Invalid_input_error` from the library).
Mesh_result segment_mesh(const Options& o);

} // namespace poisson_segment

#endif // CGAL_EXT_POISSON_SEGMENT_SEGMENT_MESH_H
