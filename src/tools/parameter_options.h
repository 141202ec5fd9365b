// SPDX-License-Identifier: GPL-3.0-or-later
// The library's named parameters as the front ends set them, in one table: for each, the
// named parameter (also the Python keyword), the command-line flag, the help line, the valid
// range and the enum spellings (one spelling each). The values a user set, unset meaning the
// library's default, and the chain of named parameters built from them for every front end.

#ifndef CGAL_EXT_TOOLS_PARAMETER_OPTIONS_H
#define CGAL_EXT_TOOLS_PARAMETER_OPTIONS_H

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace tools {

/// What a user set of the library's parameters; unset: the library's default (the strategy's
/// where it depends on it), so that no front end resolves a default.
struct Parameter_values
{
  std::optional<int> voxel_resolution, signature_ring, threads, max_depth, consensus_grids, coarse_faces;
  std::optional<double> solver_tolerance, memory_limit, exit_threshold, part_exit_threshold, core_region_slack,
      cut_window, concave_cut_share, min_part_size, refinement_band, max_part_fraction, stump_boundary_ratio;
  std::optional<bool> principal_frame, interpolated_signature, surface_boundary, close_holes, refine_boundaries,
      refinement_edge_length_weighting;
  std::optional<CGAL_ext::Voxelizer> voxelizer;
  std::optional<CGAL_ext::Poisson_solver> poisson_solver;
  std::optional<CGAL_ext::Segmentation_method> segmentation_method;
  std::optional<CGAL_ext::Decomposition_strategy> decomposition_strategy;
  std::optional<CGAL_ext::Core_face_selection> core_face_selection;
  std::optional<CGAL_ext::Peak_face_rule> peak_face_rule;
};

/// The front ends that offer a parameter.
enum Front_end : unsigned { TOOL = 1, PYTHON = 2, BENCHMARK = 4 };

/// One parameter of the table.
struct Parameter_option
{
  using Field = std::variant<std::optional<int> Parameter_values::*, std::optional<double> Parameter_values::*,
                             std::optional<bool> Parameter_values::*,
                             std::optional<CGAL_ext::Voxelizer> Parameter_values::*,
                             std::optional<CGAL_ext::Poisson_solver> Parameter_values::*,
                             std::optional<CGAL_ext::Segmentation_method> Parameter_values::*,
                             std::optional<CGAL_ext::Decomposition_strategy> Parameter_values::*,
                             std::optional<CGAL_ext::Core_face_selection> Parameter_values::*,
                             std::optional<CGAL_ext::Peak_face_rule> Parameter_values::*>;

  std::string parameter;  ///< the named parameter, and the Python keyword
  std::string flag;       ///< the command-line option; empty where the tool has its own
  std::string value_name; ///< of the flag's value in the help; empty for a switch
  std::string help;       ///< one line, with the default
  Field field;
  unsigned front_ends = TOOL | PYTHON | BENCHMARK;
  bool signature = false; ///< read by the signature too (Python's signature() takes it)
  double lo = 0, hi = 0;               ///< the valid range of a number
  bool open_lo = false, open_hi = false; ///< whether lo, hi themselves are refused
  double flag_unit = 1;                ///< the flag's value times this is the parameter's
  std::vector<std::string> choices;    ///< an enum's spellings, by its values 0, 1, ...
  int switch_value = 1;                ///< what a switch (`--mesh-axes`) sets its parameter to
  std::string group;                   ///< of the tool's help: segmentation, signature, input, experimental
};

/// The table, in the order of the tool's help.
const std::vector<Parameter_option>& parameter_options();

/// The row of the named parameter `parameter`, null for none.
const Parameter_option* find_parameter_option(const std::string& parameter);

/// A value the table refuses: out of range, not a number, not one of the spellings. The
/// message names the flag (or, from the Python module, the keyword).
struct Option_error : std::invalid_argument
{
  using std::invalid_argument::invalid_argument;
};

/// The number `text` (with `whole`, a whole number) within lo..hi, `open_lo` and `open_hi`
/// refusing the ends themselves. Throws `Option_error` naming `name`.
double number_from_text(const std::string& text, bool whole, double lo, double hi, bool open_lo, bool open_hi,
                        const std::string& name);

/// Sets `row`'s parameter from the text of its flag's value (`name` is the flag in messages);
/// a switch takes an empty text. Throws `Option_error`.
void set_from_text(Parameter_values& values, const Parameter_option& row, const std::string& text,
                   const std::string& name);

/// "a, b or c" (with `quote`: "'a', 'b', 'c'"), the spellings of an enum row.
std::string spellings(const Parameter_option& row, bool quote = false);

/// The spelling of `value` of an enum parameter, e.g. spelling("voxelizer", 0) == "aabb".
std::string spelling(const std::string& parameter, int value);

/// The value of `row`'s enum spelled `name` ('_' read as '-'), -1 for none.
int choice_value(const Parameter_option& row, const std::string& name);

/// The library's named parameters for `v`, every parameter of the table (unset ones empty).
inline auto named_parameters(const Parameter_values& v)
{
  namespace P = CGAL_ext::parameters;
  namespace X = CGAL_ext::parameters::experimental;
  return P::voxel_resolution(v.voxel_resolution) | X::voxelizer(v.voxelizer) | X::poisson_solver(v.poisson_solver) |
         X::solver_tolerance(v.solver_tolerance) | X::signature_ring(v.signature_ring) |
         X::principal_frame(v.principal_frame) | X::interpolated_signature(v.interpolated_signature) |
         X::surface_boundary(v.surface_boundary) | P::close_holes(v.close_holes) | P::memory_limit(v.memory_limit) |
         P::threads(v.threads) | P::segmentation_method(v.segmentation_method) |
         P::decomposition_strategy(v.decomposition_strategy) | P::exit_threshold(v.exit_threshold) |
         P::max_depth(v.max_depth) | P::consensus_grids(v.consensus_grids) |
         X::part_exit_threshold(v.part_exit_threshold) | X::core_region_slack(v.core_region_slack) |
         X::cut_window(v.cut_window) | X::concave_cut_share(v.concave_cut_share) | X::min_part_size(v.min_part_size) |
         P::refine_boundaries(v.refine_boundaries) | X::refinement_band(v.refinement_band) |
         X::max_part_fraction(v.max_part_fraction) | X::stump_boundary_ratio(v.stump_boundary_ratio) |
         X::refinement_edge_length_weighting(v.refinement_edge_length_weighting) |
         X::core_face_selection(v.core_face_selection) | X::peak_face_rule(v.peak_face_rule) |
         X::coarse_faces(v.coarse_faces);
}

/// The library's error `e` with the option that changes the outcome, where the library names a
/// named parameter (`Invalid_input_error::parameter()`): " [option --resolution]".
std::string message_with_flag(const std::exception& e);

} // namespace tools

#endif // CGAL_EXT_TOOLS_PARAMETER_OPTIONS_H
