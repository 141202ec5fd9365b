// SPDX-License-Identifier: GPL-3.0-or-later
// Built against the installed package: segments MESH (the installed tool writes its generated
// torso with five limbs) through a Surface_mesh and checks the part count, so a broken install
// fails loudly.   uses_cgal_ext MESH PARTS
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>
#include <string>

int main(int argc, char** argv)
{
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  Mesh mesh;
  if(argc != 3 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
    std::cerr << "usage: uses_cgal_ext MESH PARTS (a mesh CGAL reads)\n";
    return 2;
  }
  auto labels = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:label", 0).first;
  const std::size_t parts = CGAL_ext::poisson_segmentation(mesh, labels);
  std::cout << "outside project: " << mesh.number_of_faces() << " faces, " << parts << " parts\n";
  return parts == std::stoul(argv[2]) ? 0 : 1;
}
