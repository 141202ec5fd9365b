// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 5 (paper 6, Eq. 13-14): each part's boundary with the main part moved onto concave
// creases by a minimum cut (boost::boykov_kolmogorov_max_flow) in a band around it.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_BOUNDARY_REFINEMENT_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_BOUNDARY_REFINEMENT_H

#include <CGAL_ext/Poisson_segmentation/internal/dual_graph.h>
#include <CGAL_ext/Poisson_segmentation/internal/settings.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>
#include <CGAL_ext/Poisson_segmentation/statistics.h>

#include <boost/graph/boykov_kolmogorov_max_flow.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL_ext {
namespace internal {

// cost(i, j) = eta (1 - cos alpha_ij), eta = 1 on concave and `convex_weight` on convex edges.
// With `denoised`, the lesser of that cost on the mesh and on the denoised surface: noise folds
// the mesh's edges, and the denoised surface spreads a sharp crease over its neighbours (on its
// own it cut a generated shape's limbs in two).
inline double crease_cost(const Dual_edge& e, double convex_weight, bool denoised)
{
  const double raw = (e.concave ? 1.0 : convex_weight) * (1 - e.cos_angle);
  if(!denoised) return raw;
  return (std::min)(raw, (e.denoised_concave ? 1.0 : convex_weight) * (1 - static_cast<double>(e.denoised_cos_angle)));
}

/// The share, by length, of the boundary of label `part` with the other labelled faces that
/// lies on concave edges folded by more than `crease_degrees`, on the denoised surface (see
/// `Dual_edge`); 0 for a part without boundary (refined away to nothing, it cuts nothing off).
/// `faces` (by index) hold every face of the part.
inline double concave_boundary_share(const Dual_graph& d, const std::vector<int>& label, int part,
                                     const std::vector<std::size_t>& faces, double crease_degrees)
{
  const double cos_crease = std::cos(crease_degrees * 3.14159265358979323846 / 180);
  double total = 0, concave = 0;
  for(std::size_t f : faces) {
    if(label[f] != part) continue;
    d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge& e) {
      if(label[g] < 0 || label[g] == part) return;
      total += e.shared_edge_length;
      if(e.denoised_concave && e.denoised_cos_angle < cos_crease) concave += e.shared_edge_length;
    });
  }
  return total > 0 ? concave / total : 0.0;
}

/// What a refinement works on: the part and the main part (`region`), the faces on the boundary
/// between them (by index), the part's area and each side's face count (0: the main part, 1:
/// the part).
struct Refinement_region
{
  const std::vector<char>* region = nullptr;
  std::vector<std::size_t> boundary;
  double part_area = 0;
  std::size_t faces[2] = {0, 0};
};

/// What a refinement needs beyond its inputs, kept from one call to the next: the crease test
/// builds a flow network for every cut it judges, and arrays of that size allocated afresh
/// each time cost a page fault per page (18% of one grid's time on a cup, PSB 22).
struct Refinement_workspace
{
  explicit Refinement_workspace(const Dual_graph& d) : search(d), node(d.number_of_faces(), -1) {}

  Geodesic_search search;
  std::vector<long> node; ///< a face's node in the network, -1 outside it (all -1 between calls)
  std::vector<std::size_t> faces;
  std::vector<char> rim;                            ///< per band face: 1 on the part's outer rim, 2 on the main part's
  std::vector<std::size_t> first_arc, next_arc;     ///< per node, its first arc (arcs grouped by tail), the next to write
  std::vector<std::pair<std::size_t, std::size_t>> ends, tied;
  std::vector<double> capacity, residual;
  std::vector<boost::graph_traits<boost::compressed_sparse_row_graph<boost::directedS>>::edge_descriptor> reverse,
      predecessor;
  std::vector<boost::default_color_type> colour;
  std::vector<std::size_t> flow_distance;
  std::vector<double> fold;                         ///< per band face, of `strongest_concave_turning`
  std::vector<std::pair<double, double>> profile;   ///< its faces by offset from the cut
  bool components_needed = false;                   ///< of the last `band_half_widths`
};

/// The half-widths of the band on the part's side and the main part's: `band` times the square
/// root of the part's area, at most half as deep as the side reaches from the boundary (a side
/// reaching beyond twice the band has the full band). Runs `search` from the boundary within
/// the region, to twice the band; distances in the search's unit. `components_needed` tells
/// whether a side's unreached faces needed the region's connected components to be told apart.
inline std::pair<double, double> band_half_widths(const Dual_graph& d, const std::vector<int>& label, int part,
                                                  const Refinement_region& r, double band_factor,
                                                  Geodesic_search& search, bool& components_needed)
{
  components_needed = false;
  const std::size_t n = d.number_of_faces();
  const std::vector<char>& region = *r.region;
  const double band = band_factor * std::sqrt(r.part_area) / d.length_unit; // in the distances' unit
  search.run(r.boundary, region, 2 * band);
  const std::vector<double>& distance = search.distances();
  double deepest[2] = {0, 0}; // main part, part: the farthest settled face
  std::size_t settled[2] = {0, 0}, reached[2] = {0, 0};
  for(std::size_t f : search.settled()) {
    const int side = label[f] == part ? 1 : 0;
    deepest[side] = (std::max)(deepest[side], distance[f]);
    ++settled[side];
  }
  for(std::size_t f : search.reached()) ++reached[label[f] == part ? 1 : 0];
  bool beyond[2] = {false, false}; // the side has a face farther than twice the band
  std::vector<char> connected;
  for(int side = 0; side < 2; ++side) {
    if(search.exhausted() || settled[side] == r.faces[side]) continue;
    if(reached[side] > settled[side]) { // a face left in the queue lies beyond the radius
      beyond[side] = true;
      continue;
    }
    // Faces of the side the search did not reach: beyond the radius, or not connected at all.
    components_needed = true;
    if(connected.empty()) {
      std::vector<int> component;
      dual_connected_components(d, component, region);
      std::vector<char> with_boundary(n, 0);
      for(std::size_t f : r.boundary) with_boundary[static_cast<std::size_t>(component[f])] = 1;
      connected.assign(n, 0);
      for(std::size_t f = 0; f < n; ++f) connected[f] = region[f] && with_boundary[static_cast<std::size_t>(component[f])];
    }
    for(std::size_t f = 0; f < n && !beyond[side]; ++f)
      if(connected[f] && (label[f] == part ? 1 : 0) == side && !std::isfinite(distance[f])) beyond[side] = true;
  }
  return {beyond[1] ? band : (std::min)(band, 0.5 * deepest[1]), beyond[0] ? band : (std::min)(band, 0.5 * deepest[0])};
}

/// The flow network of Eq. 13-14 on the band `w.faces` (by index, `w.node` their nodes), into
/// `w.ends`, `w.capacity` and `w.reverse`, its arcs grouped by tail: each band edge both ways
/// with a capacity that falls with the crease cost, then the terminals' edges both ways: the
/// source (node faces.size()) to the band's rim on the part's side, the rim on the main part's
/// side to the sink (faces.size() + 1). A side without a rim is anchored by its deepest band
/// face. The minimum cut's source side is the nodes the source reaches in the residual network
/// of any maximum flow (capacities are whole units of 2^-24, so the flow's sums are exact): the
/// arcs' order does not change it.
inline void build_flow_network(const Dual_graph& d, const std::vector<int>& label, int part,
                               const std::vector<char>& region, const std::vector<double>& distance,
                               const Refinement_parameters& p, Refinement_workspace& w)
{
  using Arc_descriptor = boost::graph_traits<boost::compressed_sparse_row_graph<boost::directedS>>::edge_descriptor;
  const std::vector<std::size_t>& faces = w.faces;
  const std::vector<long>& node = w.node;
  const std::size_t nodes = faces.size() + 2, source = faces.size(), sink = faces.size() + 1;
  // Normalization of Eq. 13 over the band's edges; the rims and each node's arc count.
  double cost_sum = 0, length_sum = 0;
  std::size_t edge_count = 0;
  std::vector<char>& rim = w.rim;
  rim.assign(faces.size(), 0);
  std::vector<std::size_t>& first = w.first_arc;
  first.assign(nodes + 1, 0);
  for(std::size_t i = 0; i < faces.size(); ++i)
    d.for_each_neighbour(faces[i], [&](std::size_t g, const Dual_edge& e) {
      if(node[g] >= 0) {
        cost_sum += crease_cost(e, p.convex_weight, p.denoised_creases);
        length_sum += e.shared_edge_length;
        ++edge_count;
        ++first[i + 1];
      } else if(region[g]) {
        rim[i] |= label[g] == part ? 1 : 2; // a neighbour outside the band: f lies on its outer rim
      }
    });
  const double avg_cost = edge_count ? cost_sum / edge_count : 0;
  const double avg_length = edge_count ? length_sum / edge_count : 1;
  bool source_rim = false, sink_rim = false;
  for(char r : rim) {
    source_rim |= (r & 1) != 0;
    sink_rim |= (r & 2) != 0;
  }
  // A node tied to a terminal, by the rim or as its side's anchor.
  std::vector<std::pair<std::size_t, std::size_t>>& tied = w.tied; // (band node, terminal)
  tied.clear();
  for(std::size_t i = 0; i < faces.size(); ++i) {
    if(rim[i] & 1) tied.emplace_back(i, source);
    if(rim[i] & 2) tied.emplace_back(i, sink);
  }
  const auto anchor = [&](int side, std::size_t terminal) { // the side's deepest band face
    std::size_t best = faces.size();
    for(std::size_t i = 0; i < faces.size(); ++i)
      if(label[faces[i]] == side && (best == faces.size() || distance[faces[i]] > distance[faces[best]])) best = i;
    if(best < faces.size()) tied.emplace_back(best, terminal);
  };
  if(!source_rim) anchor(part, source);
  if(!sink_rim) anchor(0, sink);
  for(const auto& t : tied) {
    ++first[t.first + 1];
    ++first[t.second + 1];
  }
  for(std::size_t v = 0; v < nodes; ++v) first[v + 1] += first[v];
  const std::size_t arcs = first[nodes];
  w.ends.resize(arcs);
  w.capacity.resize(arcs);
  w.reverse.assign(arcs, Arc_descriptor(nodes, 0)); // unpaired
  std::vector<std::size_t>& next = w.next_arc;
  next.assign(first.begin(), first.end() - 1);
  const double infinite = 1e30;
  // The band edges, each pair of arcs with the capacity of the edge seen from its lower node.
  for(std::size_t i = 0; i < faces.size(); ++i)
    d.for_each_neighbour(faces[i], [&](std::size_t h, const Dual_edge& e) {
      if(node[h] < 0) return;
      const std::size_t j = static_cast<std::size_t>(node[h]), k = next[i]++;
      w.ends[k] = {i, j};
      if(j < i) { // the pair's first arc is j's, made before (the first unpaired one: faces may share two edges)
        std::size_t back = first[j];
        while(w.ends[back].second != i || w.reverse[back].src != nodes) ++back;
        w.capacity[k] = w.capacity[back];
        w.reverse[k] = Arc_descriptor(j, back);
        w.reverse[back] = Arc_descriptor(i, k);
        return;
      }
      double cap = 1.0 / (1.0 + (avg_cost > 0 ? crease_cost(e, p.convex_weight, p.denoised_creases) / avg_cost : 0.0));
      if(p.weight_by_edge_length) cap *= e.shared_edge_length / avg_length;
      // In whole units of 2^-24, so that the flow's sums are exact in any order and cuts of
      // equal cost in a turned copy stay equal, as `path_length_unit` keeps paths.
      // (Scaled by a constant power of two, exactly as std::ldexp would, without its call.)
      constexpr double steps = 16777216.0; // 2^24
      w.capacity[k] = (std::max)(1.0, std::nearbyint(cap * steps)) / steps;
    });
  for(const auto& t : tied) {
    const std::size_t a = next[t.first]++, b = next[t.second]++;
    w.ends[a] = {t.first, t.second};
    w.ends[b] = {t.second, t.first};
    w.capacity[a] = w.capacity[b] = infinite;
    w.reverse[a] = Arc_descriptor(t.second, b);
    w.reverse[b] = Arc_descriptor(t.first, a);
  }
}

/// The maximum flow of the network `build_flow_network` made, from `source` to `sink`
/// (`boost::boykov_kolmogorov_max_flow`); the source's side of the minimum cut is the nodes
/// whose `w.colour` is the source's.
inline double maximum_flow(Refinement_workspace& w, std::size_t source, std::size_t sink)
{
  using Network = boost::compressed_sparse_row_graph<boost::directedS>;
  using Arc_descriptor = boost::graph_traits<Network>::edge_descriptor;
  const std::size_t vertices = w.first_arc.size() - 1;
  const Network g(boost::edges_are_sorted, w.ends.begin(), w.ends.end(), vertices, w.ends.size());
  w.residual.assign(w.ends.size(), 0.0);
  // The maps start as the library's own overloads start them.
  w.colour.assign(vertices, boost::default_color_type());
  w.predecessor.assign(vertices, Arc_descriptor());
  w.flow_distance.assign(vertices, 0);
  const auto index = boost::get(boost::vertex_index, g);
  const auto arc_index = boost::get(boost::edge_index, g);
  return boost::boykov_kolmogorov_max_flow(g, boost::make_iterator_property_map(w.capacity.begin(), arc_index),
                                           boost::make_iterator_property_map(w.residual.begin(), arc_index),
                                           boost::make_iterator_property_map(w.reverse.begin(), arc_index),
                                           boost::make_iterator_property_map(w.predecessor.begin(), index),
                                           boost::make_iterator_property_map(w.colour.begin(), index),
                                           boost::make_iterator_property_map(w.flow_distance.begin(), index), index,
                                           source, sink);
}

/// The most the surface turns inwards across the cut of part `part` within any strip of
/// `window` (in the distances' unit) of the band, summed over the strip's dual edges: each
/// edge's dihedral angle on the denoised surface (concave positive) times its shared edge's
/// length times the squared cosine between the dual edge and the direction away from the cut
/// (an edge of the cut itself counts whole), half at each of its faces. Per unit length of the
/// cut, that is about the angle by which the surface turns across it (less on a coarse mesh,
/// whose denoised creases spread beyond the window), a limb's roundness (folds along the cut)
/// counts nothing, and noise folds both ways and cancels. The band is the faces of `w.search`'s settled
/// ones with `w.node` >= 0, at their distance from the cut (the part's side negative).
inline double strongest_concave_turning(const Dual_graph& d, const std::vector<int>& label, int part,
                                        const std::vector<std::size_t>& faces, double window, Refinement_workspace& w)
{
  const std::vector<long>& node = w.node;
  const std::vector<double>& distance = w.search.distances();
  std::vector<double>& fold = w.fold;
  fold.assign(faces.size(), 0.0);
  for(std::size_t f : faces)
    d.for_each_neighbour_and_length(f, [&](std::size_t g, const Dual_edge& e, double length) {
      if(node[g] < 0 || g < f) return; // each edge of the band once
      double weight = 1;
      if((label[f] == part) == (label[g] == part) && length > 0) {
        const double away = (distance[g] - distance[f]) / length;
        weight = (std::min)(1.0, away * away);
      }
      const double angle = std::acos((std::max)(-1.0f, (std::min)(1.0f, e.denoised_cos_angle)));
      const double half = 0.5 * (e.denoised_concave ? angle : -angle) * weight * e.shared_edge_length;
      fold[static_cast<std::size_t>(node[f])] += half;
      fold[static_cast<std::size_t>(node[g])] += half;
    });
  // The faces by offset from the cut, without a sort: the search settles them by distance.
  std::vector<std::pair<double, double>>& profile = w.profile;
  profile.clear();
  const Geodesic_search::Face_list& settled = w.search.settled();
  for(auto f = settled.rbegin(); f != settled.rend(); ++f)
    if(node[*f] >= 0 && label[*f] == part) profile.emplace_back(-distance[*f], fold[static_cast<std::size_t>(node[*f])]);
  for(std::size_t f : settled)
    if(node[f] >= 0 && label[f] != part) profile.emplace_back(distance[f], fold[static_cast<std::size_t>(node[f])]);
  double sum = 0, best = 0;
  std::size_t first = 0;
  for(std::size_t k = 0; k < profile.size(); ++k) {
    sum += profile[k].second;
    while(profile[k].first - profile[first].first > window) sum -= profile[first++].second;
    best = (std::max)(best, sum);
  }
  return best;
}

/// What `refine_in_region` measures of the band before it cuts it, when asked.
struct Band_turning
{
  double window = 0; ///< of `strongest_concave_turning`, in the distances' unit
  /// A turning of at least this much decides the question the cut was refined for: the band is
  /// then left uncut (`cut_skipped`), which saves the maximum flow.
  double enough = std::numeric_limits<double>::infinity();
  double turning = 0; ///< its result; 0 for a band of fewer than two faces
  bool cut_skipped = false;
};

/// Refines the boundary of part `part` within `r` (see `refine_part_boundary`); `w` is a
/// workspace on `d`. The band's faces, by index, are appended to `band_faces` when given, and
/// its turning across the cut is measured into `turning` when given.
inline Refinement_report refine_in_region(const Dual_graph& d, std::vector<int>& label, int part,
                                          const Refinement_region& r, const Refinement_parameters& p,
                                          Refinement_workspace& w, std::vector<std::size_t>* band_faces = nullptr,
                                          Band_turning* turning = nullptr)
{
  Refinement_report report;
  report.part = part;
  w.components_needed = false;
  if(r.boundary.empty()) return report;
  const std::pair<double, double> band =
      band_half_widths(d, label, part, r, p.band, w.search, w.components_needed); // part, main
  const std::vector<double>& distance = w.search.distances();

  // The search region R_S and its nodes, by face index.
  std::vector<std::size_t>& faces = w.faces;
  faces.clear();
  for(std::size_t f : w.search.settled())
    if(distance[f] < (label[f] == part ? band.first : band.second)) faces.push_back(f);
  std::sort(faces.begin(), faces.end());
  if(band_faces) band_faces->insert(band_faces->end(), faces.begin(), faces.end());
  report.band_faces = faces.size();
  if(faces.size() < 2) return report;
  for(std::size_t i = 0; i < faces.size(); ++i) w.node[faces[i]] = static_cast<long>(i);
  if(turning) {
    turning->turning = strongest_concave_turning(d, label, part, faces, turning->window, w);
    if(turning->turning >= turning->enough) {
      turning->cut_skipped = true;
      for(std::size_t f : faces) w.node[f] = -1;
      return report;
    }
  }

  build_flow_network(d, label, part, *r.region, distance, p, w);
  const std::size_t source = faces.size();
  report.flow = maximum_flow(w, source, faces.size() + 1);
  const auto source_colour = w.colour[source];
  for(std::size_t i = 0; i < faces.size(); ++i) {
    const int wanted = w.colour[i] == source_colour ? part : 0;
    if(label[faces[i]] == wanted) continue;
    (wanted == part ? report.moved_to_part : report.moved_to_main) += 1;
    label[faces[i]] = wanted;
  }
  for(std::size_t f : faces) w.node[f] = -1;
  return report;
}

/// Refines the boundary between part `part` and the main part (label 0) in `label`. Faces of
/// other parts are left alone. `w` is a workspace on `d`. Returns what was done.
inline Refinement_report refine_part_boundary(const Dual_graph& d, std::vector<int>& label, int part,
                                              const Refinement_parameters& p, Refinement_workspace& w)
{
  const std::size_t n = d.number_of_faces();
  std::vector<char> region(n, 0);
  Refinement_region r;
  r.region = &region;
  for(std::size_t f = 0; f < n; ++f) {
    if(label[f] != part && label[f] != 0) continue;
    region[f] = 1;
    ++r.faces[label[f] == part ? 1 : 0];
    if(label[f] == part) r.part_area += d.area[f];
    bool on_boundary = false;
    d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge&) {
      if((label[f] == part && label[g] == 0) || (label[f] == 0 && label[g] == part)) on_boundary = true;
    });
    if(on_boundary) r.boundary.push_back(f);
  }
  return refine_in_region(d, label, part, r, p, w);
}

/// The crease test's measure: `concave_boundary_share` of the faces `branch` (by index, all in
/// the main part) once made a part labelled `tentative` and refined against the rest of the main
/// part. `remaining` marks the main part (label 0), `remaining_faces` counts it; `w` is a
/// workspace on `d`. Works on the branch and the refinement band only, so that judging a cut
/// costs in proportion to the branch, not the mesh; `label` is left as it was. With
/// `turning_degrees`, also the band's strongest turning across the unrefined cut within a strip
/// of `turning_window` times the square root of the branch's area (`strongest_concave_turning`),
/// per unit length of that cut, in degrees; a turning of at least `enough_degrees` is not
/// refined, and the share is then -1.
inline double refined_concave_share(const Dual_graph& d, std::vector<int>& label, const std::vector<std::size_t>& branch,
                                    const std::vector<char>& remaining, std::size_t remaining_faces, int tentative,
                                    const Refinement_parameters& p, double crease_degrees, Refinement_workspace& w,
                                    double* turning_degrees = nullptr, double turning_window = 0,
                                    double enough_degrees = std::numeric_limits<double>::infinity())
{
  Refinement_region r;
  r.region = &remaining;
  r.faces[1] = branch.size();
  r.faces[0] = remaining_faces - branch.size();
  for(std::size_t f : branch) {
    label[f] = tentative;
    r.part_area += d.area[f];
  }
  double cut_length = 0;
  for(std::size_t f : branch)
    d.for_each_neighbour(f, [&](std::size_t g, const Dual_edge& e) {
      if(label[g] != 0) return;
      cut_length += e.shared_edge_length;
      r.boundary.push_back(f);
      r.boundary.push_back(g);
    });
  std::sort(r.boundary.begin(), r.boundary.end());
  r.boundary.erase(std::unique(r.boundary.begin(), r.boundary.end()), r.boundary.end());
  std::vector<std::size_t> band;
  Band_turning turning;
  constexpr double radians_per_degree = 3.14159265358979323846 / 180;
  turning.window = turning_window * std::sqrt(r.part_area) / d.length_unit;
  if(cut_length > 0) turning.enough = enough_degrees * radians_per_degree * cut_length;
  refine_in_region(d, label, tentative, r, p, w, &band, turning_degrees ? &turning : nullptr);
  if(turning_degrees) *turning_degrees = cut_length > 0 ? turning.turning / cut_length / radians_per_degree : 0.0;

  // The refined part lies within the branch and the band.
  std::vector<std::size_t> touched;
  std::set_union(branch.begin(), branch.end(), band.begin(), band.end(), std::back_inserter(touched));
  const double share = turning.cut_skipped ? -1.0 : concave_boundary_share(d, label, tentative, touched, crease_degrees);
  for(std::size_t f : touched) label[f] = 0;
  return share;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_BOUNDARY_REFINEMENT_H
