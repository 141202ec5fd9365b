// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: bytes as a mesh file (OFF, OBJ, PLY or STL, told by its first bytes, or
// any of them gzip-compressed),
// through the tool's reader and repairs, then poisson_segmentation() on a small grid. Any
// outcome but a result or a documented exception (a crash, a sanitizer report, a hang) is a bug.

#include <tools/gzip_file.h>
#include <tools/input_mesh.h>
#include <tools/mesh_readers.h>

#include <CGAL_ext/poisson_segmentation.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace {

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

// The format as the first bytes tell it; then read exactly as the tool reads a file.
bool read_soup(const std::string& bytes, tools::Input_mesh& in)
{
  const std::string format = starts_with(bytes, "ply")                                        ? "ply"
                             : bytes.find("OFF") < 8                                          ? "off"
                             : starts_with(bytes, "solid") || (!bytes.empty() && bytes[0] == '\0') ? "stl"
                                                                                              : "obj";
  std::istringstream is(bytes);
  return tools::read_polygon_soup(is, format, bytes.size(), in.points, in.polygons).empty();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::string bytes(reinterpret_cast<const char*>(data), size);
  // Gzip data is decompressed first, as the tool does for a .gz file (with a small limit).
  if(tools::has_gzip_magic(bytes)) {
    try {
      bytes = tools::gunzip(bytes, 1 << 20);
    } catch(const std::runtime_error&) {
      return 0;
    }
  }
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
    // Two grids, on one thread: the consensus's vote is covered at a fraction of five grids' cost
    // (five ran 30 times fewer inputs per second).
    const std::size_t parts = CGAL_ext::poisson_segmentation(
        in.mesh, labels, P::voxel_resolution(16) | P::memory_limit(2e8) | P::consensus_grids(2) | P::threads(1));
    for(auto f : in.mesh.faces())
      if(labels[f] >= parts) __builtin_trap(); // labels must be 0..parts-1
  } catch(const CGAL_ext::Invalid_input_error&) {
  } catch(const std::runtime_error&) {
  }
  return 0;
}
