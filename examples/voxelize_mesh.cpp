// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1, voxelization: the three voxelizers side by side on one mesh, with voxel statistics
// and where they disagree.
//
//   voxelize_mesh [MESH] [RESOLUTION]     (default: CGAL's elephant, 64)

#include <CGAL_ext/voxelize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace P = CGAL_ext::parameters;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH;
  const int resolution = argc > 2 ? std::stoi(argv[2]) : CGAL_ext::defaults::voxel_resolution;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty() || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "voxelize_mesh: cannot read a triangle mesh from " << path << '\n';
    return 1;
  }
  std::cout << path << ": " << mesh.number_of_faces() << " faces, closed: " << std::boolalpha
            << CGAL::is_closed(mesh) << "\n\n";

  const std::pair<const char*, CGAL_ext::Voxelizer> methods[] = {
      {"ray parity (AABB tree)", CGAL_ext::Voxelizer::AABB_RAY_PARITY},
      {"Z-buffer (paper, Eq. 5)", CGAL_ext::Voxelizer::Z_BUFFER},
      {"Side_of_triangle_mesh", CGAL_ext::Voxelizer::SIDE_OF_TRIANGLE_MESH}};
  std::vector<CGAL_ext::Voxel_grid> grids;
  std::cout << std::left << std::setw(26) << "voxelizer" << std::right << std::setw(12) << "inside" << std::setw(10)
            << "fill %" << std::setw(14) << "volume" << std::setw(12) << "ms" << '\n';
  for(const auto& m : methods) {
    const auto start = std::chrono::steady_clock::now();
    grids.push_back(CGAL_ext::voxelize(mesh, P::experimental::voxelizer(m.second) | P::voxel_resolution(resolution)));
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const auto& g = grids.back();
    std::cout << std::left << std::setw(26) << m.first << std::right << std::setw(12) << g.number_of_inside_voxels()
              << std::setw(10) << std::fixed << std::setprecision(2)
              << 100.0 * g.number_of_inside_voxels() / g.number_of_voxels() << std::setw(14) << std::setprecision(6)
              << g.inside_volume() << std::setw(12) << std::setprecision(1) << ms << '\n';
  }
  const auto& g = grids[0];
  std::cout << std::defaultfloat << std::setprecision(6) << "\ngrid " << g.size(0) << " x " << g.size(1) << " x " << g.size(2) << ", voxel size " << g.voxel_size()
            << '\n';
  auto differ = [&](const CGAL_ext::Voxel_grid& a, const CGAL_ext::Voxel_grid& b) {
    std::size_t only_a = 0, only_b = 0;
    for(std::size_t v = 0; v < a.number_of_voxels(); ++v) {
      only_a += a.is_inside(v) && !b.is_inside(v);
      only_b += b.is_inside(v) && !a.is_inside(v);
    }
    return std::make_pair(only_a, only_b);
  };
  const auto ro = differ(grids[0], grids[2]);
  const auto rz = differ(grids[0], grids[1]);
  std::cout << "ray parity vs Side_of_triangle_mesh: " << ro.first << " + " << ro.second << " voxels differ\n"
            << "Z-buffer fills " << rz.second << " voxels that are outside (concavities no axis sees), misses "
            << rz.first << '\n';
  return 0;
}
