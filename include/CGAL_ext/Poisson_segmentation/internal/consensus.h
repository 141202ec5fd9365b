// SPDX-License-Identifier: GPL-3.0-or-later
// Segmentations on several grids, one answer: each grid's decisions (Otsu's split, the exit
// test, the stump rule) can flip on a small change of the geometry, so the labels kept are those
// of the grid whose segmentation agrees best with all the others' (the medoid). `segment_mesh`
// chooses between the vote and one grid.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_CONSENSUS_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_CONSENSUS_H

#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>
#include <CGAL_ext/Poisson_segmentation/internal/parallel.h>
#include <CGAL_ext/Poisson_segmentation/internal/reporting.h>
#include <CGAL_ext/Poisson_segmentation/internal/segmentation_engine.h>
#include <CGAL_ext/Poisson_segmentation/internal/signature_engine.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <exception>
#include <memory>
#include <numeric>
#include <sstream>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The resolutions of `grids` grids around `resolution`, the given one first, then by distance
/// from it, lower first: steps of 1/16 of it (at least one voxel), as 64, 60, 68, 56, 72.
inline std::vector<int> consensus_resolutions(int resolution, int grids)
{
  const int step = (std::max)(1, static_cast<int>(std::lround(resolution / 16.0)));
  std::vector<int> r = {resolution};
  for(int k = 1; static_cast<int>(r.size()) < grids; ++k) {
    if(resolution - k * step >= 2) r.push_back(resolution - k * step);
    if(static_cast<int>(r.size()) < grids) r.push_back(resolution + k * step);
  }
  return r;
}

/// 1 - Rand index between two labelings of the same faces, each pair of surface points counted
/// by the product of their areas (so that a finer triangulation of a region does not weigh more).
inline double labeling_disagreement(const std::vector<int>& a, const std::vector<int>& b, const std::vector<double>& area)
{
  const int ka = a.empty() ? 0 : *std::max_element(a.begin(), a.end()) + 1;
  const int kb = b.empty() ? 0 : *std::max_element(b.begin(), b.end()) + 1;
  std::vector<double> in_a(ka, 0.0), in_b(kb, 0.0), in_both(static_cast<std::size_t>(ka) * kb, 0.0);
  double total = 0;
  for(std::size_t f = 0; f < a.size(); ++f) {
    in_a[a[f]] += area[f];
    in_b[b[f]] += area[f];
    in_both[static_cast<std::size_t>(a[f]) * kb + b[f]] += area[f];
    total += area[f];
  }
  if(!(total > 0)) return 0;
  double together_a = 0, together_b = 0, together_both = 0;
  for(double x : in_a) together_a += x * x;
  for(double x : in_b) together_b += x * x;
  for(double x : in_both) together_both += x * x;
  // Pairs together in one labeling and apart in the other.
  return (together_a + together_b - 2 * together_both) / (total * total);
}

/// The labeling with the least total disagreement with the others (the first on ties), and
/// the mean disagreement over all pairs in `spread` when given.
inline std::size_t medoid_labeling(const std::vector<std::vector<int>>& labelings, const std::vector<double>& area,
                                   double* spread = nullptr)
{
  const std::size_t k = labelings.size();
  std::vector<double> cost(k, 0.0);
  double sum = 0;
  for(std::size_t i = 0; i < k; ++i)
    for(std::size_t j = i + 1; j < k; ++j) {
      const double d = labeling_disagreement(labelings[i], labelings[j], area);
      cost[i] += d;
      cost[j] += d;
      sum += d;
    }
  if(spread) *spread = k > 1 ? sum / (0.5 * k * (k - 1)) : 0.0;
  return static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
}

/// Per label of `labels`, how many of `labelings` have a part that matches it: an area Jaccard
/// index |P & Q| / |P | Q| of at least 1/2 (at most two parts can match one that way, and then
/// only at exactly 1/2; either counts once).
inline std::vector<int> part_support(const std::vector<int>& labels, const std::vector<std::vector<int>>& labelings,
                                     const std::vector<double>& area)
{
  const int k = labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
  std::vector<int> support(k, 0);
  for(const std::vector<int>& other : labelings) {
    const int ko = other.empty() ? 0 : *std::max_element(other.begin(), other.end()) + 1;
    std::vector<double> in_a(k, 0.0), in_b(ko, 0.0), in_both(static_cast<std::size_t>(k) * ko, 0.0);
    for(std::size_t f = 0; f < labels.size(); ++f) {
      in_a[labels[f]] += area[f];
      in_b[other[f]] += area[f];
      in_both[static_cast<std::size_t>(labels[f]) * ko + other[f]] += area[f];
    }
    for(int l = 0; l < k; ++l)
      for(int m = 0; m < ko; ++m) {
        const double both = in_both[static_cast<std::size_t>(l) * ko + m];
        if(both > 0 && 2 * both >= in_a[l] + in_b[m] - both) {
          ++support[l];
          break;
        }
      }
  }
  return support;
}

/// `label` with every part deeper than `depth` replaced by its ancestor at `depth` (`hierarchy`
/// by label, parents before children, as `segment_components` numbers them).
inline std::vector<int> labels_at_depth(const std::vector<int>& label, const std::vector<Segmented_part>& hierarchy,
                                        int depth)
{
  std::vector<int> kept(hierarchy.size());
  for(std::size_t l = 0; l < hierarchy.size(); ++l)
    kept[l] = hierarchy[l].level <= depth ? static_cast<int>(l) : kept[static_cast<std::size_t>(hierarchy[l].parent)];
  std::vector<int> out(label.size());
  for(std::size_t f = 0; f < label.size(); ++f) out[f] = kept[static_cast<std::size_t>(label[f])];
  return out;
}

/// One grid's segmentation, with what it reports.
struct Grid_segmentation
{
  int resolution = 0;
  std::vector<int> label;
  Poisson_segmentation_statistics statistics;
  std::vector<Decomposition_step> log;
  std::vector<Segmented_part> hierarchy;
  Poisson_signature_result signature; ///< kept only when the chosen grid is segmented again
  std::exception_ptr failure;
};

/// The labels of `settings.consensus_grids` segmentations on grids around the requested
/// resolution: the medoid of those that succeeded. `main` receives the requested grid's
/// signature. The requested grid's failure is rethrown; another grid's (a resolution too
/// coarse for a thin shape, say) only takes it out of the vote. Statistics, log and hierarchy
/// are the chosen grid's, with the requested grid's signature statistics.
template <typename TriangleMesh, typename NamedParameters>
std::vector<int> consensus_segmentation(const TriangleMesh& tm, const Segmentation_settings& settings,
                                        const NamedParameters& np, Poisson_segmentation_statistics& stats,
                                        std::vector<Decomposition_step>* log, std::vector<Segmented_part>* hierarchy,
                                        Poisson_signature_result& main)
{
  const Signature_settings& signature_settings = settings.signature;
  const std::vector<int> resolutions = consensus_resolutions(signature_settings.resolution, settings.consensus_grids);
  std::vector<Grid_segmentation> grids(resolutions.size());
  // The grids vote on their labels at the strategy's default depth, whatever the depth asked
  // for: every depth then keeps the same grid, so that depth d refines depth d - 1 (a vote at
  // each depth kept different grids; on the first level's parts alone it scored 0.132 on the PSB
  // against 0.129). At another depth the chosen grid is segmented again.
  const int vote_depth = defaults::max_depth_for(settings.decomposition.strategy);
  const bool again = settings.max_depth != vote_depth;
  Segmentation_settings voting = settings;
  voting.max_depth = vote_depth;
  Segmentation_settings quiet = voting;
  quiet.verbose = false;
  const auto start = std::chrono::steady_clock::now();
  // The grids differ only in the signature: the mesh's geometry, read in the same frame by each,
  // and so its dual graph are the same for all of them.
  const auto geometry = std::make_shared<const Mesh_geometry>(signature_geometry(tm, np, signature_settings));
  const double seconds_geometry = seconds_since(start);
  const Dual_graph dual = build_dual_graph(tm, *geometry, np, settings.dual_graph);
  const double seconds_dual_graph = seconds_since(start) - seconds_geometry;
  // One grid per thread, each thread taking the next as it finishes one (the signature and the
  // decomposition are sequential), the finest first so that the threads end together. The
  // requested grid's signature is a task like the others' (computed before them, it ran alone
  // on one thread for a fifth of the time on meshes of a few thousand faces).
  std::vector<std::size_t> order(grids.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return resolutions[a] > resolutions[b]; });
  for_each_task(grids.size(), signature_settings.threads, [&](std::size_t task) {
    const std::size_t i = order[task];
    Grid_segmentation& g = grids[i];
    g.resolution = resolutions[i];
    try {
      Signature_settings one = signature_settings;
      one.resolution = g.resolution;
      one.threads = 1;
      one.verbose = i == 0 && signature_settings.verbose;
      Poisson_signature_result signature = signature_on_grid(tm, np, geometry, one, i == 0 ? seconds_geometry : 0);
      g.label = segment_components(tm, signature, i == 0 && !again ? voting : quiet, np, g.statistics, &g.log,
                                   &g.hierarchy, &dual);
      g.statistics.seconds_dual_graph += seconds_dual_graph;
      if(i == 0)
        main = std::move(signature);
      else if(again)
        g.signature = std::move(signature);
    } catch(...) {
      g.failure = std::current_exception();
    }
  });
  if(grids[0].failure) std::rethrow_exception(grids[0].failure);
  std::vector<std::size_t> voters;
  std::vector<std::vector<int>> labelings;
  for(std::size_t i = 0; i < grids.size(); ++i)
    if(!grids[i].failure) {
      voters.push_back(i);
      labelings.push_back(grids[i].label);
    }
  const std::vector<double> area = face_areas(*main.geometry);
  const std::size_t chosen = medoid_labeling(labelings, area);
  Grid_segmentation& g = grids[voters[chosen]];
  // The spread and a shallower answer's support are those of the grids' parts at its depth.
  if(settings.max_depth < vote_depth)
    for(std::size_t v = 0; v < voters.size(); ++v)
      labelings[v] = labels_at_depth(labelings[v], grids[voters[v]].hierarchy, settings.max_depth);
  if(again) {
    const Poisson_signature_result& signature = voters[chosen] == 0 ? main : g.signature;
    g.statistics = Poisson_segmentation_statistics();
    g.log.clear();
    g.label = segment_components(tm, signature, settings, np, g.statistics, &g.log, &g.hierarchy, &dual);
    g.statistics.seconds_dual_graph += seconds_dual_graph;
  }
  double spread = 0;
  medoid_labeling(labelings, area, &spread);
  const std::vector<int> support = part_support(g.label, labelings, area);
  for(Segmented_part& part : g.hierarchy) part.support = support[part.label];
  main.statistics.threads = signature_settings.threads;
  stats = g.statistics;
  stats.signature = main.statistics;
  stats.consensus_grids = voters.size();
  stats.consensus_resolution = g.resolution;
  stats.seconds_consensus = seconds_since(start);
  stats.consensus_spread = spread;
  std::ostringstream votes;
  for(std::size_t v = 0; v < voters.size(); ++v)
    votes << (v ? ", " : "") << grids[voters[v]].resolution << ": " << grids[voters[v]].statistics.parts;
  std::ostringstream supports;
  for(const Segmented_part& part : g.hierarchy) supports << (part.label ? " " : "") << part.support;
  Stage_reporter(settings.verbose)("consensus: ", voters.size(), " grids voted (resolution: parts ", votes.str(),
                                   "), the labels of resolution ", g.resolution, ", spread ", spread,
                                   ", support per part ", supports.str(), ", ", stats.seconds_consensus, " s");
  if(log) *log = std::move(g.log);
  if(hierarchy) *hierarchy = std::move(g.hierarchy);
  return std::move(g.label);
}

/// The labels of a whole mesh: the grids' consensus, or one grid's segmentation.
template <typename TriangleMesh, typename NamedParameters>
std::vector<int> segment_mesh(const TriangleMesh& tm, const Segmentation_settings& settings, const NamedParameters& np,
                              Poisson_segmentation_statistics& stats, std::vector<Decomposition_step>* log,
                              std::vector<Segmented_part>* hierarchy, Poisson_signature_result& r)
{
  if(settings.consensus_grids > 1 && settings.method == Segmentation_method::RECURSIVE_POISSON)
    return consensus_segmentation(tm, settings, np, stats, log, hierarchy, r);
  r = compute_poisson_signature(tm, np, settings.signature);
  stats.signature = r.statistics;
  stats.consensus_resolution = settings.signature.resolution;
  return segment_components(tm, r, settings, np, stats, log, hierarchy);
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_CONSENSUS_H
