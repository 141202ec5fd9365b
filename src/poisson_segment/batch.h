// SPDX-License-Identifier: GPL-3.0-or-later
// poisson_segment's batch mode: many meshes on a pool of threads, a summary line per mesh.

#ifndef CGAL_EXT_POISSON_SEGMENT_BATCH_H
#define CGAL_EXT_POISSON_SEGMENT_BATCH_H

#include "options.h"

namespace poisson_segment {

/// Segments every mesh of `o.inputs` (files, and the mesh files of folders) into
/// `o.output_dir` on `o.jobs` threads, a bad mesh reported and skipped; writes the summary.
/// Returns the exit status: 1 when any mesh failed.
int run_batch(const Options& o);

} // namespace poisson_segment

#endif // CGAL_EXT_POISSON_SEGMENT_BATCH_H
