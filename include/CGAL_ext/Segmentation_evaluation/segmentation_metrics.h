// SPDX-License-Identifier: GPL-3.0-or-later
// The Princeton Segmentation Benchmark's metrics (Chen, Golovinskiy and Funkhouser 2009), as
// the benchmark's own code defines them: Rand index error, Hamming distance with its missing and
// false-alarm rates, Global and Local Consistency Error, and Cut Discrepancy, and the benchmark's
// score of a segmentation, their mean over the reference segmentations. Lower is better.

#ifndef CGAL_EXT_SEGMENTATION_EVALUATION_SEGMENTATION_METRICS_H
#define CGAL_EXT_SEGMENTATION_EVALUATION_SEGMENTATION_METRICS_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL_ext {

/// The scores of one segmentation against one reference.
struct Segmentation_scores
{
  double rand_error = 0;      ///< 1 - Rand index
  double hamming = 0;         ///< (D12 + D21) / 2A, area weighted
  double hamming_rm = 0;      ///< missing rate D12 / A
  double hamming_rf = 0;      ///< false alarm rate D21 / A
  double gce = 0;             ///< Global Consistency Error
  double lce = 0;             ///< Local Consistency Error
  double cut_discrepancy = 0; ///< NaN when either segmentation has no cut
  /// With the means of `mean_scores()`: how many of the means' cut discrepancies were defined.
  std::size_t cut_discrepancy_count = 0;
};

namespace internal {

// Labels renumbered 0..k-1 in order of first appearance; returns k.
inline std::size_t compact_labels(const std::vector<std::size_t>& in, std::vector<std::size_t>& out)
{
  std::map<std::size_t, std::size_t> id;
  out.resize(in.size());
  for(std::size_t i = 0; i < in.size(); ++i) out[i] = id.emplace(in[i], id.size()).first->second;
  return id.size();
}

// The contingency table n_ab (weighted by `weight`, or counts) of two labelings.
struct Contingency
{
  std::size_t ka = 0, kb = 0;
  std::vector<double> a, b;                       // segment sizes
  std::map<std::pair<std::size_t, std::size_t>, double> ab; // overlaps

  Contingency(const std::vector<std::size_t>& la, const std::vector<std::size_t>& lb, const std::vector<double>* weight)
  {
    if(la.size() != lb.size()) throw std::invalid_argument("the two segmentations have different face counts");
    std::vector<std::size_t> ca, cb;
    ka = compact_labels(la, ca);
    kb = compact_labels(lb, cb);
    a.assign(ka, 0);
    b.assign(kb, 0);
    for(std::size_t i = 0; i < la.size(); ++i) {
      const double w = weight ? (*weight)[i] : 1.0;
      a[ca[i]] += w;
      b[cb[i]] += w;
      ab[{ca[i], cb[i]}] += w;
    }
  }
};

inline double pairs(double n) { return n * (n - 1) / 2; }

// The points by vertex index and the faces as vertex indices by face index, in doubles: what
// the area and distance measures read.
struct Evaluated_mesh
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<std::size_t>> faces;
};

template <typename TriangleMesh, typename NamedParameters>
Evaluated_mesh read_evaluated_mesh(const TriangleMesh& tm, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GT = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  Evaluated_mesh m;
  m.points.resize(num_vertices(tm));
  for(auto v : vertices(tm)) {
    const std::size_t id = static_cast<std::size_t>(get(vim, v));
    if(id >= m.points.size()) m.points.resize(id + 1);
    const auto& p = get(vpm, v);
    m.points[id] = {{CGAL::to_double(gt.compute_x_3_object()(p)), CGAL::to_double(gt.compute_y_3_object()(p)),
                     CGAL::to_double(gt.compute_z_3_object()(p))}};
  }
  m.faces.resize(num_faces(tm));
  for(auto f : faces(tm)) {
    const std::size_t id = static_cast<std::size_t>(get(fim, f));
    if(id >= m.faces.size()) m.faces.resize(id + 1);
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) m.faces[id].push_back(static_cast<std::size_t>(get(vim, v)));
  }
  return m;
}

// Each face's area, its polygon fanned from its first vertex.
inline std::vector<double> evaluated_face_areas(const Evaluated_mesh& m)
{
  std::vector<double> area(m.faces.size(), 0.0);
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& ids = m.faces[f];
    for(std::size_t i = 1; i + 1 < ids.size(); ++i) {
      std::array<double, 3> u, w;
      for(int k = 0; k < 3; ++k) {
        u[k] = m.points[ids[i]][k] - m.points[ids[0]][k];
        w[k] = m.points[ids[i + 1]][k] - m.points[ids[0]][k];
      }
      const double cx = u[1] * w[2] - u[2] * w[1], cy = u[2] * w[0] - u[0] * w[2], cz = u[0] * w[1] - u[1] * w[0];
      area[f] += 0.5 * std::sqrt(cx * cx + cy * cy + cz * cz);
    }
  }
  return area;
}

} // namespace internal

/// 1 - Rand index over faces:
/// (sum_a C(n_a,2) + sum_b C(n_b,2) - 2 sum_ab C(n_ab,2)) / C(N,2), with the exact C(N,2).
inline double rand_index_error(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  const internal::Contingency c(a, b, nullptr);
  const double n = static_cast<double>(a.size());
  if(n < 2) return 0;
  double sa = 0, sb = 0, sab = 0;
  for(double x : c.a) sa += internal::pairs(x);
  for(double x : c.b) sb += internal::pairs(x);
  for(const auto& e : c.ab) sab += internal::pairs(e.second);
  return (sa + sb - 2 * sab) / internal::pairs(n);
}

/// Hamming distance, area weighted: D12 = A - sum_j max_i area(a_i & b_j) (a the segmentation,
/// b the reference), D21 likewise the other way; returns (D12 + D21) / 2A and sets
/// `missing` = D12 / A and `false_alarm` = D21 / A.
inline double hamming_distance(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b,
                               const std::vector<double>& area, double& missing, double& false_alarm)
{
  const internal::Contingency c(a, b, &area);
  double total = 0;
  for(double x : c.a) total += x;
  std::vector<double> best_for_b(c.kb, 0), best_for_a(c.ka, 0);
  for(const auto& e : c.ab) {
    best_for_b[e.first.second] = (std::max)(best_for_b[e.first.second], e.second);
    best_for_a[e.first.first] = (std::max)(best_for_a[e.first.first], e.second);
  }
  double d12 = total, d21 = total;
  for(double x : best_for_b) d12 -= x;
  for(double x : best_for_a) d21 -= x;
  if(!(total > 0)) {
    missing = false_alarm = 0;
    return 0;
  }
  missing = d12 / total;
  false_alarm = d21 / total;
  return (d12 + d21) / (2 * total);
}

/// Global and Local Consistency Error over faces: with E(i,j) = 1 - n_ij / n_i,
/// GCE = min(sum n_ij E12, sum n_ij E21) / N and LCE = sum n_ij min(E12, E21) / N.
inline void consistency_errors(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b, double& gce, double& lce)
{
  const internal::Contingency c(a, b, nullptr);
  const double n = static_cast<double>(a.size());
  double s12 = 0, s21 = 0, sl = 0;
  std::vector<std::size_t> ca, cb;
  for(const auto& e : c.ab) {
    const double e12 = 1 - e.second / c.a[e.first.first];
    const double e21 = 1 - e.second / c.b[e.first.second];
    s12 += e.second * e12;
    s21 += e.second * e21;
    sl += e.second * (std::min)(e12, e21);
  }
  gce = n > 0 ? (std::min)(s12, s21) / n : 0;
  lce = n > 0 ? sl / n : 0;
}

/// Face areas by face index, for `hamming_distance`.
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<double> face_areas(const TriangleMesh& tm, const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::evaluated_face_areas(internal::read_evaluated_mesh(tm, np));
}

/// Cut Discrepancy: the mean, over the vertices on the cuts of each segmentation, of their
/// geodesic distance (Dijkstra on the mesh's edge graph, edge lengths) to the nearest cut vertex
/// of the other, both directions pooled into one mean, divided by the mesh's average radius
/// (the area-weighted mean distance of face centroids to the area-weighted centroid).
/// NaN when either segmentation has no cut. `a` and `b` are by face index.
template <typename TriangleMesh, typename NamedParameters = CGAL::parameters::Default_named_parameters>
double cut_discrepancy(const TriangleMesh& tm, const std::vector<std::size_t>& a, const std::vector<std::size_t>& b,
                       const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Evaluated_mesh g = internal::read_evaluated_mesh(tm, np);
  const auto vim = CGAL::get_initialized_vertex_index_map(tm, np);
  const auto fim = CGAL::get_initialized_face_index_map(tm, np);
  const std::size_t nv = g.points.size();
  auto length = [&g](std::size_t u, std::size_t v) {
    double s = 0;
    for(int k = 0; k < 3; ++k) s += (g.points[u][k] - g.points[v][k]) * (g.points[u][k] - g.points[v][k]);
    return std::sqrt(s);
  };
  std::vector<std::vector<std::pair<std::size_t, double>>> adjacency(nv);
  std::vector<char> on_cut_a(nv, 0), on_cut_b(nv, 0);
  using GT = boost::graph_traits<TriangleMesh>;
  for(auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    const std::size_t u = static_cast<std::size_t>(get(vim, source(h, tm))), v = static_cast<std::size_t>(get(vim, target(h, tm)));
    adjacency[u].emplace_back(v, length(u, v));
    adjacency[v].emplace_back(u, length(u, v));
    const auto f1 = face(h, tm), f2 = face(opposite(h, tm), tm);
    if(f1 == GT::null_face() || f2 == GT::null_face()) continue;
    const std::size_t i1 = static_cast<std::size_t>(get(fim, f1)), i2 = static_cast<std::size_t>(get(fim, f2));
    if(a[i1] != a[i2]) on_cut_a[u] = on_cut_a[v] = 1;
    if(b[i1] != b[i2]) on_cut_b[u] = on_cut_b[v] = 1;
  }
  auto distances_from = [&](const std::vector<char>& sources) {
    std::vector<double> d(nv, std::numeric_limits<double>::infinity());
    using Item = std::pair<double, std::size_t>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    for(std::size_t v = 0; v < nv; ++v)
      if(sources[v]) {
        d[v] = 0;
        queue.emplace(0.0, v);
      }
    while(!queue.empty()) {
      const auto [dist, u] = queue.top();
      queue.pop();
      if(dist > d[u]) continue;
      for(const auto& [w, l] : adjacency[u])
        if(dist + l < d[w]) {
          d[w] = dist + l;
          queue.emplace(d[w], w);
        }
    }
    return d;
  };
  const bool any_a = std::find(on_cut_a.begin(), on_cut_a.end(), 1) != on_cut_a.end();
  const bool any_b = std::find(on_cut_b.begin(), on_cut_b.end(), 1) != on_cut_b.end();
  if(!any_a || !any_b) return std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> to_a = distances_from(on_cut_a), to_b = distances_from(on_cut_b);
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t v = 0; v < nv; ++v) {
    // A cut vertex in another connected component than every cut of the other is not counted.
    if(on_cut_a[v] && std::isfinite(to_b[v])) {
      sum += to_b[v];
      ++count;
    }
    if(on_cut_b[v] && std::isfinite(to_a[v])) {
      sum += to_a[v];
      ++count;
    }
  }
  // Average radius.
  double total_area = 0;
  std::array<double, 3> centre = {{0, 0, 0}};
  std::vector<std::array<double, 3>> centroid(g.faces.size());
  const std::vector<double> area = internal::evaluated_face_areas(g);
  for(std::size_t f = 0; f < g.faces.size(); ++f) {
    const auto& ids = g.faces[f];
    if(ids.empty()) continue;
    std::array<double, 3> c = {{0, 0, 0}};
    for(std::size_t v : ids)
      for(int k = 0; k < 3; ++k) c[k] += g.points[v][k] / ids.size();
    centroid[f] = c;
    total_area += area[f];
    for(int k = 0; k < 3; ++k) centre[k] += area[f] * c[k];
  }
  if(!(total_area > 0) || count == 0) return std::numeric_limits<double>::quiet_NaN();
  for(int k = 0; k < 3; ++k) centre[k] /= total_area;
  double radius = 0;
  for(std::size_t f = 0; f < g.faces.size(); ++f) {
    double s = 0;
    for(int k = 0; k < 3; ++k) s += (centroid[f][k] - centre[k]) * (centroid[f][k] - centre[k]);
    radius += area[f] * std::sqrt(s);
  }
  radius /= total_area;
  return radius > 0 ? sum / count / radius : std::numeric_limits<double>::quiet_NaN();
}

/// The mean of `scores`, the benchmark's way: the cut discrepancy over the scores where it is
/// defined (NaN where it is nowhere), with their number in `cut_discrepancy_count`.
inline Segmentation_scores mean_scores(const std::vector<Segmentation_scores>& scores)
{
  Segmentation_scores mean;
  double cd_sum = 0;
  const double n = static_cast<double>(scores.size());
  for(const Segmentation_scores& s : scores) {
    mean.rand_error += s.rand_error / n;
    mean.hamming += s.hamming / n;
    mean.hamming_rm += s.hamming_rm / n;
    mean.hamming_rf += s.hamming_rf / n;
    mean.gce += s.gce / n;
    mean.lce += s.lce / n;
    if(std::isfinite(s.cut_discrepancy)) {
      cd_sum += s.cut_discrepancy;
      ++mean.cut_discrepancy_count;
    }
  }
  mean.cut_discrepancy =
      mean.cut_discrepancy_count ? cd_sum / mean.cut_discrepancy_count : std::numeric_limits<double>::quiet_NaN();
  return mean;
}

/// The benchmark's score of segmentation `labels`: the mean of its scores against each of the
/// `references` (`mean_scores()`). Labels, references and `area` are by face of the input,
/// which may differ from the faces of `tm` when it was triangulated: face t of `tm` comes from
/// input face `input_face[t]` (empty: the identity). The cut discrepancy runs on `tm`.
template <typename TriangleMesh>
Segmentation_scores mean_over_references(const TriangleMesh& tm, const std::vector<std::size_t>& labels,
                                         const std::vector<std::vector<std::size_t>>& references,
                                         const std::vector<double>& area,
                                         const std::vector<std::size_t>& input_face = std::vector<std::size_t>())
{
  auto on_mesh = [&](const std::vector<std::size_t>& l) {
    if(input_face.empty()) return l;
    std::vector<std::size_t> r(input_face.size());
    for(std::size_t t = 0; t < r.size(); ++t) r[t] = l[input_face[t]];
    return r;
  };
  const std::vector<std::size_t> labels_on_mesh = on_mesh(labels);
  std::vector<Segmentation_scores> scores;
  for(const std::vector<std::size_t>& reference : references) {
    Segmentation_scores s;
    s.rand_error = rand_index_error(labels, reference);
    s.hamming = hamming_distance(labels, reference, area, s.hamming_rm, s.hamming_rf);
    consistency_errors(labels, reference, s.gce, s.lce);
    s.cut_discrepancy = cut_discrepancy(tm, labels_on_mesh, on_mesh(reference));
    scores.push_back(s);
  }
  return mean_scores(scores);
}

/// The number of distinct labels.
inline std::size_t number_of_parts(const std::vector<std::size_t>& labels)
{
  std::vector<std::size_t> compact;
  return internal::compact_labels(labels, compact);
}

/// All metrics of segmentation `a` against reference `b` (both by face index) on `tm`.
template <typename TriangleMesh>
Segmentation_scores compare_segmentations(const TriangleMesh& tm, const std::vector<std::size_t>& a,
                                          const std::vector<std::size_t>& b)
{
  Segmentation_scores s;
  s.rand_error = rand_index_error(a, b);
  s.hamming = hamming_distance(a, b, face_areas(tm), s.hamming_rm, s.hamming_rf);
  consistency_errors(a, b, s.gce, s.lce);
  s.cut_discrepancy = cut_discrepancy(tm, a, b);
  return s;
}

} // namespace CGAL_ext

#endif // CGAL_EXT_SEGMENTATION_EVALUATION_SEGMENTATION_METRICS_H
