// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 5, the graph-cut boundary refinement (paper Eq. 13-14): the same mesh before and after,
// with the length and the mean concavity of the cuts, and both written as coloured PLY files.
//
//   refine_boundaries [MESH]     (default: CGAL's elephant; writes coarse.ply and refined.ply)

#include <CGAL_ext/Poisson_segmentation/colours.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace P = CGAL_ext::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
    std::cerr << "refine_boundaries: cannot read " << path << '\n';
    return 1;
  }
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  auto colour = mesh.add_property_map<Mesh::Face_index, CGAL::IO::Color>("f:color").first;
  for(const bool refine : {false, true}) {
    CGAL_ext::Poisson_segmentation_statistics stats;
    const std::size_t parts =
        CGAL_ext::poisson_segmentation(mesh, part, P::refine_boundaries(refine) | P::segmentation_statistics(&stats));
    // The cut: edges between faces of different parts; its concavity, the signed angle there.
    double length = 0, concavity = 0;
    std::size_t edges = 0;
    for(auto e : mesh.edges()) {
      const auto h = mesh.halfedge(e);
      if(mesh.is_border(e) || part[mesh.face(h)] == part[mesh.face(mesh.opposite(h))]) continue;
      const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)))));
      const auto n1 = PMP::compute_face_normal(mesh.face(h), mesh), n2 = PMP::compute_face_normal(mesh.face(mesh.opposite(h)), mesh);
      const auto to_other = mesh.point(mesh.target(mesh.next(mesh.opposite(h)))) - mesh.point(mesh.source(h));
      const bool concave = CGAL::scalar_product(n1, to_other) > 0;
      concavity += (concave ? 1 : -1) * (1 - CGAL::scalar_product(n1, n2));
      length += l;
      ++edges;
    }
    std::cout << (refine ? "refined: " : "coarse:  ") << parts << " parts, cut length " << length << ", mean signed crease "
              << (edges ? concavity / edges : 0) << " (positive: concave)";
    if(refine) {
      std::size_t moved = 0;
      for(const auto& r : stats.refinements) moved += r.moved_to_part + r.moved_to_main;
      std::cout << ", " << moved << " faces moved in " << stats.refinements.size() << " bands";
    }
    std::cout << '\n';
    for(auto f : mesh.faces()) {
      const auto c = CGAL_ext::label_colour(part[f]);
      colour[f] = CGAL::IO::Color(c[0], c[1], c[2]);
    }
    std::ofstream out(refine ? "refined.ply" : "coarse.ply");
    CGAL::IO::write_PLY(out, mesh);
  }
  std::cout << "wrote coarse.ply and refined.ply\n";
  return 0;
}
