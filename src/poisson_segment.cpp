// SPDX-License-Identifier: GPL-3.0-or-later
// poisson_segment: the package's command-line tool. Reads a mesh, computes its Poisson shape
// signature and writes the per-face outputs asked for.

#include "mesh_io.h"

#include <CGAL_ext/Poisson_segmentation/generated_shapes.h>
#include <CGAL_ext/poisson_shape_signature.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

const char* const usage_text =
    "usage: poisson_segment [options] [MESH]\n"
    "\n"
    "Computes the Poisson shape signature (Pan, Chen and Liu 2009) of MESH (OFF, OBJ, PLY or STL;\n"
    "non-triangle faces are triangulated, outputs stay per input face). Without MESH, a generated\n"
    "torso with five limbs is used.\n"
    "\n"
    "options:\n"
    "  --voxelizer aabb|zbuffer|side-of-mesh  inside test (default aabb: ray parity, AABB tree)\n"
    "  --resolution N        voxels along the longest side of the bounding box (default 64)\n"
    "  --solver multigrid|cg|cholesky  Poisson solver (default multigrid: MG-preconditioned CG)\n"
    "  --tolerance T         relative residual of the iterative solvers (default 1e-6)\n"
    "  --ring K              k of the k-ring voxel maximum (default 2)\n"
    "  --signature FILE      write one signature value per line, in the input's face order\n"
    "  --ply FILE            write the mesh with faces coloured by signature\n"
    "  --json                print one JSON object with counts and stage times on stdout\n"
    "  --help                print this help\n"
    "\n"
    "exit status: 0 success, 1 unreadable or invalid mesh or output, 2 usage error\n";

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
  std::string signature_file, ply_file;
  bool json = false;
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
    } else if(!a.empty() && a[0] == '-') {
      throw Usage_error("unknown option " + a);
    } else if(o.mesh.empty()) {
      o.mesh = a;
    } else {
      throw Usage_error("more than one mesh given ('" + o.mesh + "' and '" + a + "')");
    }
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
  return in;
}

int run(const Options& o)
{
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  tools::Input_mesh in = o.mesh.empty() ? generated_mesh() : tools::read_input_mesh(o.mesh);
  const double seconds_read = CGAL_ext::internal::seconds_since(start);

  CGAL_ext::Poisson_signature_statistics stats;
  auto signature_map = in.mesh.add_property_map<tools::Mesh::Face_index, double>("f:poisson_signature", 0.0).first;
  namespace P = CGAL_ext::parameters;
  CGAL_ext::poisson_shape_signature(in.mesh, signature_map,
                                    P::voxel_resolution(o.resolution) | P::voxelizer(o.voxelizer) |
                                        P::poisson_solver(o.solver) | P::solver_tolerance(o.tolerance) |
                                        P::signature_ring(o.ring) | P::statistics(&stats));

  // Back to the input's faces: the mean over the triangles a face was split into.
  std::vector<double> signature(in.polygons.size(), 0.0);
  std::vector<int> count(in.polygons.size(), 0);
  for(auto f : in.mesh.faces()) {
    const std::size_t input = in.input_face[f.idx()];
    signature[input] += signature_map[f];
    ++count[input];
  }
  double max_signature = 0;
  for(std::size_t f = 0; f < signature.size(); ++f) {
    if(count[f] > 0) signature[f] /= count[f];
    max_signature = std::max(max_signature, signature[f]);
  }

  const auto write_start = clock::now();
  if(!o.signature_file.empty())
    tools::write_file_atomically(o.signature_file, [&](std::ostream& out) {
      out.precision(10);
      for(double w : signature) out << w << '\n';
    });
  if(!o.ply_file.empty()) {
    std::vector<std::array<unsigned char, 3>> colour(signature.size());
    for(std::size_t f = 0; f < signature.size(); ++f)
      colour[f] = tools::heat_colour(max_signature > 0 ? signature[f] / max_signature : 0);
    tools::write_coloured_ply(o.ply_file, in, colour);
  }
  const double seconds_write = CGAL_ext::internal::seconds_since(write_start);
  const double total = CGAL_ext::internal::seconds_since(start);

  if(o.json) {
    std::ostringstream j;
    j.precision(6);
    j << "{\"mesh\": " << json_string(o.mesh.empty() ? "generated:torso+5 limbs" : o.mesh)
      << ", \"faces\": " << in.polygons.size() << ", \"triangles\": " << in.mesh.number_of_faces()
      << ", \"vertices\": " << in.points.size() << ", \"resolution\": " << o.resolution << ", \"grid\": ["
      << stats.grid_size[0] << ", " << stats.grid_size[1] << ", " << stats.grid_size[2]
      << "], \"voxel_size\": " << stats.voxel_size << ", \"inside_voxels\": " << stats.inside_voxels
      << ", \"voxelizer\": " << json_string(o.voxelizer_name) << ", \"solver\": " << json_string(o.solver_name)
      << ", \"solver_iterations\": " << stats.solver_iterations
      << ", \"solver_relative_residual\": " << stats.solver_relative_residual << ", \"ring\": " << o.ring
      << ", \"max_signature\": " << max_signature << ", \"seconds\": {\"total\": " << total
      << ", \"read\": " << seconds_read << ", \"voxelize\": " << stats.seconds_voxelize
      << ", \"solve\": " << stats.seconds_solve << ", \"signature\": " << stats.seconds_signature
      << ", \"write\": " << seconds_write << "}}";
    std::cout << j.str() << std::endl;
  } else {
    std::cout << (o.mesh.empty() ? std::string("generated torso with 5 limbs") : o.mesh) << ": "
              << in.polygons.size() << " faces, " << stats.inside_voxels << " inside voxels of "
              << stats.grid_size[0] << "x" << stats.grid_size[1] << "x" << stats.grid_size[2] << ", signature in [0, "
              << max_signature << "], " << total << " s\n";
  }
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
    return run(o);
  } catch(const std::bad_alloc&) {
    std::cerr << "poisson_segment: out of memory (lower --resolution)\n";
  } catch(const std::exception& e) {
    std::cerr << "poisson_segment: " << e.what() << '\n';
  }
  return 1;
}
