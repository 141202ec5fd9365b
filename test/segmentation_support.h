// SPDX-License-Identifier: GPL-3.0-or-later
// Segmenting a copy of a test mesh, for the test files of the segmentation stages.

#ifndef CGAL_EXT_TEST_SEGMENTATION_SUPPORT_H
#define CGAL_EXT_TEST_SEGMENTATION_SUPPORT_H

#include "test_support.h"

#include <CGAL_ext/poisson_segmentation.h>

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

} // namespace test_support

#endif // CGAL_EXT_TEST_SEGMENTATION_SUPPORT_H
