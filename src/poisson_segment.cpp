// SPDX-License-Identifier: GPL-3.0-or-later
// poisson_segment: the package's command-line tool. Reads a mesh, computes its Poisson shape
// signature and writes the per-face outputs asked for.

#include "mesh_io.h"

#include <CGAL_ext/Poisson_segmentation/colours.h>
#include <CGAL_ext/Poisson_segmentation/generated_shapes.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/mesh_segmentation.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

const char* const usage_text =
    "usage: poisson_segment [options] [MESH]\n"
    "       poisson_segment [options] --output-dir DIR MESH|FOLDER...\n"
    "\n"
    "Segments MESH (OFF, OBJ, PLY or STL; non-triangle faces are triangulated, outputs stay per\n"
    "input face) into parts by the Poisson equation (Pan, Chen and Liu 2009). Without MESH, a\n"
    "generated torso with five limbs is used.\n"
    "\n"
    "segmentation:\n"
    "  --method poisson|gorelick|sdf  the paper's recursive decomposition (default), Gorelick's 60%\n"
    "                        baseline, or CGAL's segmentation_via_sdf_values at CGAL's defaults\n"
    "  --strategy all-branches|paper  test every branch (default) or stop at the first failed test\n"
    "  --exit-threshold T    w_diff needed to cut a part (default 0.3; 0.4 with --strategy paper)\n"
    "  --min-part-size F     merge parts under this fraction of the faces (default 0.01)\n"
    "  --no-refine           skip the graph-cut boundary refinement\n"
    "  --band B              refinement band half-width, times sqrt(part area) (default 0.45)\n"
    "  --seg FILE            write one 0-based label per line, in the input's face order\n"
    "\n"
    "signature:\n"
    "  --voxelizer aabb|zbuffer|side-of-mesh  inside test (default aabb: ray parity, AABB tree)\n"
    "  --resolution N        voxels along the longest side of the bounding box (default 64)\n"
    "  --solver multigrid|cg|cholesky  Poisson solver (default multigrid: MG-preconditioned CG)\n"
    "  --tolerance T         relative residual of the iterative solvers (default 1e-6)\n"
    "  --ring K              k of the k-ring voxel maximum (default 2)\n"
    "  --signature FILE      write one signature value per line, in the input's face order\n"
    "  --ply FILE            write the mesh with a colour per part (per signature with --signature-only)\n"
    "  --signature-only      compute the signature only, no segmentation\n"
    "\n"
  "input:\n"
  "  --refuse-open         refuse an open mesh (by default each hole is closed by a fan of\n"
  "                        triangles from its centre, for the inside test only)\n"
  "  --memory-limit GB     refuse a grid whose solve would need more (default 3/4 of the RAM)\n"
  "  --check               also count self-intersecting face pairs (PMP::self_intersections)\n"
  "  --json                print one JSON object with counts and stage times on stdout\n"
  "  --verbose             report each stage on stderr with its time and key numbers\n"
  "\n"
  "several meshes (batch mode):\n"
  "  poisson_segment [options] --output-dir DIR MESH|FOLDER...\n"
  "  --output-dir DIR      write DIR/<name>.seg (and the --formats asked for) per mesh\n"
  "  --formats LIST        comma-separated from seg, ply, signature (.sig) (default seg)\n"
  "  --jobs N              meshes segmented at once, on N threads (default 1)\n"
  "  --summary FILE        one JSON object per mesh and line (default DIR/summary.jsonl), with\n"
  "                        \"status\": \"ok\" or \"error\" and the reason; --json prints them too\n"
  "  Progress (mesh i of n, time left) goes to stderr; a bad mesh is reported and skipped.\n"
    "  --help                print this help\n"
    "\n"
    "exit status: 0 success, 1 unreadable or invalid mesh or output (in batch mode: any mesh\n"
    "failed), 2 usage error\n";

struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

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
  std::string signature_file, ply_file, seg_file;
  bool json = false;
  bool signature_only = false;
  std::string method = "poisson";
  CGAL_ext::Decomposition_strategy strategy = CGAL_ext::Decomposition_strategy::ALL_BRANCHES;
  std::string strategy_name = "all-branches";
  double exit_threshold = -1; // the strategy's default
  double min_part_size = CGAL_ext::defaults::min_part_size;
  double band = CGAL_ext::defaults::refinement_band;
  bool refine = true;
  bool refuse_open = false;
  double memory_limit = CGAL_ext::internal::default_memory_limit();
  bool check = false;
  bool verbose = false;
  // Batch mode: several inputs or a folder, with --output-dir.
  std::vector<std::string> inputs;
  bool batch = false;
  std::string output_dir, summary_file;
  std::set<std::string> formats = {"seg"};
  int jobs = 1;
};

int parse_int(const std::string& flag, const std::string& value, int lo, int hi)
{
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(value, &used);
  } catch(...) {
    used = 0;
  }
  if(used != value.size() || value.empty() || v < lo || v > hi)
    throw Usage_error(flag + " takes a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                      ", got '" + value + "'");
  return v;
}

double parse_double(const std::string& flag, const std::string& value, double lo, double hi)
{
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(value, &used);
  } catch(...) {
    used = 0;
  }
  if(used != value.size() || value.empty() || !(v > lo && v < hi))
    throw Usage_error(flag + " takes a number in (" + std::to_string(lo) + ", " + std::to_string(hi) + "), got '" +
                      value + "'");
  return v;
}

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
      std::cout << usage_text;
      std::exit(0);
    } else if(a == "--voxelizer") {
      o.voxelizer_name = value();
      if(o.voxelizer_name == "aabb") o.voxelizer = CGAL_ext::Voxelizer::AABB_RAY_PARITY;
      else if(o.voxelizer_name == "zbuffer") o.voxelizer = CGAL_ext::Voxelizer::Z_BUFFER;
      else if(o.voxelizer_name == "side-of-mesh") o.voxelizer = CGAL_ext::Voxelizer::SIDE_OF_TRIANGLE_MESH;
      else throw Usage_error("--voxelizer takes aabb, zbuffer or side-of-mesh, got '" + o.voxelizer_name + "'");
    } else if(a == "--solver") {
      o.solver_name = value();
      if(o.solver_name == "multigrid") o.solver = CGAL_ext::Poisson_solver::MULTIGRID;
      else if(o.solver_name == "cg") o.solver = CGAL_ext::Poisson_solver::CONJUGATE_GRADIENT;
      else if(o.solver_name == "cholesky") o.solver = CGAL_ext::Poisson_solver::CHOLESKY;
      else throw Usage_error("--solver takes multigrid, cg or cholesky, got '" + o.solver_name + "'");
    } else if(a == "--resolution") {
      o.resolution = parse_int(a, value(), 8, 2048);
    } else if(a == "--ring") {
      o.ring = parse_int(a, value(), 0, 16);
    } else if(a == "--tolerance") {
      o.tolerance = parse_double(a, value(), 0, 1);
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
      if(o.strategy_name == "all-branches") o.strategy = CGAL_ext::Decomposition_strategy::ALL_BRANCHES;
      else if(o.strategy_name == "paper") o.strategy = CGAL_ext::Decomposition_strategy::PAPER;
      else throw Usage_error("--strategy takes all-branches or paper, got '" + o.strategy_name + "'");
    } else if(a == "--exit-threshold") {
      o.exit_threshold = parse_double(a, value(), -1e-300, 1 + 1e-12);
    } else if(a == "--min-part-size") {
      o.min_part_size = parse_double(a, value(), -1e-300, 1);
    } else if(a == "--band") {
      o.band = parse_double(a, value(), 0, 1e6);
    } else if(a == "--no-refine") {
      o.refine = false;
    } else if(a == "--refuse-open") {
      o.refuse_open = true;
    } else if(a == "--memory-limit") {
      o.memory_limit = parse_double(a, value(), 0, 1e9) * 1e9;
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
        if(f != "seg" && f != "ply" && f != "signature")
          throw Usage_error("--formats takes a comma-separated list of seg, ply, signature, got '" + f + "'");
        o.formats.insert(f);
      }
    } else if(a == "--jobs") {
      o.jobs = parse_int(a, value(), 1, 1024);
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
    if(!o.seg_file.empty() || !o.ply_file.empty() || !o.signature_file.empty())
      throw Usage_error("--seg, --ply and --signature name one mesh's outputs; with several meshes use --output-dir and --formats");
    if(o.inputs.empty()) throw Usage_error("--output-dir needs meshes or folders to read");
  } else {
    if(o.jobs != 1 || !o.summary_file.empty()) throw Usage_error("--jobs and --summary are for several meshes (with --output-dir)");
    if(!o.inputs.empty()) o.mesh = o.inputs[0];
  }
  return o;
}

std::string json_string(const std::string& s)
{
  std::string r = "\"";
  for(char c : s) {
    if(c == '"' || c == '\\') r += '\\';
    if(static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      r += buf;
    } else
      r += c;
  }
  return r + "\"";
}

tools::Input_mesh generated_mesh()
{
  const CGAL_ext::Triangle_soup soup =
      CGAL_ext::make_articulated_shape_mesh(CGAL_ext::make_standard_articulated_shape(5));
  tools::Input_mesh in;
  for(const auto& p : soup.points) in.points.emplace_back(p[0], p[1], p[2]);
  for(const auto& t : soup.triangles) in.polygons.push_back({t[0], t[1], t[2]});
  soup.to_mesh(in.mesh);
  in.input_face.resize(soup.triangles.size());
  for(std::size_t t = 0; t < in.input_face.size(); ++t) in.input_face[t] = t;
  in.stand_in.assign(soup.triangles.size(), 0);
  return in;
}

// Per-face values of the triangulated mesh back on the input's faces.
std::vector<double> per_input_face_mean(const tools::Input_mesh& in, const std::vector<double>& value)
{
  std::vector<double> sum(in.polygons.size(), 0.0);
  std::vector<int> count(in.polygons.size(), 0);
  for(std::size_t t = 0; t < value.size(); ++t) {
    sum[in.input_face[t]] += value[t];
    ++count[in.input_face[t]];
  }
  for(std::size_t f = 0; f < sum.size(); ++f)
    sum[f] = count[f] > 0 ? sum[f] / count[f] : value[in.stand_in[f]];
  return sum;
}

// A face split into triangles takes the label most of its triangles have (the lowest on ties).
std::vector<std::size_t> per_input_face_label(const tools::Input_mesh& in, const std::vector<std::size_t>& label)
{
  std::vector<std::size_t> result(in.polygons.size(), 0);
  std::vector<std::vector<std::size_t>> of_face(in.polygons.size());
  for(std::size_t t = 0; t < label.size(); ++t) of_face[in.input_face[t]].push_back(label[t]);
  for(std::size_t f = 0; f < of_face.size(); ++f) {
    auto& l = of_face[f];
    if(l.empty()) {
      result[f] = label[in.stand_in[f]];
      continue;
    }
    std::sort(l.begin(), l.end());
    std::size_t best = l[0], best_count = 0;
    for(std::size_t i = 0; i < l.size();) {
      std::size_t j = i;
      while(j < l.size() && l[j] == l[i]) ++j;
      if(j - i > best_count) {
        best_count = j - i;
        best = l[i];
      }
      i = j;
    }
    result[f] = best;
  }
  return result;
}

// What one mesh gave: its JSON object (the --json line) and its one-line text summary.
struct Mesh_result
{
  std::string json, text;
  double seconds = 0;
};

Mesh_result process_mesh(const Options& o)
{
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  tools::Input_mesh in = o.mesh.empty() ? generated_mesh() : tools::read_input_mesh(o.mesh);
  const double seconds_read = CGAL_ext::internal::seconds_since(start);
  using Face = tools::Mesh::Face_index;
  namespace P = CGAL_ext::parameters;
  const auto signature_np = P::voxel_resolution(o.resolution) | P::voxelizer(o.voxelizer) | P::poisson_solver(o.solver) |
                            P::solver_tolerance(o.tolerance) | P::signature_ring(o.ring) |
                            P::close_holes(!o.refuse_open) | P::memory_limit(o.memory_limit) |
                            P::verbose(o.verbose);

  CGAL_ext::Poisson_segmentation_statistics stats;
  std::vector<double> triangle_signature(in.mesh.number_of_faces(), 0.0);
  std::vector<std::size_t> triangle_label(in.mesh.number_of_faces(), 0);
  std::size_t parts = 0;
  double seconds_sdf = 0;
  if(o.signature_only || !o.signature_file.empty() || o.method != "sdf") {
    auto signature_map = in.mesh.add_property_map<Face, double>("f:poisson_signature", 0.0).first;
    if(o.signature_only || o.method == "sdf") {
      CGAL_ext::poisson_shape_signature(in.mesh, signature_map, signature_np | P::statistics(&stats.signature));
    } else {
      auto label_map = in.mesh.add_property_map<Face, std::size_t>("f:poisson_label", 0).first;
      const double exit_threshold = o.exit_threshold >= 0 ? o.exit_threshold
                                    : o.strategy == CGAL_ext::Decomposition_strategy::PAPER
                                        ? CGAL_ext::defaults::paper_exit_threshold
                                        : CGAL_ext::defaults::exit_threshold;
      parts = CGAL_ext::poisson_segmentation(
          in.mesh, label_map,
          signature_np | P::segmentation_method(o.method == "gorelick" ? CGAL_ext::Segmentation_method::GORELICK
                                                                       : CGAL_ext::Segmentation_method::RECURSIVE_POISSON) |
              P::decomposition_strategy(o.strategy) | P::exit_threshold(exit_threshold) |
              P::min_part_size(o.min_part_size) | P::refine_boundaries(o.refine) | P::refinement_band(o.band) |
              P::segmentation_statistics(&stats) | P::signature_map(signature_map));
      for(Face f : in.mesh.faces()) triangle_label[f.idx()] = label_map[f];
    }
    for(Face f : in.mesh.faces()) triangle_signature[f.idx()] = signature_map[f];
  }
  double seconds_sdf_values = 0;
  if(o.method == "sdf" && !o.signature_only) {
    // What segmentation_via_sdf_values does, at CGAL's defaults, in its two stages.
    auto sdf_start = clock::now();
    auto sdf_map = in.mesh.add_property_map<Face, double>("f:sdf", 0.0).first;
    CGAL::sdf_values(in.mesh, sdf_map);
    seconds_sdf_values = CGAL_ext::internal::seconds_since(sdf_start);
    sdf_start = clock::now();
    auto segment_map = in.mesh.add_property_map<Face, std::size_t>("f:sdf_segment", 0).first;
    parts = CGAL::segmentation_from_sdf_values(in.mesh, sdf_map, segment_map);
    seconds_sdf = CGAL_ext::internal::seconds_since(sdf_start);
    for(Face f : in.mesh.faces()) triangle_label[f.idx()] = segment_map[f];
  }

  const std::vector<double> signature = per_input_face_mean(in, triangle_signature);
  const std::vector<std::size_t> label = per_input_face_label(in, triangle_label);
  const double max_signature = signature.empty() ? 0.0 : *std::max_element(signature.begin(), signature.end());

  const auto write_start = clock::now();
  tools::Output_files files;
  if(!o.signature_file.empty())
    files.stage(o.signature_file, [&](std::ostream& out) {
      out.precision(10);
      for(double w : signature) out << w << '\n';
    });
  if(!o.seg_file.empty() && !o.signature_only)
    files.stage(o.seg_file, [&](std::ostream& out) {
      for(std::size_t l : label) out << l << '\n';
    });
  if(!o.ply_file.empty()) {
    std::vector<std::array<unsigned char, 3>> colour(signature.size());
    for(std::size_t f = 0; f < signature.size(); ++f)
      colour[f] = o.signature_only ? CGAL_ext::heat_colour(max_signature > 0 ? signature[f] / max_signature : 0)
                                   : CGAL_ext::label_colour(label[f]);
    tools::write_coloured_ply(files, o.ply_file, in, colour);
  }
  files.commit();
  const double seconds_write = CGAL_ext::internal::seconds_since(write_start);
  const double total = CGAL_ext::internal::seconds_since(start);
  const auto& sig = stats.signature;
  std::size_t self_intersections = 0;
  if(o.check) {
    std::vector<std::pair<Face, Face>> pairs;
    CGAL::Polygon_mesh_processing::self_intersections(in.mesh, std::back_inserter(pairs));
    self_intersections = pairs.size();
  }
  // What was repaired or is doubtful, one line each on stderr.
  const std::string name = o.mesh.empty() ? std::string("generated shape") : o.mesh;
  auto note = [&](std::size_t count, const std::string& what) {
    if(count > 0) std::cerr << "poisson_segment: note: " << name << ": " << count << ' ' << what << '\n';
  };
  note(in.merged_points, "vertices at the position of another merged");
  note(in.degenerate_faces, "faces with fewer than 3 distinct vertices dropped (labelled as a neighbour)");
  note(in.duplicate_faces, "duplicate faces dropped (labelled as their twin)");
  note(in.points_split, "vertices split where the surface is not manifold");
  note(sig.holes_closed, "holes closed for the inside test");
  note(self_intersections, "pairs of faces intersect (their overlap counts as inside)");
  // U of a ball of r voxels peaks at r^2/6: under 0.75, nothing is 5 voxels across (the
  // thinnest PSB meshes, glasses, reach 0.8 at the default resolution).
  if(sig.inside_voxels > 0 && sig.max_potential < 0.75)
    std::cerr << "poisson_segment: warning: " << name << ": the shape is at most "
              << static_cast<int>(std::ceil(2 * std::sqrt(6 * sig.max_potential) - 1e-9))
              << " voxels across at its thickest, too few for a meaningful signature; raise --resolution\n";
  if(sig.zero_signature_faces * 100 > in.mesh.number_of_faces())
    std::cerr << "poisson_segment: warning: " << name << ": " << sig.zero_signature_faces << " of "
              << in.mesh.number_of_faces() << " faces are thinner than a voxel (signature 0); raise --resolution\n";

  Mesh_result result;
  result.seconds = total;
  {
    std::ostringstream j;
    j.precision(6);
    j << "{\"mesh\": " << json_string(o.mesh.empty() ? "generated:torso+5 limbs" : o.mesh)
      << ", \"faces\": " << in.polygons.size() << ", \"triangles\": " << in.mesh.number_of_faces()
      << ", \"vertices\": " << in.points.size() << ", \"method\": " << json_string(o.signature_only ? "signature" : o.method);
    if(!o.signature_only) j << ", \"parts\": " << parts;
    if(o.method == "poisson" && !o.signature_only)
      j << ", \"strategy\": " << json_string(o.strategy_name) << ", \"components\": " << stats.components
        << ", \"decomposition_steps\": " << stats.decomposition_steps;
    j << ", \"resolution\": " << o.resolution << ", \"grid\": [" << sig.grid_size[0] << ", " << sig.grid_size[1] << ", "
      << sig.grid_size[2] << "], \"voxel_size\": " << sig.voxel_size << ", \"inside_voxels\": " << sig.inside_voxels
      << ", \"voxelizer\": " << json_string(o.voxelizer_name) << ", \"solver\": " << json_string(o.solver_name)
      << ", \"solver_iterations\": " << sig.solver_iterations
      << ", \"solver_relative_residual\": " << sig.solver_relative_residual << ", \"ring\": " << o.ring
      << ", \"max_signature\": " << max_signature << ", \"max_potential\": " << sig.max_potential << ", \"zero_signature_faces\": " << sig.zero_signature_faces
      << ", \"holes_closed\": " << sig.holes_closed << ", \"border_edges\": " << sig.border_edges
      << ", \"estimated_memory_bytes\": " << static_cast<long long>(sig.estimated_bytes) << ", \"repairs\": {\"merged_points\": "
      << in.merged_points << ", \"polygons_triangulated\": " << in.polygons_split
      << ", \"degenerate_faces\": " << in.degenerate_faces << ", \"duplicate_faces\": " << in.duplicate_faces
      << ", \"non_manifold_points_split\": " << in.points_split << ", \"reoriented\": " << (in.reoriented ? "true" : "false")
      << "}";
    if(o.check) j << ", \"self_intersections\": " << self_intersections;
    j << ", \"seconds\": {\"total\": " << total
      << ", \"read\": " << seconds_read << ", \"voxelize\": " << sig.seconds_voxelize
      << ", \"solve\": " << sig.seconds_solve << ", \"signature\": " << sig.seconds_signature
      << ", \"dual_graph\": " << stats.seconds_dual_graph << ", \"decomposition\": " << stats.seconds_decomposition
      << ", \"refinement\": " << stats.seconds_refinement;
    if(o.method == "sdf") j << ", \"sdf_values\": " << seconds_sdf_values << ", \"sdf_segmentation\": " << seconds_sdf;
    j << ", \"write\": " << seconds_write << "}}";
    result.json = j.str();
  }
  std::ostringstream t;
  t << (o.mesh.empty() ? std::string("generated torso with 5 limbs") : o.mesh) << ": " << in.polygons.size() << " faces, ";
  if(o.signature_only)
    t << sig.inside_voxels << " inside voxels, signature in [0, " << max_signature << "]";
  else
    t << parts << " parts (" << o.method << ")";
  t << ", " << total << " s";
  result.text = t.str();
  return result;
}

// The meshes of the inputs: files as given, folders' mesh files (sorted, not recursive).
std::vector<std::string> expand_inputs(const std::vector<std::string>& inputs)
{
  namespace fs = std::filesystem;
  std::vector<std::string> meshes;
  for(const std::string& input : inputs) {
    std::error_code ec;
    if(!fs::is_directory(input, ec)) {
      meshes.push_back(input);
      continue;
    }
    std::vector<std::string> found;
    for(const auto& entry : fs::directory_iterator(input, ec)) {
      std::string ext = entry.path().extension().string();
      for(char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      if(entry.is_regular_file() && (ext == ".off" || ext == ".obj" || ext == ".ply" || ext == ".stl"))
        found.push_back(entry.path().string());
    }
    if(ec) throw Usage_error("cannot list the folder " + input + ": " + ec.message());
    std::sort(found.begin(), found.end());
    meshes.insert(meshes.end(), found.begin(), found.end());
  }
  return meshes;
}

std::string format_seconds(double s)
{
  char buffer[32];
  if(s < 60) std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  else if(s < 3600) std::snprintf(buffer, sizeof buffer, "%d min %02d s", int(s) / 60, int(s) % 60);
  else std::snprintf(buffer, sizeof buffer, "%d h %02d min", int(s) / 3600, (int(s) % 3600) / 60);
  return buffer;
}

// Batch mode: every mesh an independent job on a pool of --jobs threads, outputs into
// --output-dir, progress on stderr, a JSON line per mesh; a bad mesh is reported and skipped.
int run_batch(const Options& o)
{
  namespace fs = std::filesystem;
  const std::vector<std::string> meshes = expand_inputs(o.inputs);
  if(meshes.empty()) throw Usage_error("no mesh files (.off, .obj, .ply, .stl) in the inputs");
  std::error_code ec;
  fs::create_directories(o.output_dir, ec);
  if(!fs::is_directory(o.output_dir, ec))
    throw std::runtime_error(o.output_dir + ": cannot create the output folder");
  // One output name per mesh: two inputs of the same name would overwrite each other.
  std::map<std::string, std::string> stem_of;
  for(const std::string& m : meshes) {
    const std::string stem = fs::path(m).stem().string();
    const auto found = stem_of.emplace(stem, m);
    if(!found.second) throw Usage_error("'" + found.first->second + "' and '" + m + "' would both write " + stem + ".*");
  }

  const std::size_t n = meshes.size();
  std::vector<std::string> lines(n), failures(n);
  std::atomic<std::size_t> next{0};
  std::mutex progress_mutex;
  std::size_t done = 0, failed = 0;
  const auto start = std::chrono::steady_clock::now();
  auto worker = [&]() {
    for(std::size_t i; (i = next++) < n;) {
      Options one = o;
      one.mesh = meshes[i];
      one.memory_limit = o.memory_limit / o.jobs; // the jobs share the machine
      const std::string base = (fs::path(o.output_dir) / fs::path(meshes[i]).stem()).string();
      if(o.formats.count("seg")) one.seg_file = base + ".seg";
      if(o.formats.count("ply")) one.ply_file = base + ".ply";
      if(o.formats.count("signature")) one.signature_file = base + ".sig";
      std::string text;
      try {
        const Mesh_result r = process_mesh(one);
        lines[i] = r.json.substr(0, r.json.size() - 1) + ", \"status\": \"ok\"}";
        text = r.text;
      } catch(const std::bad_alloc&) {
        failures[i] = "out of memory (lower --resolution)";
      } catch(const std::exception& e) {
        failures[i] = e.what();
      }
      if(!failures[i].empty())
        lines[i] = "{\"mesh\": " + json_string(meshes[i]) + ", \"status\": \"error\", \"error\": " + json_string(failures[i]) + "}";
      const std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      failed += !failures[i].empty();
      const double elapsed = CGAL_ext::internal::seconds_since(start);
      std::cerr << "poisson_segment: [" << done << "/" << n << "] "
                << (failures[i].empty() ? text : meshes[i] + ": FAILED: " + failures[i]) << "; "
                << format_seconds(elapsed) << " elapsed, about " << format_seconds(elapsed / done * (n - done))
                << " left\n";
    }
  };
  std::vector<std::thread> pool;
  const int threads = static_cast<int>((std::min)(static_cast<std::size_t>(o.jobs), n));
  for(int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for(std::thread& t : pool) t.join();

  const std::string summary = o.summary_file.empty() ? (fs::path(o.output_dir) / "summary.jsonl").string() : o.summary_file;
  tools::write_file_atomically(summary, [&](std::ostream& out) {
    for(const std::string& line : lines) out << line << '\n';
  });
  if(o.json)
    for(const std::string& line : lines) std::cout << line << '\n';
  std::cerr << "poisson_segment: " << n - failed << " of " << n << " meshes segmented in "
            << format_seconds(CGAL_ext::internal::seconds_since(start)) << "; summary in " << summary << '\n';
  if(failed > 0) {
    std::cerr << "poisson_segment: " << failed << " failed:\n";
    for(std::size_t i = 0; i < n; ++i)
      if(!failures[i].empty()) std::cerr << "  " << failures[i] << '\n';
  }
  return failed > 0 ? 1 : 0;
}

int run(const Options& o)
{
  const Mesh_result r = process_mesh(o);
  std::cout << (o.json ? r.json : r.text) << std::endl;
  return 0;
}


} // namespace

int main(int argc, char** argv)
{
  Options o;
  try {
    o = parse(argc, argv);
  } catch(const Usage_error& e) {
    std::cerr << "poisson_segment: " << e.what() << "\n(see poisson_segment --help)\n";
    return 2;
  }
  try {
    return o.batch ? run_batch(o) : run(o);
  } catch(const Usage_error& e) {
    std::cerr << "poisson_segment: " << e.what() << "\n(see poisson_segment --help)\n";
    return 2;
  } catch(const std::bad_alloc&) {
    std::cerr << "poisson_segment: out of memory (lower --resolution)\n";
  } catch(const std::exception& e) {
    std::cerr << "poisson_segment: " << e.what() << '\n';
  }
  return 1;
}
