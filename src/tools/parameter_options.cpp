// SPDX-License-Identifier: GPL-3.0-or-later

#include "parameter_options.h"

#include <cmath>
#include <sstream>
#include <type_traits>

namespace tools {
namespace {

// A number as the help and the messages write it: 0.2, 1e+06.
std::string number_text(double v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

using P = Parameter_option;
using V = Parameter_values;

// One row; the range and the choices are set by the caller.
P row(const char* parameter, const char* flag, const char* value_name, std::string help, P::Field field,
      const char* group, unsigned front_ends = TOOL | PYTHON | BENCHMARK)
{
  P r;
  r.parameter = parameter;
  r.flag = flag;
  r.value_name = value_name;
  r.help = std::move(help);
  r.field = field;
  r.group = group;
  r.front_ends = front_ends;
  return r;
}

P ranged(P r, double lo, double hi, bool open_lo = false, bool open_hi = false)
{
  r.lo = lo;
  r.hi = hi;
  r.open_lo = open_lo;
  r.open_hi = open_hi;
  return r;
}

P choice(P r, std::vector<std::string> spellings)
{
  r.choices = std::move(spellings);
  return r;
}

P switch_to(P r, int value)
{
  r.switch_value = value;
  return r;
}

std::vector<Parameter_option> make_table()
{
  namespace D = CGAL_ext::defaults;
  const std::string d = " (default ";
  std::vector<P> t;
  // segmentation
  t.push_back(choice(row("decomposition_strategy", "--strategy", "all-branches|paper",
                         "test every branch (default) or stop at the first failed test\n(the paper's Table 1)",
                         &V::decomposition_strategy, "segmentation", TOOL | PYTHON),
                     {"paper", "all-branches"}));
  t.push_back(ranged(row("exit_threshold", "--exit-threshold", "T",
                         "w_diff needed to cut a part" + d + number_text(D::exit_threshold) + "; " +
                             number_text(D::paper_exit_threshold) + " with --strategy paper)",
                         &V::exit_threshold, "segmentation"),
                     0, 1));
  t.push_back(ranged(row("max_depth", "--depth", "N",
                         "levels of parts: 1 cuts the limbs off the body (the paper), 2 also\ncuts each part again, ..." +
                             d + std::to_string(D::max_depth) + "; 1 with --strategy paper)",
                         &V::max_depth, "segmentation"),
                     1, 64));
  t.push_back(ranged(row("consensus_grids", "--grids", "N",
                         "segment on N grids around --resolution (steps of 1/16 of it) and keep\nthe labels that agree "
                         "best with the others" + d + std::to_string(D::consensus_grids) +
                             "; 1 with\n--strategy paper; 1: one grid, about 3x faster, less steady)",
                         &V::consensus_grids, "segmentation"),
                     1, 15));
  t.push_back(ranged(row("coarse_faces", "--coarse-faces", "N",
                         "a mesh of more than 2N faces is decomposed on a copy simplified to\nabout N faces, its "
                         "boundaries refined on the mesh itself" + d + std::to_string(D::coarse_faces) +
                             ";\n0: decompose every mesh as it is)",
                         &V::coarse_faces, "segmentation"),
                     0, 1e9));
  t.push_back(switch_to(row("refine_boundaries", "--no-refine", "", "skip the graph-cut boundary refinement",
                            &V::refine_boundaries, "segmentation"),
                        0));
  t.push_back(choice(row("segmentation_method", "", "", "the paper's recursive decomposition or Gorelick's baseline",
                         &V::segmentation_method, "segmentation", PYTHON),
                     {"recursive-poisson", "gorelick"}));
  // signature
  t.push_back(ranged(row("voxel_resolution", "--resolution", "N",
                         "voxels along the longest side of the bounding box" + d + std::to_string(D::voxel_resolution) +
                             ")",
                         &V::voxel_resolution, "signature"),
                     8, 2048));
  // input
  t.push_back(switch_to(row("close_holes", "--refuse-open", "",
                            "refuse an open mesh (by default each hole is closed by a fan of\ntriangles from its "
                            "centre, for the inside test only)",
                            &V::close_holes, "input"),
                        0));
  P memory = ranged(row("memory_limit", "--memory-limit", "GB",
                        "refuse a mesh or a grid that would need more (default 3/4 of the RAM)", &V::memory_limit,
                        "input"),
                    0, 1e9, true, true);
  memory.flag_unit = 1e9;
  t.push_back(memory);
  t.push_back(ranged(row("threads", "--threads", "N",
                         "threads of the voxelization and the signature, 0: every core (default 0;\nin batch mode "
                         "the cores divided by --jobs); any N gives the same labels",
                         &V::threads, "input"),
                     0, 1024));
  // experimental
  t.push_back(ranged(row("part_exit_threshold", "--part-exit-threshold", "T",
                         "w_diff needed to cut a part at levels 2 and deeper" + d +
                             number_text(D::part_exit_threshold) + ")",
                         &V::part_exit_threshold, "experimental"),
                     0, 1));
  t.push_back(ranged(row("core_region_slack", "--core-region-slack", "S",
                         "distances are measured from every face within 1 + S of the core\nface's distance to the "
                         "deepest voxel" + d + number_text(D::core_region_slack) + "; 0: the core face alone)",
                         &V::core_region_slack, "experimental"),
                     0, 10));
  t.push_back(ranged(row("cut_window", "--cut-window", "W",
                         "move each cut to the shortest contour around the far face within W\nof the peak face's "
                         "distance to it" + d + number_text(D::cut_window) + "; 0: the peak face's)",
                         &V::cut_window, "experimental"),
                     0, 0.9));
  t.push_back(ranged(row("concave_cut_share", "--concave-share", "S",
                         "keep a cut only if S of its refined boundary lies on concave creases\n(edges folded inwards "
                         "by more than " + number_text(D::concave_crease_degrees) +
                             " degrees) or the surface\nturns inwards across it by " +
                             number_text(D::concave_turning_degrees) + " degrees" + d +
                             number_text(D::concave_cut_share) + "; 0: no test)",
                         &V::concave_cut_share, "experimental"),
                     0, 1));
  t.push_back(ranged(row("min_part_size", "--min-part-size", "F",
                         "merge parts under this fraction of the faces" + d + number_text(D::min_part_size) + ")",
                         &V::min_part_size, "experimental"),
                     0, 1, false, true));
  t.push_back(ranged(row("refinement_band", "--band", "B",
                         "refinement band half-width, times sqrt(part area)" + d + number_text(D::refinement_band) + ")",
                         &V::refinement_band, "experimental"),
                     0, 1e6, true, true));
  t.push_back(choice(row("voxelizer", "--voxelizer", "aabb|zbuffer|side-of-mesh",
                         "inside test (default aabb: ray parity, AABB tree)", &V::voxelizer, "experimental"),
                     {"aabb", "zbuffer", "side-of-mesh"}));
  t.push_back(choice(row("poisson_solver", "--solver", "multigrid|cg|cholesky",
                         "Poisson solver (default multigrid: MG-preconditioned CG)", &V::poisson_solver, "experimental"),
                     {"multigrid", "cg", "cholesky"}));
  t.push_back(ranged(row("solver_tolerance", "--tolerance", "T",
                         "relative residual of the iterative solvers" + d + number_text(D::solver_tolerance) + ")",
                         &V::solver_tolerance, "experimental"),
                     0, 1, true, true));
  t.push_back(ranged(row("signature_ring", "--ring", "K",
                         "k of the k-ring voxel maximum" + d + std::to_string(D::signature_ring) + ")",
                         &V::signature_ring, "experimental"),
                     0, 16));
  t.push_back(switch_to(row("principal_frame", "--mesh-axes", "",
                            "lay the grid along the mesh's own axes (default: the shape's principal\nframe, so that a "
                            "turned mesh gets the same parts; the paper's strategy\nalways uses the mesh's axes)",
                            &V::principal_frame, "experimental"),
                        0));
  t.push_back(switch_to(row("interpolated_signature", "--voxel-maximum", "",
                            "the paper's signature, the maximum over the k-ring of voxels (default:\nthe maximum of U "
                            "interpolated around the vertex, which moves smoothly\nwith it; the paper's strategy "
                            "always uses the paper's)",
                            &V::interpolated_signature, "experimental"),
                        0));
  t.push_back(switch_to(row("surface_boundary", "--surface-boundary", "",
                            "U = 0 on the surface between the voxel centres (default: at the outside\nvoxels' "
                            "centres, the paper's): a more exact potential, which moves\nsmoothly with the surface",
                            &V::surface_boundary, "experimental"),
                        1));
  // The benchmark's research switches.
  t.push_back(ranged(row("max_part_fraction", "--max-part-fraction", "F",
                         "no part of more than F of the component's faces" + d + number_text(D::max_part_fraction) + ")",
                         &V::max_part_fraction, "experimental", BENCHMARK),
                     0, 1, true, false));
  t.push_back(switch_to(row("refinement_edge_length_weighting", "--edge-length-weighting", "",
                            "weigh the refinement's costs by the shared edge's length", &V::refinement_edge_length_weighting,
                            "experimental", BENCHMARK),
                        1));
  t.push_back(switch_to(row("peak_face_rule", "--last-high-peak", "",
                            "the peak face is the last face above Otsu's threshold (default: the N1-th)",
                            &V::peak_face_rule, "experimental", BENCHMARK),
                        static_cast<int>(CGAL_ext::Peak_face_rule::LAST_HIGH)));
  t.push_back(choice(row("core_face_selection", "--core", "max-signature|deepest-voxel",
                         "the core face (default: the strategy's)", &V::core_face_selection, "experimental", BENCHMARK),
                     {"max-signature", "deepest-voxel"}));
  t.push_back(ranged(row("stump_boundary_ratio", "--stump-ratio", "R",
                         "boundary ratio that makes a branch a part's stump" + d +
                             number_text(D::stump_boundary_ratio) + ")",
                         &V::stump_boundary_ratio, "experimental", BENCHMARK),
                     0, 1e6));
  for(P& r : t)
    for(const char* name : {"voxel_resolution", "voxelizer", "poisson_solver", "solver_tolerance", "signature_ring",
                            "principal_frame", "interpolated_signature", "surface_boundary", "close_holes",
                            "memory_limit", "threads", "decomposition_strategy"})
      if(r.parameter == name) r.signature = true;
  return t;
}

} // namespace

const std::vector<Parameter_option>& parameter_options()
{
  static const std::vector<Parameter_option> table = make_table();
  return table;
}

const Parameter_option* find_parameter_option(const std::string& parameter)
{
  for(const Parameter_option& r : parameter_options())
    if(r.parameter == parameter) return &r;
  return nullptr;
}

std::string spellings(const Parameter_option& row, bool quote)
{
  std::string s;
  for(std::size_t i = 0; i < row.choices.size(); ++i) {
    if(quote) s += (i == 0 ? "'" : ", '") + row.choices[i] + "'";
    else s += (i == 0 ? "" : i + 1 == row.choices.size() ? " or " : ", ") + row.choices[i];
  }
  return s;
}

std::string spelling(const std::string& parameter, int value)
{
  const Parameter_option* row = find_parameter_option(parameter);
  if(row == nullptr || value < 0 || static_cast<std::size_t>(value) >= row->choices.size()) return std::string();
  return row->choices[static_cast<std::size_t>(value)];
}

int choice_value(const Parameter_option& row, const std::string& name)
{
  std::string hyphenated = name;
  for(char& c : hyphenated)
    if(c == '_') c = '-';
  for(std::size_t i = 0; i < row.choices.size(); ++i)
    if(row.choices[i] == hyphenated) return static_cast<int>(i);
  return -1;
}

double number_from_text(const std::string& text, bool whole, double lo, double hi, bool open_lo, bool open_hi,
                        const std::string& name)
{
  std::size_t used = 0;
  double v = 0;
  try {
    v = whole ? static_cast<double>(std::stoi(text, &used)) : std::stod(text, &used);
  } catch(...) {
    used = 0;
  }
  const bool in_range = (open_lo ? v > lo : v >= lo) && (open_hi ? v < hi : v <= hi);
  if(text.empty() || used != text.size() || !std::isfinite(v) || !in_range)
    throw Option_error(name + (whole ? " takes a whole number from " + number_text(lo) + " to " + number_text(hi)
                                     : " takes a number in " + std::string(open_lo ? "(" : "[") + number_text(lo) +
                                           ", " + number_text(hi) + (open_hi ? ")" : "]")) +
                       ", got '" + text + "'");
  return v;
}

void set_from_text(Parameter_values& values, const Parameter_option& row, const std::string& text,
                   const std::string& name)
{
  std::visit(
      [&](auto field) {
        using T = typename std::decay_t<decltype(values.*field)>::value_type;
        if(row.value_name.empty()) { // a switch
          values.*field = static_cast<T>(row.switch_value);
          return;
        }
        if constexpr(std::is_enum_v<T>) {
          const int c = choice_value(row, text);
          if(c < 0) throw Option_error(name + " takes " + spellings(row) + ", got '" + text + "'");
          values.*field = static_cast<T>(c);
        } else if constexpr(std::is_same_v<T, bool>) {
          throw Option_error(name + " takes no value");
        } else {
          constexpr bool whole = std::is_integral_v<T>;
          const double v = number_from_text(text, whole, row.lo, row.hi, row.open_lo, row.open_hi, name);
          values.*field = static_cast<T>(whole ? v : v * row.flag_unit);
        }
      },
      row.field);
}

std::string message_with_flag(const std::exception& e)
{
  const auto* invalid = dynamic_cast<const CGAL_ext::Invalid_input_error*>(&e);
  if(invalid == nullptr) return e.what();
  const Parameter_option* row = find_parameter_option(invalid->parameter());
  if(row == nullptr || row->flag.empty()) return e.what();
  return std::string(e.what()) + " [option " + row->flag + "]";
}

} // namespace tools
