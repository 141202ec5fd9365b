// SPDX-License-Identifier: GPL-3.0-or-later
// Built against the installed package: segments a generated torso with three limbs through a
// Surface_mesh and checks the part count, so a broken install fails loudly.
#include <CGAL_ext/Poisson_segmentation/generated_shapes.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>

int main()
{
  using Mesh = CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3>;
  Mesh mesh;
  CGAL_ext::make_articulated_shape_mesh(CGAL_ext::make_standard_articulated_shape(3)).to_mesh(mesh);
  auto labels = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:label", 0).first;
  const std::size_t parts = CGAL_ext::poisson_segmentation(mesh, labels);
  std::cout << "outside project: " << mesh.number_of_faces() << " faces, " << parts << " parts\n";
  return parts == 4 ? 0 : 1;
}
