// SPDX-License-Identifier: GPL-3.0-or-later
// The whole method in one call, the way a CGAL user writes it.
//
//   poisson_segmentation [MESH]      (default: CGAL's elephant)

#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH, mesh)) return 1;

  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  const std::size_t parts = CGAL_ext::poisson_segmentation(mesh, part);

  std::vector<std::size_t> faces_per_part(parts, 0);
  for(auto f : mesh.faces()) ++faces_per_part[part[f]];
  std::cout << parts << " parts; faces per part (0 is the main part):";
  for(std::size_t n : faces_per_part) std::cout << ' ' << n;
  std::cout << '\n';
  return 0;
}
