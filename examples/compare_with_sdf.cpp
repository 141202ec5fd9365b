// SPDX-License-Identifier: GPL-3.0-or-later
// The Poisson segmentation and CGAL's Shape Diameter Function segmentation on one mesh, side by
// side: time and number of parts, and how much the two agree (1 - Rand index).
//
//   compare_with_sdf [MESH]      (default: CGAL's elephant)

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/mesh_segmentation.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty() || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "compare_with_sdf: cannot read a triangle mesh from " << path << '\n';
    return 1;
  }
  using clock = std::chrono::steady_clock;
  auto poisson = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:poisson", 0).first;
  auto start = clock::now();
  const std::size_t poisson_parts = CGAL_ext::poisson_segmentation(mesh, poisson);
  const double poisson_seconds = std::chrono::duration<double>(clock::now() - start).count();

  auto sdf = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:sdf", 0).first;
  start = clock::now();
  const std::size_t sdf_parts = CGAL::segmentation_via_sdf_values(mesh, sdf); // CGAL's defaults
  const double sdf_seconds = std::chrono::duration<double>(clock::now() - start).count();

  std::vector<std::size_t> a, b;
  for(auto f : mesh.faces()) {
    a.push_back(poisson[f]);
    b.push_back(sdf[f]);
  }
  std::cout << path << ": " << mesh.number_of_faces() << " faces\n\n"
            << std::left << std::setw(34) << "method" << std::right << std::setw(8) << "parts" << std::setw(12)
            << "seconds" << '\n'
            << std::left << std::setw(34) << "Poisson (CGAL_ext, defaults)" << std::right << std::setw(8) << poisson_parts
            << std::setw(12) << std::setprecision(3) << poisson_seconds << '\n'
            << std::left << std::setw(34) << "SDF (CGAL, defaults)" << std::right << std::setw(8) << sdf_parts
            << std::setw(12) << sdf_seconds << "\n\n"
            << "SDF takes " << std::setprecision(3) << sdf_seconds / poisson_seconds << " times as long; "
            << "1 - Rand index between the two: " << CGAL_ext::rand_index_error(a, b) << '\n';
  return 0;
}
