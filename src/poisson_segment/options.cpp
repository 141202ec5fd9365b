// SPDX-License-Identifier: GPL-3.0-or-later

#include "options.h"

#include <cstdlib>
#include <iostream>
#include <map>
#include <sstream>
#include <type_traits>
#include <utility>
#include <vector>

namespace poisson_segment {
namespace {

// The help text, its defaults read from the library's.
std::string usage_text()
{
  namespace D = CGAL_ext::defaults;
  std::ostringstream text;
  text <<
    "usage: poisson_segment [options] [MESH]\n"
    "       poisson_segment [options] --output-dir DIR MESH|FOLDER...\n"
    "\n"
    "Segments MESH (OFF, OBJ, PLY or STL, each also gzip-compressed as .gz; non-triangle faces\n"
    "are triangulated, outputs stay per input face) into parts by the Poisson equation (Pan, Chen\n"
    "and Liu 2009). Without MESH, a generated torso with five limbs is used.\n"
    "\n"
    "segmentation:\n"
    "  --method poisson|gorelick|sdf  the paper's recursive decomposition (default), Gorelick's 60%\n"
    "                        baseline, or CGAL's segmentation_via_sdf_values at CGAL's defaults\n"
    "  --strategy all-branches|paper  test every branch (default) or stop at the first failed test\n"
    "  --exit-threshold T    w_diff needed to cut a part (default " << D::exit_threshold << "; " << D::paper_exit_threshold << " with --strategy paper)\n"
    "  --depth N             levels of parts: 1 cuts the limbs off the body (the paper), 2 also\n"
    "                        cuts each part again, ... (default " << D::max_depth << "; 1 with --strategy paper)\n"
    "  --grids N             segment on N grids around --resolution (steps of 1/16 of it) and keep\n"
    "                        the labels that agree best with the others' (default " << D::consensus_grids << "; 1 with\n"
    "                        --strategy paper; 1: one grid, about 3x faster, less steady)\n"
    "  --hierarchy FILE      write the parts' hierarchy as JSON: per label its parent, level,\n"
    "                        w_diff, support (how many --grids make the part) and input faces\n"
    "  --no-refine           skip the graph-cut boundary refinement\n"
    "  --seg FILE            write one 0-based label per line, in the input's face order\n"
    "\n"
    "signature:\n"
    "  --resolution N        voxels along the longest side of the bounding box (default " << D::voxel_resolution << ")\n"
    "  --signature FILE      write one signature value per line, in the input's face order\n"
    "  --ply FILE            write the mesh with a colour per part (per signature with --signature-only),\n"
    "                        the label as the int face property part and the signature as the float\n"
    "                        face property quality (MeshLab's face quality)\n"
    "  --obj FILE            write the mesh as OBJ with a group per part (g part_L), faces in input order\n"
    "  --parts-dir DIR       write each part as its own mesh, DIR/part_L.off\n"
    "  --signature-only      compute the signature only, no segmentation\n"
    "\n"
    "experimental (research switches: each default is the method's measured choice, see\n"
    "doc/measurements.md; the library's CGAL_ext::parameters::experimental):\n"
    "  --part-exit-threshold T  w_diff needed to cut a part at levels 2 and deeper (default " << D::part_exit_threshold << ")\n"
    "  --core-region-slack S distances are measured from every face within 1 + S of the core\n"
    "                        face's distance to the deepest voxel (default " << D::core_region_slack << "; 0: the core face alone)\n"
    "  --cut-window W        move each cut to the shortest contour around the far face within W\n"
    "                        of the peak face's distance to it (default " << D::cut_window << "; 0: the peak face's)\n"
    "  --concave-share S     keep a cut only if S of its refined boundary lies on concave creases\n"
    "                        (edges folded inwards by more than " << D::concave_crease_degrees << " degrees) (default " << D::concave_cut_share << "; 0: no test)\n"
    "  --min-part-size F     merge parts under this fraction of the faces (default " << D::min_part_size << ")\n"
    "  --band B              refinement band half-width, times sqrt(part area) (default " << D::refinement_band << ")\n"
    "  --voxelizer aabb|zbuffer|side-of-mesh  inside test (default aabb: ray parity, AABB tree)\n"
    "  --solver multigrid|cg|cholesky  Poisson solver (default multigrid: MG-preconditioned CG)\n"
    "  --tolerance T         relative residual of the iterative solvers (default " << D::solver_tolerance << ")\n"
    "  --ring K              k of the k-ring voxel maximum (default " << D::signature_ring << ")\n"
    "  --mesh-axes           lay the grid along the mesh's own axes (default: the shape's principal\n"
    "                        frame, so that a turned mesh gets the same parts; the paper's strategy\n"
    "                        always uses the mesh's axes)\n"
    "  --voxel-maximum       the paper's signature, the maximum over the k-ring of voxels (default:\n"
    "                        the maximum of U interpolated around the vertex, which moves smoothly\n"
    "                        with it; the paper's strategy always uses the paper's)\n"
    "  --surface-boundary    U = 0 on the surface between the voxel centres (default: at the outside\n"
    "                        voxels' centres, the paper's): a more exact potential, which moves\n"
    "                        smoothly with the surface\n"
    "\n"
    "input:\n"
    "  --refuse-open         refuse an open mesh (by default each hole is closed by a fan of\n"
    "                        triangles from its centre, for the inside test only)\n"
    "  --memory-limit GB     refuse a grid whose solve would need more (default 3/4 of the RAM)\n"
    "  --threads N           threads of the voxelization and the signature, 0: every core (default 0;\n"
    "                        in batch mode the cores divided by --jobs); any N gives the same labels\n"
    "  --check               also count self-intersecting face pairs (PMP::self_intersections)\n"
    "  --json                print one JSON object with counts and stage times on stdout\n"
    "  --verbose             report each stage on stderr with its time and key numbers\n"
    "\n"
    "several meshes (batch mode):\n"
    "  poisson_segment [options] --output-dir DIR MESH|FOLDER...\n"
    "  --output-dir DIR      write DIR/<name>.seg (and the --formats asked for) per mesh\n"
    "  --formats LIST        comma-separated from seg, ply, signature (.sig), hierarchy\n"
    "                        (.hierarchy.json), obj, parts (<name>.parts/part_L.off) (default seg)\n"
    "  --jobs N              meshes segmented at once (default 1)\n"
    "  --timeout SECONDS     stop a mesh that takes longer (status \"timeout\", no outputs)\n"
    "  --summary FILE        one JSON object per mesh and line (default DIR/summary.jsonl), with\n"
    "                        \"status\": \"ok\", \"error\", \"crashed\" (and \"signal\"), \"timeout\" or\n"
    "                        \"interrupted\", and the reason; --json prints them too\n"
    "  --resume              skip the meshes that the summary says are \"ok\" and whose outputs\n"
    "                        are all there (after an interrupted or killed batch)\n"
    "  Each mesh runs in a process of its own: one that crashes or hangs is reported and the\n"
    "  batch goes on. Progress (mesh i of n, time left) goes to stderr. SIGINT or SIGTERM stops\n"
    "  the meshes in flight (no partial files), writes the summary and exits 128 + the signal.\n"
    "  --help                print this help\n"
    "\n"
    "exit status: 0 success, 1 unreadable or invalid mesh or output (in batch mode: any mesh\n"
    "failed), 2 usage error, 128 + N stopped by signal N (batch mode)\n";
  return text.str();
}


// A whole number in [lo, hi] or a real number in (lo, hi), the whole of `value`.
template <typename Number>
Number parse_number(const std::string& flag, const std::string& value, Number lo, Number hi)
{
  constexpr bool whole = std::is_integral<Number>::value;
  std::size_t used = 0;
  Number v = 0;
  try {
    if constexpr(whole) v = std::stoi(value, &used);
    else v = std::stod(value, &used);
  } catch(...) {
    used = 0;
  }
  const bool in_range = whole ? (v >= lo && v <= hi) : (v > lo && v < hi);
  if(used != value.size() || value.empty() || !in_range)
    throw Usage_error(flag + (whole ? " takes a whole number from " : " takes a number in (") + std::to_string(lo) +
                      (whole ? " to " : ", ") + std::to_string(hi) + (whole ? "" : ")") + ", got '" + value + "'");
  return v;
}

// The value named `name` among `choices`, e.g. "--solver takes multigrid, cg or cholesky".
template <typename Value>
Value parse_choice(const std::string& flag, const std::string& name,
                   const std::vector<std::pair<std::string, Value>>& choices)
{
  std::string names;
  for(std::size_t i = 0; i < choices.size(); ++i) {
    if(choices[i].first == name) return choices[i].second;
    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  }
  throw Usage_error(flag + " takes " + names + ", got '" + name + "'");
}

} // namespace

Options parse(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Usage_error(a + " needs a value");
      return argv[++i];
    };
    if(a == "--help" || a == "-h") {
      std::cout << usage_text();
      std::exit(0);
    } else if(a == "--voxelizer") {
      o.voxelizer_name = value();
      o.voxelizer = parse_choice<CGAL_ext::Voxelizer>(a, o.voxelizer_name,
                                 {{"aabb", CGAL_ext::Voxelizer::AABB_RAY_PARITY},
                                  {"zbuffer", CGAL_ext::Voxelizer::Z_BUFFER},
                                  {"side-of-mesh", CGAL_ext::Voxelizer::SIDE_OF_TRIANGLE_MESH}});
    } else if(a == "--solver") {
      o.solver_name = value();
      o.solver = parse_choice<CGAL_ext::Poisson_solver>(a, o.solver_name,
                              {{"multigrid", CGAL_ext::Poisson_solver::MULTIGRID},
                               {"cg", CGAL_ext::Poisson_solver::CONJUGATE_GRADIENT},
                               {"cholesky", CGAL_ext::Poisson_solver::CHOLESKY}});
    } else if(a == "--resolution") {
      o.resolution = parse_number<int>(a, value(), 8, 2048);
    } else if(a == "--ring") {
      o.ring = parse_number<int>(a, value(), 0, 16);
    } else if(a == "--tolerance") {
      o.tolerance = parse_number<double>(a, value(), 0, 1);
    } else if(a == "--signature") {
      o.signature_file = value();
    } else if(a == "--ply") {
      o.ply_file = value();
    } else if(a == "--json") {
      o.json = true;
    } else if(a == "--seg") {
      o.seg_file = value();
    } else if(a == "--signature-only") {
      o.signature_only = true;
    } else if(a == "--method") {
      o.method = value();
      if(o.method != "poisson" && o.method != "gorelick" && o.method != "sdf")
        throw Usage_error("--method takes poisson, gorelick or sdf, got '" + o.method + "'");
    } else if(a == "--strategy") {
      o.strategy_name = value();
      o.strategy = parse_choice<CGAL_ext::Decomposition_strategy>(a, o.strategy_name,
                                {{"all-branches", CGAL_ext::Decomposition_strategy::ALL_BRANCHES},
                                 {"paper", CGAL_ext::Decomposition_strategy::PAPER}});
    } else if(a == "--exit-threshold") {
      o.exit_threshold = parse_number<double>(a, value(), -1e-300, 1 + 1e-12);
    } else if(a == "--depth") {
      o.depth = parse_number<int>(a, value(), 1, 64);
    } else if(a == "--part-exit-threshold") {
      o.part_exit_threshold = parse_number<double>(a, value(), -1e-300, 1 + 1e-12);
    } else if(a == "--grids") {
      o.grids = parse_number<int>(a, value(), 1, 15);
    } else if(a == "--concave-share") {
      o.concave_share = parse_number<double>(a, value(), -1e-300, 1 + 1e-12);
    } else if(a == "--cut-window") {
      o.cut_window = parse_number<double>(a, value(), -1e-300, 0.9 + 1e-12);
    } else if(a == "--core-region-slack") {
      o.core_region_slack = parse_number<double>(a, value(), -1e-300, 10 + 1e-12);
    } else if(a == "--obj") {
      o.obj_file = value();
    } else if(a == "--parts-dir") {
      o.parts_dir = value();
    } else if(a == "--hierarchy") {
      o.hierarchy_file = value();
    } else if(a == "--min-part-size") {
      o.min_part_size = parse_number<double>(a, value(), -1e-300, 1);
    } else if(a == "--band") {
      o.band = parse_number<double>(a, value(), 0, 1e6);
    } else if(a == "--mesh-axes") {
      o.mesh_axes = true;
    } else if(a == "--voxel-maximum") {
      o.voxel_maximum = true;
    } else if(a == "--surface-boundary") {
      o.surface_boundary = true;
    } else if(a == "--no-refine") {
      o.refine = false;
    } else if(a == "--refuse-open") {
      o.refuse_open = true;
    } else if(a == "--memory-limit") {
      o.memory_limit = parse_number<double>(a, value(), 0, 1e9) * 1e9;
    } else if(a == "--check") {
      o.check = true;
    } else if(a == "--verbose") {
      o.verbose = true;
    } else if(a == "--output-dir") {
      o.output_dir = value();
    } else if(a == "--summary") {
      o.summary_file = value();
    } else if(a == "--formats") {
      o.formats.clear();
      std::stringstream list(value());
      for(std::string f; std::getline(list, f, ',');) {
        if(f != "seg" && f != "ply" && f != "signature" && f != "hierarchy" && f != "obj" && f != "parts")
          throw Usage_error("--formats takes a comma-separated list of seg, ply, signature, hierarchy, obj, parts, got '" + f + "'");
        o.formats.insert(f);
      }
    } else if(a == "--timeout") {
      o.timeout = parse_number<double>(a, value(), 0, 1e9);
    } else if(a == "--resume") {
      o.resume = true;
    } else if(a == "--jobs") {
      o.jobs = parse_number<int>(a, value(), 1, 1024);
    } else if(a == "--threads") {
      o.threads = parse_number<int>(a, value(), 0, 1024);
    } else if(!a.empty() && a[0] == '-') {
      throw Usage_error("unknown option " + a);
    } else {
      o.inputs.push_back(a);
    }
  }
  // One folder alone is batch mode only with --output-dir (else it is refused as not a mesh).
  o.batch = o.inputs.size() > 1 || !o.output_dir.empty();
  if(o.batch) {
    if(o.output_dir.empty()) throw Usage_error("several meshes or a folder need --output-dir");
    if(!o.seg_file.empty() || !o.ply_file.empty() || !o.signature_file.empty() || !o.hierarchy_file.empty() ||
       !o.obj_file.empty() || !o.parts_dir.empty())
      throw Usage_error("--seg, --ply, --signature, --hierarchy, --obj and --parts-dir name one mesh's outputs; with several meshes use --output-dir and --formats");
    if(o.inputs.empty()) throw Usage_error("--output-dir needs meshes or folders to read");
  } else {
    if(o.jobs != 1 || !o.summary_file.empty() || o.timeout > 0 || o.resume)
      throw Usage_error("--jobs, --summary, --timeout and --resume are for several meshes (with --output-dir)");
    if(!o.inputs.empty()) o.mesh = o.inputs[0];
  }
  return o;
}

std::string message_with_flag(const std::exception& e)
{
  // The library names its named parameters; the tool knows which of its flags sets each.
  static const std::map<std::string, std::string> flag = {
      {"voxel_resolution", "--resolution"},    {"memory_limit", "--memory-limit"},
      {"close_holes", "--refuse-open"},        {"signature_ring", "--ring"},
      {"solver_tolerance", "--tolerance"},     {"exit_threshold", "--exit-threshold"},
      {"min_part_size", "--min-part-size"},    {"refinement_band", "--band"},
      {"max_depth", "--depth"},                {"part_exit_threshold", "--part-exit-threshold"},
      {"core_region_slack", "--core-region-slack"}, {"threads", "--threads"},
      {"consensus_grids", "--grids"},         {"cut_window", "--cut-window"},
      {"concave_cut_share", "--concave-share"}};
  const auto* invalid = dynamic_cast<const CGAL_ext::Invalid_input_error*>(&e);
  if(invalid == nullptr) return e.what();
  const auto found = flag.find(invalid->parameter());
  return found == flag.end() ? std::string(e.what()) : std::string(e.what()) + " [option " + found->second + "]";
}

} // namespace poisson_segment
