// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's baseline (Gorelick et al. 2004, paper Fig. 7): the main part is where the
// signature reaches a fixed fraction of its maximum; the rest falls apart into the parts.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_GORELICK_DECOMPOSITION_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_GORELICK_DECOMPOSITION_H

#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>

#include <cstddef>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// Labels the faces with `in_component[f]`: 0 for the main part (signature at least `fraction`
/// of the component's maximum), 1, 2, ... for the connected pieces of the rest, in order of
/// their smallest face index; -1 outside the component. Returns the number of labels.
inline std::size_t gorelick_decomposition(const Dual_graph& d, const std::vector<double>& signature,
                                          const std::vector<char>& in_component, double fraction,
                                          std::vector<int>& label)
{
  const std::size_t n = d.number_of_faces();
  double max_signature = 0;
  for(std::size_t f = 0; f < n; ++f)
    if(in_component[f]) max_signature = (std::max)(max_signature, signature[f]);
  std::vector<char> low(n, 0);
  for(std::size_t f = 0; f < n; ++f) low[f] = in_component[f] && signature[f] < fraction * max_signature;
  std::vector<int> piece;
  const std::size_t pieces = dual_connected_components(d, piece, low);
  label.assign(n, -1);
  for(std::size_t f = 0; f < n; ++f)
    if(in_component[f]) label[f] = low[f] ? piece[f] + 1 : 0;
  return pieces + 1;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_GORELICK_DECOMPOSITION_H
