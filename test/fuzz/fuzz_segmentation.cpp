// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: bytes as a mesh file (OFF, OBJ, PLY or STL, told by its first bytes),
// through the tool's reader and repairs, then poisson_segmentation() on a small grid. Any
// outcome but a result or a documented exception (a crash, a sanitizer report, a hang) is a bug.

#include "mesh_io.h"

#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// Reads as the tool does (tools::read_input_mesh): the same header checks first, and an
// exception from CGAL's reader taken as a refusal.
bool read_soup(const std::string& bytes, tools::Input_mesh& in)
{
  const std::string format = starts_with(bytes, "ply")                                        ? "ply"
                             : bytes.find("OFF") < 8                                          ? "off"
                             : starts_with(bytes, "solid") || (!bytes.empty() && bytes[0] == '\0') ? "stl"
                                                                                              : "obj";
  std::istringstream is(bytes);
  if(format == "ply" && !tools::ply_header_problem(is).empty()) return false;
  is.clear();
  is.seekg(0);
  if(!tools::announced_counts_problem(is, format, bytes.size()).empty()) return false;
  is.clear();
  is.seekg(0);
  if(format == "off") {
    const std::string problem = tools::read_ascii_off(is, in.points, in.polygons, bytes.size());
    if(problem != "binary") return problem.empty();
    is.clear();
    is.seekg(0);
  }
  tools::Silenced_cerr quiet;
  const auto np = CGAL::parameters::verbose(false);
  try {
    if(format == "ply") return CGAL::IO::read_PLY(is, in.points, in.polygons, np);
    if(format == "off") return CGAL::IO::read_OFF(is, in.points, in.polygons, np);
    if(format == "stl") return CGAL::IO::read_STL(is, in.points, in.polygons, np);
    return CGAL::IO::read_OBJ(is, in.points, in.polygons, np);
  } catch(const std::exception&) {
    return false;
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  tools::Input_mesh in;
  if(!read_soup(bytes, in)) return 0;
  // Small inputs only: the target looks for crashes, not for slow large meshes.
  if(in.points.size() > 2000 || in.polygons.size() > 2000) return 0;
  for(const auto& p : in.polygons)
    if(p.size() > 64) return 0;
  try {
    std::vector<std::array<std::size_t, 3>> triangles = tools::triangulate_soup(in, "input");
    tools::build_mesh(in, triangles, "input");
    auto labels = in.mesh.add_property_map<tools::Mesh::Face_index, std::size_t>("f:label", 0).first;
    namespace P = CGAL_ext::parameters;
    const std::size_t parts =
        CGAL_ext::poisson_segmentation(in.mesh, labels, P::voxel_resolution(16) | P::memory_limit(2e8));
    for(auto f : in.mesh.faces())
      if(labels[f] >= parts) __builtin_trap(); // labels must be 0..parts-1
  } catch(const CGAL_ext::Invalid_input_error&) {
  } catch(const std::runtime_error&) {
  }
  return 0;
}
