// SPDX-License-Identifier: GPL-3.0-or-later
// poisson_segment's command line: the tool's own options and the library's parameters (the
// tools library's table), parsed on CLI11.

#ifndef CGAL_EXT_POISSON_SEGMENT_OPTIONS_H
#define CGAL_EXT_POISSON_SEGMENT_OPTIONS_H

#include <tools/parameter_options.h>

#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace poisson_segment {

/// A command line the tool cannot run: exit status 2.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The command line, parsed.
struct Options
{
  std::string mesh;
  tools::Parameter_values parameters; ///< what the user set of the library's; unset: its default
  std::string signature_file, ply_file, seg_file;
  bool json = false;
  bool signature_only = false;
  std::string method = "poisson";
  std::string hierarchy_file;
  std::string obj_file;  // a group per part
  std::string parts_dir; // each part as its own mesh
  bool check = false;
  bool verbose = false;
  // Batch mode: several inputs or a folder, with --output-dir.
  std::vector<std::string> inputs;
  bool batch = false;
  std::string output_dir, summary_file;
  std::set<std::string> formats = {"seg"};
  int jobs = 1;
  double timeout = 0; // seconds per mesh, 0: none
  bool resume = false;

  /// The memory limit in force, in bytes: the reader is bounded by it too.
  double memory_limit() const { return parameters.memory_limit.value_or(CGAL_ext::defaults::memory_limit()); }
};

/// Parses the command line; throws `Usage_error`. `--help` prints the usage and exits.
Options parse(int argc, char** argv);


} // namespace poisson_segment

#endif // CGAL_EXT_POISSON_SEGMENT_OPTIONS_H
