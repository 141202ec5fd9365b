// SPDX-License-Identifier: GPL-3.0-or-later
// Segmenting a copy of a test mesh, the dual graph as the engine builds it, and the measure of
// a boundary, for the test files of the segmentation stages.

#ifndef CGAL_EXT_TEST_SEGMENTATION_SUPPORT_H
#define CGAL_EXT_TEST_SEGMENTATION_SUPPORT_H

#include "test_support.h"

#include <CGAL_ext/poisson_segmentation.h>

#include <utility>
#include <vector>

namespace test_support {

// The labels poisson_segmentation() gives a copy of `m`, in face order; the part count in `parts`.
template <typename NP>
std::vector<std::size_t> segment(const Mesh& m, const NP& np, std::size_t* parts = nullptr)
{
  Mesh copy = m;
  auto labels = copy.add_property_map<Mesh::Face_index, std::size_t>("f:label", 0).first;
  const std::size_t k = CGAL_ext::poisson_segmentation(copy, labels, np);
  if(parts) *parts = k;
  std::vector<std::size_t> result;
  for(auto f : copy.faces()) result.push_back(labels[f]);
  return result;
}

inline std::vector<std::size_t> segment(const Mesh& m, std::size_t* parts = nullptr)
{
  return segment(m, CGAL::parameters::default_values(), parts);
}

// The dual graph as the engine builds it for the named parameters `np`.
template <typename NamedParameters>
CGAL_ext::internal::Dual_graph dual_graph_for(const Mesh& m, const CGAL_ext::internal::Mesh_geometry& geometry,
                                              const NamedParameters& np)
{
  return CGAL_ext::internal::build_dual_graph(m, geometry, np, CGAL_ext::internal::read_segmentation_settings(np).dual_graph);
}

inline std::vector<std::size_t> known_labels(const tools::Triangle_soup& soup)
{
  return std::vector<std::size_t>(soup.labels.begin(), soup.labels.end());
}

// Boundary between labels: total shared-edge length and mean signed crease measure
// (+(1 - cos) on concave edges, -(1 - cos) on convex ones).
inline std::pair<double, double> boundary_measure(const CGAL_ext::internal::Dual_graph& d, const std::vector<std::size_t>& label)
{
  double length = 0, crease = 0;
  std::size_t edges = 0;
  for(std::size_t f = 0; f < d.number_of_faces(); ++f)
    d.for_each_neighbour(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge& e) {
      if(g < f || label[f] == label[g]) return;
      length += e.shared_edge_length;
      crease += (e.concave ? 1 : -1) * (1 - e.cos_angle);
      ++edges;
    });
  return {length, edges ? crease / edges : 0.0};
}

} // namespace test_support

#endif // CGAL_EXT_TEST_SEGMENTATION_SUPPORT_H
