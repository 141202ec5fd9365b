// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 4 (paper 5.1-5.3, Table 1): recursive binary decomposition along geodesic paths from
// the core face, split by Otsu's threshold on the signature.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_RECURSIVE_DECOMPOSITION_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_RECURSIVE_DECOMPOSITION_H

#include <CGAL_ext/Poisson_segmentation/internal/boundary_refinement.h>
#include <CGAL_ext/Poisson_segmentation/internal/core_face.h>
#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The bin of `v` in the paper's 256-bin histogram of [lo, hi]; 0 when the range is empty.
inline int histogram_bin(double v, double lo, double hi)
{
  if(!(hi > lo)) return 0;
  // The ratio first, so that the maximum lands in bin 255 exactly: 255 (v - lo) / (hi - lo)
  // rounded it to 254 or 255 by the last bit of v, and a turned mesh's path split elsewhere.
  return (std::min)(255, (std::max)(0, static_cast<int>(255 * ((v - lo) / (hi - lo)))));
}

/// Otsu's threshold (maximum between-class variance) of `values` on a 256-bin histogram of
/// the values normalized to [0, 255], as the paper does. Returns the bin t: the high class is
/// the values whose bin is above t. Returns 255 when all values are equal (no split).
inline int otsu_threshold_bin(const std::vector<double>& values, double lo, double hi)
{
  if(values.empty() || !(hi > lo)) return 255;
  double histogram[256] = {0};
  for(double v : values) histogram[histogram_bin(v, lo, hi)] += 1;
  const double total = static_cast<double>(values.size());
  double sum_all = 0;
  for(int b = 0; b < 256; ++b) sum_all += b * histogram[b];
  double count_low = 0, sum_low = 0, best = -1;
  int best_t = 255;
  for(int t = 0; t < 255; ++t) {
    count_low += histogram[t];
    sum_low += t * histogram[t];
    const double count_high = total - count_low;
    if(count_low == 0 || count_high == 0) continue;
    const double mean_low = sum_low / count_low, mean_high = (sum_all - sum_low) / count_high;
    const double between = count_low * count_high * (mean_low - mean_high) * (mean_low - mean_high);
    if(between > best) { // strict: the lowest of equal maxima, deterministically
      best = between;
      best_t = t;
    }
  }
  return best_t;
}

/// The split of a geodesic path's signatures (core first) by Otsu's threshold (paper 5.2):
/// N1 faces above it, whose count from the core locates the peak face, and the class means.
struct Path_split
{
  std::size_t high_count = 0; ///< N1
  std::size_t last_high = 0;  ///< index of the last face above the threshold
  double threshold = 0;       ///< in signature units
  double w1 = 0, w2 = 0;      ///< mean of the high class SF1 and of the low class SF2
  double w_diff = 0;          ///< |w1 - w2| / max(w1, w2), 0 when both are 0

  /// Index along the path of the peak face f_p.
  std::size_t peak_index(Peak_face_rule rule = Peak_face_rule::COUNT) const
  {
    if(rule == Peak_face_rule::LAST_HIGH) return last_high;
    return high_count == 0 ? 0 : high_count - 1;
  }
};

inline Path_split split_path(const std::vector<double>& path_signature)
{
  Path_split s;
  if(path_signature.empty()) return s;
  const auto mm = std::minmax_element(path_signature.begin(), path_signature.end());
  const double lo = *mm.first, hi = *mm.second;
  const int t = otsu_threshold_bin(path_signature, lo, hi);
  s.threshold = lo + (hi - lo) * (t + 1) / 255.0;
  double sum1 = 0, sum2 = 0;
  std::size_t n2 = 0;
  for(std::size_t i = 0; i < path_signature.size(); ++i) {
    const double v = path_signature[i];
    if(histogram_bin(v, lo, hi) > t) {
      ++s.high_count;
      s.last_high = i;
      sum1 += v;
    } else {
      ++n2;
      sum2 += v;
    }
  }
  s.w1 = s.high_count ? sum1 / s.high_count : 0;
  s.w2 = n2 ? sum2 / n2 : 0;
  // With one class empty there is no split: nothing differs.
  const double m = (std::max)(s.w1, s.w2);
  s.w_diff = s.high_count > 0 && n2 > 0 && m > 0 ? std::abs(s.w1 - s.w2) / m : 0;
  return s;
}

/// The part (label >= 1) most often met within `rings` dual rings around `face`, 0 for none;
/// the rings stay within the component (label >= 0), as they do on a copy of it.
inline int adjacent_part(const Dual_graph& d, const std::vector<int>& label, std::size_t face, int rings)
{
  std::vector<std::size_t> frontier = {face}, next;
  std::vector<std::size_t> seen = {face};
  std::vector<std::size_t> count;
  for(int r = 0; r < rings; ++r) {
    next.clear();
    for(std::size_t f : frontier)
      d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
        if(label[g] < 0 || std::find(seen.begin(), seen.end(), g) != seen.end()) return;
        seen.push_back(g);
        next.push_back(g);
        if(label[g] >= 1) {
          if(count.size() <= static_cast<std::size_t>(label[g])) count.resize(label[g] + 1, 0);
          ++count[label[g]];
        }
      });
    frontier.swap(next);
  }
  int best = 0;
  for(std::size_t l = 1; l < count.size(); ++l)
    if(count[l] > (best ? count[best] : 0)) best = static_cast<int>(l);
  return best;
}

/// Why a branch cannot be a part, whatever its cut: its path's w_diff below the exit threshold,
/// a split with an empty class, or more faces than the largest part fraction allows (the core
/// is never in it: Geod(f_far, f_core) = Geod(f_far, f_p) + Geod(f_p, f_core)); null if none.
inline const char* branch_refusal(const Path_split& split, std::size_t path_size, std::size_t branch_size,
                                  std::size_t component_size, const Decomposition_parameters& p)
{
  if(!(split.w_diff >= p.exit_threshold)) return "w_diff below the exit threshold";
  if(split.high_count == 0 || split.high_count == path_size || branch_size == 0) return "no split along the path";
  if(branch_size > p.max_part_fraction * component_size) return "the part would exceed the largest part fraction";
  return nullptr;
}

/// The earlier part of which `branch` (grown from the far face `far`) is the stump, or 0: a far
/// face next to an earlier cut whose branch shares at least `ratio` times as much boundary with
/// that part as with the rest of the main part (`remaining`) is what the part's cut left behind,
/// not an extremity of its own (not in the paper's strategy). `in_branch` is a zeroed workspace,
/// zeroed again on return.
inline int stump_owner(const Dual_graph& d, const std::vector<int>& label, const std::vector<char>& remaining,
                       const std::vector<std::size_t>& branch, std::size_t far, double ratio,
                       std::vector<char>& in_branch)
{
  const int part = adjacent_part(d, label, far, 2);
  if(part == 0) return 0;
  for(std::size_t f : branch) in_branch[f] = 1;
  double with_part = 0, with_rest = 0;
  for(std::size_t f : branch)
    d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge& e) {
      if(label[g] == part) with_part += e.shared_edge_length;
      else if(remaining[g] && !in_branch[g]) with_rest += e.shared_edge_length;
    });
  for(std::size_t f : branch) in_branch[f] = 0;
  return with_part < ratio * with_rest ? 0 : part;
}

/// The radius r in [r_lo, r_hi] whose contour {f : dist(f) < r} is shortest: the least total
/// length of the edges between it and the rest of `remaining` (the narrowest place, by the
/// minima rule; the refinement then moves the cut onto the creases nearby). `order` are the
/// faces by nondecreasing `dist` (a search's settled faces); the contour stops short of the
/// core. Returns `radius` unless a contour is strictly shorter than its own. `inside` is a
/// zeroed workspace, zeroed again on return.
inline double shortest_contour_radius(const Dual_graph& d, const Geodesic_search::Face_list& order,
                                      const std::vector<double>& dist, const std::vector<char>& remaining,
                                      const std::vector<char>& in_core, double radius, double r_lo, double r_hi,
                                      std::vector<char>& inside)
{
  const double infinite = std::numeric_limits<double>::infinity();
  double length = 0, best_length = infinite, best_radius = radius, length_at_radius = infinite;
  std::size_t added = 0;
  for(std::size_t i = 0; i <= order.size(); ++i) {
    // The contour at r = dist(order[i]) holds the faces before i, all of smaller distance.
    const double r = i < order.size() ? dist[order[i]] : infinite;
    if(i == 0 || dist[order[i - 1]] < r) {
      if(r >= r_lo && r <= r_hi && length < best_length) {
        best_length = length;
        best_radius = r;
      }
      if(r >= radius && length_at_radius == infinite) length_at_radius = length;
    }
    if(i == order.size() || r > r_hi || in_core[order[i]]) break;
    const std::size_t f = order[i];
    inside[f] = 1;
    ++added;
    d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge& e) {
      if(remaining[g]) length += inside[g] ? -e.shared_edge_length : e.shared_edge_length;
    });
  }
  for(std::size_t i = 0; i < added; ++i) inside[order[i]] = 0;
  return best_length < length_at_radius ? best_radius : radius;
}

/// The farthest face from the core that may still be a far face, the smallest face index among
/// equally far ones; `settled` is the core's search's settled faces and `next_far` an index into
/// them, which only moves down between cuts. The number of faces if there is none.
inline std::size_t farthest_candidate(const Geodesic_search& from_core, const std::vector<char>& candidate,
                                      const std::vector<char>& remaining, std::size_t& next_far)
{
  const Geodesic_search::Face_list& settled = from_core.settled();
  const auto open = [&](std::size_t f) { return candidate[f] && remaining[f]; };
  while(next_far > 0 && !open(settled[next_far - 1])) --next_far;
  if(next_far == 0) return candidate.size();
  std::size_t far = settled[next_far - 1];
  const double far_distance = from_core.distance(far);
  for(std::size_t i = next_far - 1; i > 0 && from_core.distance(settled[i - 1]) == far_distance; --i)
    if(open(settled[i - 1])) far = (std::min)(far, static_cast<std::size_t>(settled[i - 1]));
  return far;
}

/// Whether each cut moves to the shortest contour within the cut window (not in the paper's strategy).
inline bool moves_cut(const Decomposition_parameters& p)
{
  return p.strategy == Decomposition_strategy::ALL_BRANCHES && p.cut_window > 0;
}

/// A candidate part: the faces closer to the far face than the cut's radius, and the radius to
/// which a branch given up stops offering far faces.
struct Candidate_branch
{
  std::vector<std::size_t> faces; ///< by face index
  double give_up_radius = 0;
};

/// The candidate part of the far face `far` whose path from the core splits at `step.peak_face`
/// (paper 5.3: faces closer to f_far than f_p is; Table 1's Geod(f_j, f_p) is a typo), its
/// cut moved to the shortest contour within the cut window. It is connected: shortest paths to
/// f_far stay inside it. Runs `from_far`; `inside` is the contour's zeroed workspace.
inline Candidate_branch grow_branch(const Dual_graph& d, const Geodesic_search& from_core, Geodesic_search& from_far,
                                    std::size_t far, const Decomposition_step& step, std::size_t count_peak,
                                    const std::vector<char>& remaining, const std::vector<char>& in_core,
                                    const Decomposition_parameters& p, std::vector<char>& inside)
{
  const bool move_cut = moves_cut(p);
  const double far_distance = from_core.distance(far);
  // The search from f_far can stop past the largest radius needed: a subpath of a shortest
  // path is shortest, so Geod(f_far, f) = Geod(f_core, f_far) - Geod(f_core, f) for f on the
  // path, up to rounding (hence the slack). The radii themselves are read off this search, so
  // the result is that of a full search, whatever the order of equal-length paths; and every
  // face within them is among the faces it reached.
  const double reach = far_distance - (std::min)(from_core.distance(step.peak_face), from_core.distance(count_peak));
  const double peak_radius = far_distance - from_core.distance(step.peak_face);
  const double search_limit = (std::max)(reach, move_cut ? peak_radius * (1 + p.cut_window) : 0.0);
  from_far.run({far}, remaining, search_limit * (1 + 1e-6) + 1e-12 * far_distance);
  double radius = from_far.distance(step.peak_face);
  if(move_cut)
    radius = shortest_contour_radius(d, from_far.settled(), from_far.distances(), remaining, in_core, radius,
                                     radius * (1 - p.cut_window), radius * (1 + p.cut_window), inside);
  Candidate_branch b;
  // A branch given up reaches at least as far as the paper's peak face: with the last-high
  // rule a spike near the tip would otherwise give up a few faces per pass.
  b.give_up_radius = (std::max)(radius, from_far.distance(count_peak));
  for(std::size_t f : from_far.reached())
    if(!in_core[f] && from_far.distance(f) < radius) b.faces.push_back(f);
  std::sort(b.faces.begin(), b.faces.end()); // by face index, as sums over it are rounded in that order
  return b;
}

/// The crease test (not in the paper's strategy): by the minima rule people cut at concave
/// creases, so a cut that the refinement cannot move onto one (through a smooth wall, along a
/// box's convex edges) and across which the surface does not turn inwards makes no part.
/// Records the turning and, when the turning does not keep the cut, the refined cut's concave
/// share in `step`; returns why the branch is refused, null if it passes.
inline const char* crease_refusal(const Dual_graph& d, std::vector<int>& label, const std::vector<std::size_t>& branch,
                                  const std::vector<char>& remaining, std::size_t remaining_faces, int tentative,
                                  const Decomposition_parameters& p, Refinement_workspace& w, Decomposition_step& step)
{
  // A cut the turning keeps needs no maximum flow for its share.
  step.concave_share = refined_concave_share(d, label, branch, remaining, remaining_faces, tentative, p.refinement,
                                             defaults::concave_crease_degrees, w, &step.concave_turning,
                                             defaults::concave_turning_window, defaults::concave_turning_degrees);
  const bool kept_by_turning = step.concave_share < 0 || step.concave_turning >= defaults::concave_turning_degrees;
  return !kept_by_turning && step.concave_share < p.min_concave_share ? "the cut lies on no concave crease" : nullptr;
}

/// The coarse decomposition of the faces with `in_component[f]` (one connected component):
/// label 0 for the main part, 1, 2, ... for the parts in the order they were cut, -1 outside
/// the component. Returns the number of labels used (1 + parts).
inline std::size_t recursive_decomposition(const Dual_graph& d, const std::vector<double>& signature,
                                           const std::vector<char>& in_component, const Decomposition_parameters& p,
                                           std::vector<int>& label, std::vector<Decomposition_step>* log = nullptr)
{
  const std::size_t n = d.number_of_faces();
  label.assign(n, -1);
  std::vector<char> remaining = in_component; // F_R
  std::vector<char> candidate = in_component; // faces that may still be f_far
  std::size_t component_size = 0;
  for(std::size_t f = 0; f < n; ++f) {
    if(!in_component[f]) continue;
    label[f] = 0;
    ++component_size;
  }
  const std::size_t core =
      p.core_face < n && in_component[p.core_face] ? p.core_face : max_signature_face(signature, in_component);
  if(core == n) return 0;
  candidate[core] = 0;
  std::vector<std::size_t> sources = {core};
  std::vector<char> in_core(n, 0);
  in_core[core] = 1;
  for(std::size_t f : p.core_region)
    if(f < n && in_component[f] && !in_core[f]) {
      sources.push_back(f);
      in_core[f] = 1;
      candidate[f] = 0;
    }

  Geodesic_search from_core(d), from_far(d);
  std::vector<char> inside(moves_cut(p) ? n : 0, 0); // the contour's workspace
  // The settled faces from the far end (farthest first): the next far face is the first that
  // may still be one. Between two cuts faces only stop being candidates, so the scan only moves
  // down; after a cut the search from the core is updated and the scan starts again at the top.
  from_core.run(sources, remaining);
  std::size_t next_far = from_core.settled().size();
  std::vector<char> in_branch(n, 0);
  const bool test_creases = p.strategy == Decomposition_strategy::ALL_BRANCHES && p.min_concave_share > 0;
  std::unique_ptr<Refinement_workspace> crease_workspace;
  if(test_creases) crease_workspace = std::make_unique<Refinement_workspace>(d);
  std::size_t remaining_faces = component_size;
  int parts = 0;
  for(;;) {
    const std::size_t far = farthest_candidate(from_core, candidate, remaining, next_far);
    if(far == n) break;
    const double far_distance = from_core.distance(far);
    if(!(far_distance > 0)) break;

    Decomposition_step step;
    step.core_face = core;
    step.far_face = far;
    const std::vector<std::size_t> path = from_core.path_to(far);
    std::vector<double> path_signature;
    for(std::size_t f : path) path_signature.push_back(signature[f]);
    const Path_split split = split_path(path_signature);
    step.path_length = path.size();
    step.high_count = split.high_count;
    step.threshold = split.threshold;
    step.w1 = split.w1;
    step.w2 = split.w2;
    step.w_diff = split.w_diff;
    step.peak_face = path[split.peak_index(p.peak_rule)];

    const std::size_t count_peak = path[split.peak_index(Peak_face_rule::COUNT)];
    const Candidate_branch candidate_branch =
        grow_branch(d, from_core, from_far, far, step, count_peak, remaining, in_core, p, inside);
    const std::vector<std::size_t>& branch = candidate_branch.faces;
    step.part_faces = branch.size();

    const char* refusal = branch_refusal(split, path.size(), branch.size(), component_size, p);
    bool accept = refusal == nullptr;
    if(!accept) step.reason = refusal;
    const int stump_of = p.strategy == Decomposition_strategy::ALL_BRANCHES && accept
                             ? stump_owner(d, label, remaining, branch, far, p.stump_boundary_ratio, in_branch)
                             : 0;
    // A stump's extension is not judged: its cut continues the part's.
    if(accept && stump_of == 0 && test_creases) {
      if(const char* crease = crease_refusal(d, label, branch, remaining, remaining_faces, parts + 1, p,
                                             *crease_workspace, step)) {
        accept = false;
        step.reason = crease;
      }
    }
    step.cut = accept;
    step.extends_part = stump_of;
    if(log) log->push_back(step);

    if(accept) {
      const int target = stump_of > 0 ? stump_of : ++parts;
      remaining_faces -= branch.size();
      for(std::size_t f : branch) {
        label[f] = target;
        remaining[f] = 0;
        candidate[f] = 0;
      }
      from_core.run_after_removal(sources, remaining);
      next_far = from_core.settled().size();
    } else {
      if(p.strategy == Decomposition_strategy::PAPER) break;
      // The branch stays in the main part and offers no further far face.
      for(std::size_t f : from_far.reached())
        if(from_far.distance(f) < candidate_branch.give_up_radius) candidate[f] = 0;
      candidate[far] = 0;
    }
  }
  return static_cast<std::size_t>(parts) + 1;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_RECURSIVE_DECOMPOSITION_H
