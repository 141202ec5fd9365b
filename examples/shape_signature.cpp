// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3, the Poisson shape signature: computed into a Surface_mesh face property map and
// written as a PLY with one colour per face (blue: thin, red: thick), viewable in MeshLab.
//
//   shape_signature [MESH] [OUTPUT.ply]     (default: CGAL's elephant, signature.ply)

#include <CGAL_ext/Poisson_segmentation/colours.h>
#include <CGAL_ext/poisson_shape_signature.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Color = CGAL::IO::Color;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH;
  const std::string output = argc > 2 ? argv[2] : "signature.ply";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
    std::cerr << "shape_signature: cannot read " << path << '\n';
    return 1;
  }

  auto signature = mesh.add_property_map<Mesh::Face_index, double>("f:poisson_signature", 0.0).first;
  CGAL_ext::Poisson_signature_statistics stats;
  try {
    CGAL_ext::poisson_shape_signature(mesh, signature, CGAL_ext::parameters::statistics(&stats));
  } catch(const CGAL_ext::Invalid_input_error& e) {
    std::cerr << "shape_signature: " << e.what() << '\n';
    return 1;
  }

  double lo = signature[*mesh.faces().begin()], hi = lo;
  for(auto f : mesh.faces()) {
    lo = std::min(lo, signature[f]);
    hi = std::max(hi, signature[f]);
  }
  std::cout << path << ": " << mesh.number_of_faces() << " faces, " << stats.inside_voxels << " inside voxels, "
            << stats.solver_iterations << " solver iterations (residual " << stats.solver_relative_residual
            << "), signature in [" << lo << ", " << hi << "]\n";

  // CGAL's PLY writer stores a face property map named "f:color" as the faces' colours.
  auto colour = mesh.add_property_map<Mesh::Face_index, Color>("f:color").first;
  for(auto f : mesh.faces()) {
    const double t = hi > lo ? (signature[f] - lo) / (hi - lo) : 0.0;
    const auto c = CGAL_ext::heat_colour(t);
    colour[f] = Color(c[0], c[1], c[2]);
  }
  std::ofstream out(output);
  if(!out || !CGAL::IO::write_PLY(out, mesh)) {
    std::cerr << "shape_signature: cannot write " << output << '\n';
    return 1;
  }
  std::cout << "wrote " << output << '\n';
  return 0;
}
