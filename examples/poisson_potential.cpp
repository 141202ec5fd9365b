// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 1 and 2 seen from inside: voxelize, solve Delta U = -1, and write the inside voxels
// of the half x <= middle as cubes coloured by U (a cut-away), deep blue at the surface to red
// at the deepest voxel.
//
//   poisson_potential [MESH] [OUTPUT.ply] [RESOLUTION]   (default: CGAL's elephant, potential.ply, 64)

#include <CGAL_ext/Poisson_segmentation/colours.h>
#include <CGAL_ext/Poisson_segmentation/poisson_solver.h>
#include <CGAL_ext/voxelize.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <array>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH;
  const std::string output = argc > 2 ? argv[2] : "potential.ply";
  const int resolution = argc > 3 ? std::stoi(argv[3]) : CGAL_ext::defaults::voxel_resolution;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh)) {
    std::cerr << "cannot read " << path << '\n';
    return 1;
  }
  namespace P = CGAL_ext::parameters;
  const CGAL_ext::Voxel_grid grid = CGAL_ext::voxelize(mesh, P::voxel_resolution(resolution));
  const CGAL_ext::Poisson_solution u = CGAL_ext::solve_poisson(grid);

  // The kept voxels: inside, in the half x <= middle; a face of one is drawn where its
  // neighbour is not kept (the cut plane shows the interior).
  const int cut = grid.size(0) / 2;
  auto kept = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < grid.size(0) && j < grid.size(1) && k < grid.size(2) && i <= cut &&
           grid.is_inside(i, j, k);
  };
  std::vector<std::array<double, 3>> points;
  std::vector<std::pair<std::array<std::size_t, 4>, std::array<unsigned char, 3>>> quads;
  const double h = grid.voxel_size();
  for(int k = 0; k < grid.size(2); ++k)
    for(int j = 0; j < grid.size(1); ++j)
      for(int i = 0; i < grid.size(0); ++i) {
        if(!kept(i, j, k)) continue;
        const auto colour = CGAL_ext::heat_colour(u.potential[grid.index(i, j, k)] / u.max_potential);
        for(int axis = 0; axis < 3; ++axis)
          for(int side = 0; side < 2; ++side) {
            int n[3] = {i, j, k};
            n[axis] += side ? 1 : -1;
            if(kept(n[0], n[1], n[2])) continue;
            // The square of the voxel's boundary facing that neighbour, counterclockwise seen from outside.
            const int a = (axis + 1) % 3, b = (axis + 2) % 3;
            std::array<std::size_t, 4> q;
            for(int c = 0; c < 4; ++c) {
              const int da = (c == 1 || c == 2) ? 1 : 0, db = (c >= 2) ? 1 : 0;
              std::array<double, 3> p;
              const int idx[3] = {i, j, k};
              for(int d = 0; d < 3; ++d) p[d] = grid.origin()[d] + idx[d] * h;
              p[axis] += side * h;
              p[a] += (side ? da : db) * h;
              p[b] += (side ? db : da) * h;
              q[c] = points.size();
              points.push_back(p);
            }
            quads.emplace_back(q, colour);
          }
      }
  std::ofstream out(output);
  out << "ply\nformat ascii 1.0\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << quads.size()
      << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  for(const auto& p : points) out << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  for(const auto& q : quads)
    out << "4 " << q.first[0] << ' ' << q.first[1] << ' ' << q.first[2] << ' ' << q.first[3] << ' ' << int(q.second[0])
        << ' ' << int(q.second[1]) << ' ' << int(q.second[2]) << '\n';
  if(!out) {
    std::cerr << "cannot write " << output << '\n';
    return 1;
  }
  std::cout << grid.number_of_inside_voxels() << " inside voxels, max U " << u.max_potential << " (grid units), "
            << u.iterations << " iterations; wrote " << output << " (" << quads.size() << " squares)\n";
  return 0;
}
