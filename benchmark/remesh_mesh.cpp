// SPDX-License-Identifier: GPL-3.0-or-later
// remesh_mesh: a remeshed copy of a mesh for the stability benchmark (CGAL's isotropic remeshing
// to another face count), with, per new face, the original face nearest its centroid, so that
// labels can be compared face by face; or a copy subdivided by Loop's scheme (CGAL's
// Subdivision_method_3: four times the faces) for the size-scaling benchmark.
//
//   remesh_mesh IN.off OUT.off MAP.txt [EDGE_FACTOR]   (target edge length = factor x mean, 1.3)
//   remesh_mesh --subdivide IN OUT.off|OUT.ply      (a .ply is written binary)

#include <CGAL_ext/Poisson_segmentation/internal/aabb_tree.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/stitch_borders.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  if(argc == 4 && std::string(argv[1]) == "--subdivide") {
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(argv[2], mesh) || !CGAL::is_triangle_mesh(mesh)) {
      std::cerr << "remesh_mesh: cannot read " << argv[2] << " as a triangle mesh\n";
      return 1;
    }
    // Scans glue their pieces by position (vertices at one place, separate in the file): the
    // subdivision would pull such seams apart.
    PMP::stitch_borders(mesh);
    const std::size_t before = mesh.number_of_faces();
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
    if(!CGAL::IO::write_polygon_mesh(argv[3], mesh, CGAL::parameters::stream_precision(17))) {
      std::cerr << "remesh_mesh: cannot write " << argv[3] << "\n";
      return 1;
    }
    std::cout << before << " faces -> " << mesh.number_of_faces() << '\n';
    return 0;
  }
  if(argc < 4) {
    std::cerr << "usage: remesh_mesh IN.off OUT.off MAP.txt [EDGE_FACTOR]\n       remesh_mesh --subdivide IN OUT.off|OUT.ply\n";
    return 2;
  }
  Mesh original;
  if(!CGAL::IO::read_polygon_mesh(argv[1], original) || !CGAL::is_triangle_mesh(original)) {
    std::cerr << "remesh_mesh: cannot read " << argv[1] << " as a triangle mesh\n";
    return 1;
  }
  const double factor = argc > 4 ? std::stod(argv[4]) : 1.3;
  double length = 0;
  for(auto e : original.edges()) length += std::sqrt(CGAL::to_double(
                                      CGAL::squared_distance(original.point(original.vertex(e, 0)), original.point(original.vertex(e, 1)))));
  length /= original.number_of_edges();
  Mesh remeshed = original;
  PMP::isotropic_remeshing(faces(remeshed), factor * length, remeshed, CGAL::parameters::number_of_iterations(3));
  remeshed.collect_garbage();

  using Primitive = CGAL::AABB_face_graph_triangle_primitive<Mesh>;
  using Tree = CGAL::AABB_tree<CGAL_ext::internal::AABB_traits<Kernel, Primitive>>;
  const Tree tree(faces(original).first, faces(original).second, original);
  std::ofstream map(argv[3]);
  for(auto f : remeshed.faces()) {
    const auto h = remeshed.halfedge(f);
    const auto centroid = CGAL::centroid(remeshed.point(remeshed.source(h)), remeshed.point(remeshed.target(h)),
                                         remeshed.point(remeshed.target(remeshed.next(h))));
    map << tree.closest_point_and_primitive(centroid).second.idx() << '\n';
  }
  if(!CGAL::IO::write_polygon_mesh(argv[2], remeshed, CGAL::parameters::stream_precision(17)) || !map) {
    std::cerr << "remesh_mesh: cannot write the outputs\n";
    return 1;
  }
  std::cout << original.number_of_faces() << " faces -> " << remeshed.number_of_faces() << '\n';
  return 0;
}
