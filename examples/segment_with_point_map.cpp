// SPDX-License-Identifier: GPL-3.0-or-later
// The mesh's connectivity with other points: a Surface_mesh segmented through a custom
// `vertex_point_map`, here a deformed copy of its points (stretched 3x along its longest axis)
// kept in a property map, the mesh's own points untouched. The same faces get different parts,
// since the signature is computed on the deformed shape.
//
//   segment_with_point_map [MESH]      (default: CGAL's elephant)

#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iostream>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH, mesh)) {
    std::cerr << "cannot read the mesh\n";
    return 1;
  }
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  int longest = 0;
  for(int a = 1; a < 3; ++a)
    if(box.max(a) - box.min(a) > box.max(longest) - box.min(longest)) longest = a;

  auto deformed = mesh.add_property_map<Mesh::Vertex_index, Point>("v:deformed").first;
  for(auto v : mesh.vertices()) {
    double c[3] = {mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()};
    c[longest] *= 3;
    deformed[v] = Point(c[0], c[1], c[2]);
  }

  auto as_is = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:as_is", 0).first;
  auto stretched = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:stretched", 0).first;
  const std::size_t parts_as_is = CGAL_ext::poisson_segmentation(mesh, as_is);
  const std::size_t parts_stretched =
      CGAL_ext::poisson_segmentation(mesh, stretched, CGAL::parameters::vertex_point_map(deformed));

  std::size_t changed = 0;
  for(auto f : mesh.faces()) changed += as_is[f] != stretched[f];
  std::cout << "as is: " << parts_as_is << " parts; stretched 3x along axis " << longest << " through a vertex_point_map: "
            << parts_stretched << " parts; " << changed << " of " << mesh.number_of_faces() << " faces changed label\n";
  return 0;
}
