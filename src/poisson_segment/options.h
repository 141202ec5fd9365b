// SPDX-License-Identifier: GPL-3.0-or-later
// poisson_segment's command line: the options with the library's defaults, their parsing, and
// the flag that sets each of the library's named parameters.

#ifndef CGAL_EXT_POISSON_SEGMENT_OPTIONS_H
#define CGAL_EXT_POISSON_SEGMENT_OPTIONS_H

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <optional>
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
  int resolution = CGAL_ext::defaults::voxel_resolution;
  CGAL_ext::Voxelizer voxelizer = CGAL_ext::defaults::voxelizer;
  std::string voxelizer_name = "aabb";
  CGAL_ext::Poisson_solver solver = CGAL_ext::defaults::poisson_solver;
  std::string solver_name = "multigrid";
  double tolerance = CGAL_ext::defaults::solver_tolerance;
  int ring = CGAL_ext::defaults::signature_ring;
  bool mesh_axes = false;     // the grid along the mesh's axes (the strategy's default otherwise)
  bool voxel_maximum = false; // the paper's k-ring voxel maximum (likewise)
  bool surface_boundary = false; // U = 0 on the surface between the voxel centres
  std::string signature_file, ply_file, seg_file;
  bool json = false;
  bool signature_only = false;
  std::string method = "poisson";
  CGAL_ext::Decomposition_strategy strategy = CGAL_ext::defaults::decomposition_strategy;
  std::string strategy_name = "all-branches";
  // Unset: the library's default (for these, the strategy's).
  std::optional<double> exit_threshold;
  std::optional<int> depth, grids;
  double part_exit_threshold = CGAL_ext::defaults::part_exit_threshold;
  double core_region_slack = CGAL_ext::defaults::core_region_slack;
  double cut_window = CGAL_ext::defaults::cut_window;
  double concave_share = CGAL_ext::defaults::concave_cut_share;
  std::string hierarchy_file;
  std::string obj_file;  // a group per part
  std::string parts_dir; // each part as its own mesh
  double min_part_size = CGAL_ext::defaults::min_part_size;
  double band = CGAL_ext::defaults::refinement_band;
  bool refine = CGAL_ext::defaults::refine_boundaries;
  bool refuse_open = false;
  double memory_limit = CGAL_ext::defaults::memory_limit();
  bool check = false;
  bool verbose = false;
  // Batch mode: several inputs or a folder, with --output-dir.
  std::vector<std::string> inputs;
  bool batch = false;
  std::string output_dir, summary_file;
  std::set<std::string> formats = {"seg"};
  int jobs = 1;
  int threads = -1; // -1: the default (every core; in batch mode the cores shared by the jobs)
  double timeout = 0; // seconds per mesh, 0: none
  bool resume = false;
};

/// Parses the command line; throws `Usage_error`. `--help` prints the usage and exits.
Options parse(int argc, char** argv);

/// A flag that only turns a default off (or on): set to its value when given, else unset, so
/// that the library applies the strategy's default.
inline std::optional<bool> flag_if(bool given, bool value)
{
  return given ? std::optional<bool>(value) : std::nullopt;
}

/// An error's message, with the flag that changes the outcome where the library names a
/// named parameter (`Invalid_input_error::parameter()`).
std::string message_with_flag(const std::exception& e);

} // namespace poisson_segment

#endif // CGAL_EXT_POISSON_SEGMENT_OPTIONS_H
