// SPDX-License-Identifier: GPL-3.0-or-later
// What poisson_segment says of one mesh: the --json object, the one-line summary, and the notes
// and warnings on stderr.

#ifndef CGAL_EXT_POISSON_SEGMENT_REPORT_H
#define CGAL_EXT_POISSON_SEGMENT_REPORT_H

#include "options.h"
#include "segment_mesh.h"

#include <tools/json_writer.h>

#include <ostream>
#include <string>

namespace poisson_segment {

/// The mesh's name in messages: its path, or the generated shape's.
std::string mesh_name(const Options& o);

/// The JSON object of one mesh (the --json line, and in batch mode the summary line).
tools::Json_object json_report(const Options& o, const Mesh_result& r);

/// The one-line summary printed without --json.
std::string text_report(const Options& o, const Mesh_result& r);

/// One line per repair made and per doubtful property of the input, on `out` (stderr).
void print_notes(const Options& o, const Mesh_result& r, std::ostream& out);

} // namespace poisson_segment

#endif // CGAL_EXT_POISSON_SEGMENT_REPORT_H
