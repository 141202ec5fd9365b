// SPDX-License-Identifier: GPL-3.0-or-later
// After the decomposition and again after the refinement: parts too small are merged into a
// neighbour, and every label is made connected.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PART_MERGING_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PART_MERGING_H

#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The label, among the `number_of_labels` ones, that shares the most dual edges with the
/// faces `f` where `in_region(f)` (the lowest on ties), or `fallback` when the region has no
/// labelled neighbour.
template <typename InRegion>
int label_sharing_most_edges(const Dual_graph& d, const std::vector<int>& label, const InRegion& in_region,
                             std::size_t number_of_labels, int fallback)
{
  std::vector<std::size_t> shared(number_of_labels, 0);
  for(std::size_t f = 0; f < label.size(); ++f) {
    if(!in_region(f)) continue;
    d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
      if(label[g] >= 0 && !in_region(g)) ++shared[label[g]];
    });
  }
  int best = fallback;
  std::size_t most = 0;
  for(std::size_t l = 0; l < shared.size(); ++l)
    if(shared[l] > most) {
      most = shared[l];
      best = static_cast<int>(l);
    }
  return best;
}

/// Merges every part (label >= 1) with fewer than `min_faces` faces into the neighbouring part
/// with which it shares the most dual edges (the main part on ties or when isolated), then
/// renumbers the labels densely in their original order. Returns the number of labels; with
/// `renumbered`, also the new label of every old one that kept its faces (-1 for the others).
inline std::size_t merge_small_parts(const Dual_graph& d, std::vector<int>& label, std::size_t min_faces,
                                     std::vector<int>* renumbered = nullptr)
{
  int max_label = -1;
  for(int l : label) max_label = (std::max)(max_label, l);
  if(renumbered) {
    renumbered->resize(max_label + 1);
    for(int l = 0; l <= max_label; ++l) (*renumbered)[l] = l;
  }
  if(max_label < 1) return max_label + 1;
  std::vector<std::size_t> size(max_label + 1, 0);
  for(;;) {
    std::fill(size.begin(), size.end(), 0);
    for(int l : label)
      if(l >= 0) ++size[l];
    // The smallest part under the bound first, so that merges cascade deterministically.
    int victim = -1;
    for(int l = 1; l <= max_label; ++l)
      if(size[l] > 0 && size[l] < min_faces && (victim < 0 || size[l] < size[victim])) victim = l;
    if(victim < 0) break;
    const int target = label_sharing_most_edges(
        d, label, [&](std::size_t f) { return label[f] == victim; }, size.size(), 0);
    for(int& l : label)
      if(l == victim) l = target;
  }
  std::vector<int> renumber(max_label + 1, -1);
  int next = 0;
  for(int l = 0; l <= max_label; ++l)
    if(size[l] > 0 || l == 0) renumber[l] = next++;
  for(int& l : label)
    if(l >= 0) l = renumber[l];
  if(renumbered)
    for(int l = 0; l <= max_label; ++l) (*renumbered)[l] = size[l] > 0 || l == 0 ? renumber[l] : -1;
  return static_cast<std::size_t>(next);
}

/// Keeps each label's largest connected piece (the main part's too); every smaller piece joins
/// the neighbouring label with which it shares the most dual edges. Labels stay as they are
/// otherwise (a label can vanish: call `merge_small_parts` to renumber).
inline void keep_parts_connected(const Dual_graph& d, std::vector<int>& label)
{
  const std::size_t n = d.number_of_faces();
  std::vector<int> piece(n, -1);
  std::vector<std::size_t> piece_size;
  std::vector<int> piece_label;
  std::vector<std::size_t> stack;
  for(std::size_t s = 0; s < n; ++s) {
    if(label[s] < 0 || piece[s] >= 0) continue;
    const int id = static_cast<int>(piece_size.size());
    piece_size.push_back(0);
    piece_label.push_back(label[s]);
    piece[s] = id;
    stack.push_back(s);
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      ++piece_size[id];
      d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
        if(piece[g] < 0 && label[g] == label[s]) {
          piece[g] = id;
          stack.push_back(g);
        }
      });
    }
  }
  // The largest piece of each label (the first on ties) keeps it.
  std::vector<int> keeper;
  for(std::size_t i = 0; i < piece_size.size(); ++i) {
    const int l = piece_label[i];
    if(static_cast<int>(keeper.size()) <= l) keeper.resize(l + 1, -1);
    if(keeper[l] < 0 || piece_size[i] > piece_size[keeper[l]]) keeper[l] = static_cast<int>(i);
  }
  for(std::size_t i = 0; i < piece_size.size(); ++i) {
    if(keeper[piece_label[i]] == static_cast<int>(i)) continue;
    const int id = static_cast<int>(i);
    const int target = label_sharing_most_edges(
        d, label, [&](std::size_t f) { return piece[f] == id; }, keeper.size(), piece_label[i]);
    for(std::size_t f = 0; f < n; ++f)
      if(piece[f] == id) {
        label[f] = target;
        piece[f] = keeper[target] >= 0 ? keeper[target] : piece[f];
      }
  }
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PART_MERGING_H
