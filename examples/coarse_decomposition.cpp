// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 4 alone, the recursive binary decomposition (paper Table 1), with every pass of its loop
// printed: far face, peak face, path length, Otsu's split, w_diff, and what came of it.
//
//   coarse_decomposition [MESH] [paper|all-branches]     (default: CGAL's elephant, all-branches)

#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <iomanip>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace P = CGAL_ext::parameters;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : CGAL_EXT_DEFAULT_MESH;
  const bool paper = argc > 2 && std::string(argv[2]) == "paper";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
    std::cerr << "coarse_decomposition: cannot read " << path << '\n';
    return 1;
  }
  auto part = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:part", 0).first;
  std::vector<CGAL_ext::Decomposition_step> log;
  // The coarse stage: no refinement, no merging of small parts.
  const std::size_t parts = CGAL_ext::poisson_segmentation(
      mesh, part,
      P::decomposition_strategy(paper ? CGAL_ext::Decomposition_strategy::PAPER : CGAL_ext::Decomposition_strategy::ALL_BRANCHES) |
          P::refine_boundaries(false) | P::experimental::min_part_size(0.0) | P::decomposition_log(&log));

  std::cout << path << ": " << mesh.number_of_faces() << " faces, strategy " << (paper ? "paper" : "all-branches")
            << ", core face " << (log.empty() ? 0 : log.front().core_face) << "\n\n"
            << " pass   far  peak  path   N1     w1        w2     w_diff  outcome\n";
  for(std::size_t i = 0; i < log.size(); ++i) {
    const auto& s = log[i];
    std::cout << std::setw(5) << i + 1 << std::setw(6) << s.far_face << std::setw(6) << s.peak_face << std::setw(6)
              << s.path_length << std::setw(5) << s.high_count << std::scientific << std::setprecision(2)
              << std::setw(10) << s.w1 << std::setw(10) << s.w2 << std::fixed << std::setprecision(3) << std::setw(8)
              << s.w_diff << "  ";
    if(s.cut && s.extends_part) std::cout << "extends part " << s.extends_part << " by " << s.part_faces << " faces";
    else if(s.cut) std::cout << "new part of " << s.part_faces << " faces";
    else std::cout << "kept (" << s.reason << ")";
    std::cout << '\n';
  }
  std::cout << '\n' << parts << " parts before refinement\n";
  return 0;
}
