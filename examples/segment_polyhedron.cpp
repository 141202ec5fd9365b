// SPDX-License-Identifier: GPL-3.0-or-later
// The same call on a CGAL::Polyhedron_3: the package takes any BGL face graph. A Polyhedron has
// no built-in indices, so the faces' labels go into a std::map through a property map adaptor
// (the package builds the face and vertex indices it needs itself).
//
//   segment_polyhedron [MESH]      (default: CGAL's elephant)

#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include <iostream>
#include <map>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using Face = boost::graph_traits<Polyhedron>::face_descriptor;

int main(int argc, char** argv)
{
  Polyhedron polyhedron;
  if(!CGAL::IO::read_polygon_mesh(argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH, polyhedron)) {
    std::cerr << "cannot read the mesh\n";
    return 1;
  }
  std::map<Face, std::size_t> label_of;
  const std::size_t parts = CGAL_ext::poisson_segmentation(polyhedron, boost::make_assoc_property_map(label_of));

  std::vector<std::size_t> faces_per_part(parts, 0);
  for(Face f : faces(polyhedron)) ++faces_per_part[label_of[f]];
  std::cout << "Polyhedron_3: " << polyhedron.size_of_facets() << " faces, " << parts << " parts:";
  for(std::size_t n : faces_per_part) std::cout << ' ' << n;
  std::cout << '\n';
  return 0;
}
