// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 4 and 5: Otsu and the peak face on hand-made sequences, the geodesics, the cut window,
// the core region, the crease test, the paper's strategy, and the refinement's cost and cuts.

#include "segmentation_support.h"

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <random>

using namespace test_support;
namespace P = CGAL_ext::parameters;

TEST(Otsu, SplitsTwoLevelsAndLocatesThePeakFace)
{
  const auto s = CGAL_ext::internal::split_path({9, 9, 9, 9, 9, 1, 1, 1});
  EXPECT_EQ(s.high_count, 5u);
  EXPECT_EQ(s.peak_index(CGAL_ext::Peak_face_rule::COUNT), 4u);
  EXPECT_EQ(s.peak_index(CGAL_ext::Peak_face_rule::LAST_HIGH), 4u);
  EXPECT_DOUBLE_EQ(s.w1, 9.0);
  EXPECT_DOUBLE_EQ(s.w2, 1.0);
  EXPECT_DOUBLE_EQ(s.w_diff, 8.0 / 9.0);
  EXPECT_GT(s.threshold, 1.0);
  EXPECT_LT(s.threshold, 9.0);
}

TEST(Otsu, CountAndLastHighDifferOnANoisyPath)
{
  // High values come back near the far end: the paper counts N1 = 5 faces from the core and
  // lands on a low face; the last-high rule takes the face of value 12.
  const auto s = CGAL_ext::internal::split_path({10, 11, 10, 9, 3, 2, 3, 12, 2});
  EXPECT_EQ(s.high_count, 5u);
  EXPECT_EQ(s.peak_index(CGAL_ext::Peak_face_rule::COUNT), 4u);
  EXPECT_EQ(s.peak_index(CGAL_ext::Peak_face_rule::LAST_HIGH), 7u);
  EXPECT_NEAR(s.w1, 52.0 / 5, 1e-12);
  EXPECT_NEAR(s.w2, 10.0 / 4, 1e-12);
}

TEST(Otsu, ConstantAndEmptyPathsDoNotSplit)
{
  EXPECT_EQ(CGAL_ext::internal::split_path({5, 5, 5, 5}).high_count, 0u);
  EXPECT_EQ(CGAL_ext::internal::split_path({5, 5, 5, 5}).w_diff, 0.0);
  EXPECT_EQ(CGAL_ext::internal::split_path({}).high_count, 0u);
  EXPECT_EQ(CGAL_ext::internal::split_path({0, 0, 0}).w_diff, 0.0); // all-zero signatures: no division by 0
  // Two equal classes: every threshold between them is optimal; the lowest is taken.
  EXPECT_EQ(CGAL_ext::internal::otsu_threshold_bin({0, 0, 1, 1}, 0, 1), 0);
}

TEST(Otsu, TheEndsOfTheRangeLandInTheEndBins)
{
  // The histogram normalizes to [0, 255]: the maximum is bin 255 and the minimum bin 0 whatever
  // their last bits (PSB 389's path maximum, 0.010641396212824073 over a minimum of 0.0080297...,
  // fell in bin 254 in its file's axes and 255 turned, and the path split elsewhere).
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(1e-3, 1e-1);
  for(int i = 0; i < 10000; ++i) {
    const double lo = value(random), hi = lo + value(random);
    EXPECT_EQ(CGAL_ext::internal::histogram_bin(hi, lo, hi), 255) << lo << " " << hi;
    EXPECT_EQ(CGAL_ext::internal::histogram_bin(lo, lo, hi), 0) << lo << " " << hi;
  }
}

TEST(Segmentation, TheCoreRegionIsNeverCut)
{
  // Distances are measured from the core region, which stays in the main part: a region of every
  // face leaves nothing to cut; a small one still finds the limbs of the generated shape.
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4));
  const Mesh m = to_mesh(soup);
  std::size_t all_core = 0, small_core = 0;
  segment(m, P::experimental::core_region_slack(10.0) | P::max_depth(1), &all_core);
  EXPECT_EQ(all_core, 1u);
  const auto labels = segment(m, P::experimental::core_region_slack(0.05) | P::max_depth(1), &small_core);
  EXPECT_GE(small_core, 5u);
  EXPECT_LT(CGAL_ext::rand_index_error(labels, known_labels(soup)), 0.1);
}

TEST(Segmentation, PaperStrategyStopsAtTheFirstFailedTest)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  std::vector<CGAL_ext::Decomposition_step> log;
  std::size_t parts = 0;
  segment(m, P::decomposition_strategy(CGAL_ext::Decomposition_strategy::PAPER) | P::decomposition_log(&log) |
                 P::experimental::min_part_size(0.0) | P::refine_boundaries(false),
          &parts);
  ASSERT_FALSE(log.empty());
  for(std::size_t i = 0; i + 1 < log.size(); ++i) {
    EXPECT_TRUE(log[i].cut) << i;
    EXPECT_GE(log[i].w_diff, CGAL_ext::defaults::paper_exit_threshold) << i; // the paper's 0.4 by default
    EXPECT_EQ(log[i].extends_part, 0) << i;
  }
  EXPECT_FALSE(log.back().cut);
  EXPECT_EQ(parts, log.size()); // every pass but the last cut a part, plus the main part

  // The package's strategy goes on past failed branches and finds more parts.
  std::vector<CGAL_ext::Decomposition_step> all;
  std::size_t more = 0;
  segment(m, P::decomposition_log(&all), &more);
  EXPECT_GT(all.size(), log.size());
  EXPECT_GT(more, parts);
  std::size_t failed = 0;
  for(const auto& s : all) failed += !s.cut;
  EXPECT_GT(failed, 1u);
}

TEST(Segmentation, AConvexShapeHasNoConcaveCreaseToCutAt)
{
  // An ellipsoid's ends have a low signature, so w_diff alone cuts them off; but every edge of
  // a convex shape folds outwards, so no cut can lie on a concave crease.
  const Mesh m = transformed(to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 4)),
                             Kernel::Aff_transformation_3(1, 0, 0, 0, 1, 0, 0, 0, 3));
  std::size_t without_test = 0, with_test = 0;
  segment(m, P::experimental::concave_cut_share(0.0), &without_test);
  EXPECT_GT(without_test, 1u);
  std::vector<CGAL_ext::Decomposition_step> log;
  segment(m, P::decomposition_log(&log), &with_test);
  EXPECT_EQ(with_test, 1u);
  std::size_t judged = 0;
  for(const auto& step : log) {
    EXPECT_FALSE(step.cut);
    if(step.concave_turning < 0) continue;
    ++judged;
    EXPECT_LT(step.concave_share, CGAL_ext::defaults::concave_cut_share);
    EXPECT_LT(step.concave_turning, CGAL_ext::defaults::concave_turning_degrees);
    EXPECT_STREQ(step.reason, "the cut lies on no concave crease");
  }
  EXPECT_GT(judged, 0u);
  // The generated torso's limbs meet it at concave creases: every first-level cut passes.
  const Mesh torso = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4)));
  log.clear();
  segment(torso, P::decomposition_log(&log) | P::max_depth(1) | P::consensus_grids(1));
  std::size_t cuts = 0;
  for(const auto& step : log) {
    cuts += step.cut;
    if(step.cut && step.extends_part == 0)
      EXPECT_TRUE(step.concave_share >= CGAL_ext::defaults::concave_cut_share ||
                  step.concave_turning >= CGAL_ext::defaults::concave_turning_degrees);
  }
  EXPECT_GE(cuts, 4u);
}

TEST(Segmentation, TheCreaseTestsDenoisingKeepsFlatFacesFlatAndSmoothsNoise)
{
  // A flat patch of irregular triangles: steps along the normals leave every point where it is
  // (free steps would move the interior points along the plane).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  CGAL_ext::internal::Mesh_geometry flat;
  const int k = 8;
  for(int i = 0; i <= k; ++i)
    for(int j = 0; j <= k; ++j) {
      const bool interior = i > 0 && i < k && j > 0 && j < k;
      flat.points.push_back({{i + (interior ? jitter(rng) : 0.0), j + (interior ? jitter(rng) : 0.0), 0.0}});
    }
  for(int i = 0; i < k; ++i)
    for(int j = 0; j < k; ++j) {
      const std::size_t a = static_cast<std::size_t>(i * (k + 1) + j), b = a + 1, c = a + k + 1, d = c + 1;
      flat.faces.push_back({a, c, d});
      flat.faces.push_back({a, d, b});
    }
  EXPECT_EQ(CGAL_ext::internal::denoised_points(flat, CGAL_ext::defaults::crease_denoising_steps), flat.points);
  // A sphere with noise along its radii comes out rounder, and about as large.
  const auto sphere = tools::make_icosphere({{0, 0, 0}}, 1.0, 4);
  CGAL_ext::internal::Mesh_geometry noisy;
  std::normal_distribution<double> noise(0.0, 0.01);
  for(const auto& q : sphere.points) {
    const double r = 1 + noise(rng), len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    noisy.points.push_back({{q[0] * r / len, q[1] * r / len, q[2] * r / len}});
  }
  for(const auto& t : sphere.triangles) noisy.faces.push_back({t[0], t[1], t[2]});
  auto radius_spread = [](const std::vector<std::array<double, 3>>& points, double& mean) {
    mean = 0;
    std::vector<double> radius;
    for(const auto& q : points) radius.push_back(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]));
    for(double r : radius) mean += r / radius.size();
    double variance = 0;
    for(double r : radius) variance += (r - mean) * (r - mean) / radius.size();
    return std::sqrt(variance);
  };
  double mean_before = 0, mean_after = 0;
  const double before = radius_spread(noisy.points, mean_before);
  const double after = radius_spread(
      CGAL_ext::internal::denoised_points(noisy, CGAL_ext::defaults::crease_denoising_steps), mean_after);
  EXPECT_LT(after, 0.5 * before);
  EXPECT_NEAR(mean_after, mean_before, 0.01);
}

TEST(Segmentation, TheCreaseTestDenoisesANoisyMeshMoreAndAScaledCopyAlike)
{
  // Vertex noise along the radii of a sphere of edge length 0.07: none, 2% and 15% of an edge.
  const auto sphere = tools::make_icosphere({{0, 0, 0}}, 1.0, 4);
  const auto with_noise = [&](double sigma, double scale, double shift) {
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, sigma);
    CGAL_ext::internal::Mesh_geometry g;
    for(const auto& q : sphere.points) {
      const double r = 1 + (sigma > 0 ? noise(rng) : 0.0), len = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
      g.points.push_back({{scale * q[0] * r / len + shift, scale * q[1] * r / len - shift, scale * q[2] * r / len}});
    }
    for(const auto& t : sphere.triangles) g.faces.push_back({t[0], t[1], t[2]});
    return g;
  };
  using CGAL_ext::internal::crease_denoising_steps;
  const int least = CGAL_ext::defaults::crease_denoising_steps, most = CGAL_ext::defaults::max_crease_denoising_steps;
  EXPECT_EQ(crease_denoising_steps(with_noise(0, 1, 0)), least);
  const int slight = crease_denoising_steps(with_noise(0.0014, 1, 0));
  const int strong = crease_denoising_steps(with_noise(0.01, 1, 0));
  EXPECT_EQ(slight, least);
  EXPECT_GT(strong, least);
  EXPECT_LE(strong, most);
  // A ratio of lengths: the same steps for a copy scaled by 1000 and moved, on any thread count.
  EXPECT_EQ(crease_denoising_steps(with_noise(0.01, 1000, 3000), 2), strong);
}

TEST(Segmentation, TheCreaseTestOnTheBranchAgreesWithAWholeMeshRefinement)
{
  // The crease test refines a branch on the branch and its band only; a copy of the labels
  // refined by stage 5's `refine_part_boundary` and scanned face by face must give the same share.
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4));
  const Mesh m = to_mesh(soup);
  const auto r = CGAL_ext::internal::compute_poisson_signature(m, CGAL::parameters::default_values(), CGAL_ext::internal::read_signature_settings(CGAL::parameters::default_values()));
  const auto dual = dual_graph_for(m, *r.geometry, CGAL::parameters::default_values());
  const std::size_t n = dual.number_of_faces();
  // Limb 1 already a part; judged: the first half of limb 2's faces by index (an arbitrary
  // piece, not a clean cut) and the whole of limb 3.
  std::vector<int> label(n, 0);
  std::vector<char> remaining(n, 1);
  for(std::size_t f = 0; f < n; ++f)
    if(soup.labels[f] == 1) {
      label[f] = 1;
      remaining[f] = 0;
    }
  const std::size_t remaining_faces = static_cast<std::size_t>(std::count(remaining.begin(), remaining.end(), 1));
  CGAL_ext::internal::Refinement_parameters rp;
  CGAL_ext::internal::Refinement_workspace workspace(dual);
  for(int limb : {2, 3}) {
    std::vector<std::size_t> branch;
    for(std::size_t f = 0; f < n; ++f)
      if(soup.labels[f] == limb) branch.push_back(f);
    if(limb == 2) branch.resize(branch.size() / 2);
    const std::vector<int> before = label;
    const double local = CGAL_ext::internal::refined_concave_share(dual, label, branch, remaining, remaining_faces, 2, rp,
                                                                 CGAL_ext::defaults::concave_crease_degrees, workspace);
    EXPECT_EQ(label, before) << limb;
    EXPECT_EQ(std::count(workspace.node.begin(), workspace.node.end(), -1), static_cast<long>(n)) << limb;
    std::vector<int> trial = label;
    for(std::size_t f : branch) trial[f] = 2;
    CGAL_ext::internal::refine_part_boundary(dual, trial, 2, rp, workspace);
    std::vector<std::size_t> every_face(n);
    for(std::size_t f = 0; f < n; ++f) every_face[f] = f;
    const double whole = CGAL_ext::internal::concave_boundary_share(dual, trial, 2, every_face,
                                                                    CGAL_ext::defaults::concave_crease_degrees);
    EXPECT_EQ(local, whole) << limb;
    // A limb meets the torso at a concave crease; half a limb's faces make a cut across it.
    if(limb == 3) EXPECT_GE(whole, CGAL_ext::defaults::concave_cut_share);
    else EXPECT_LT(whole, 1.0);
  }
}

namespace {

// A polycube of unit cells (x, y, z), each cell's exposed sides split into n x n squares of two
// triangles, outward.
tools::Triangle_soup polycube(const std::vector<std::array<int, 3>>& cells, int n)
{
  tools::Triangle_soup soup;
  std::map<std::array<long, 3>, std::size_t> index;
  auto vertex = [&](std::array<long, 3> p) {
    auto it = index.emplace(p, soup.points.size());
    if(it.second) soup.points.push_back({double(p[0]) / n, double(p[1]) / n, double(p[2]) / n});
    return it.first->second;
  };
  auto filled = [&](std::array<int, 3> c) { return std::find(cells.begin(), cells.end(), c) != cells.end(); };
  for(const auto& c : cells)
    for(int axis = 0; axis < 3; ++axis)
      for(int side : {-1, 1}) {
        std::array<int, 3> next = c;
        next[axis] += side;
        if(filled(next)) continue;
        // (u, v, axis) is right-handed for side +1; swapped for side -1, so the normal points out.
        int u = (axis + 1) % 3, v = (axis + 2) % 3;
        if(side < 0) std::swap(u, v);
        for(int i = 0; i < n; ++i)
          for(int j = 0; j < n; ++j) {
            auto corner = [&](int di, int dj) {
              std::array<long, 3> p;
              p[axis] = long(c[axis] + (side > 0 ? 1 : 0)) * n;
              p[u] = long(c[u]) * n + i + di;
              p[v] = long(c[v]) * n + j + dj;
              return vertex(p);
            };
            const std::size_t a = corner(0, 0), b = corner(1, 0), q = corner(1, 1), d = corner(0, 1);
            soup.triangles.push_back({a, b, q});
            soup.triangles.push_back({a, q, d});
          }
      }
  soup.labels.assign(soup.triangles.size(), 0);
  return soup;
}

// The crease test's turning across the cut x = 1 of a polycube (the faces beyond it judged as
// a branch), in degrees, and the refined cut's concave share (-1 when the turning reaches
// `enough`, which skips the refinement).
std::pair<double, double> turning_at_x1(const std::vector<std::array<int, 3>>& cells, int n,
                                        double enough = std::numeric_limits<double>::infinity())
{
  const Mesh m = to_mesh(polycube(cells, n));
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  const auto dual = dual_graph_for(m, geometry, CGAL::parameters::default_values());
  const std::size_t faces = dual.number_of_faces();
  std::vector<int> label(faces, 0);
  std::vector<char> remaining(faces, 1);
  std::vector<std::size_t> branch;
  for(std::size_t f = 0; f < faces; ++f)
    if(dual.centroid[f][0] > 1 + 1e-9) branch.push_back(f);
  CGAL_ext::internal::Refinement_parameters rp;
  CGAL_ext::internal::Refinement_workspace workspace(dual);
  double turning = -1;
  const double share = CGAL_ext::internal::refined_concave_share(
      dual, label, branch, remaining, faces, 1, rp, CGAL_ext::defaults::concave_crease_degrees, workspace, &turning,
      CGAL_ext::defaults::concave_turning_window, enough);
  return {turning, share};
}
} // namespace

TEST(Segmentation, TheTurningOfACutSeesCreasesThatTheShareMisses)
{
  // Polycubes cut at x = 1. A straight box turns by nothing there. An L's arm: a quarter of the
  // cut runs along the 90-degree inner corner, so the surface turns by 22.5 degrees on average,
  // read low on a coarse mesh (its denoised crease spreads beyond the window), and the refined
  // share is that quarter. A T's arm has two such corners: 45 degrees, kept by the turning.
  for(int n : {4, 8, 16}) {
    const auto box = turning_at_x1({{0, 0, 0}, {1, 0, 0}}, n);
    const auto l = turning_at_x1({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, n);
    const auto t = turning_at_x1({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}}, n);
    EXPECT_LT(box.first, 1.0) << n;
    EXPECT_EQ(box.second, 0.0) << n;
    EXPECT_GT(l.first, 5.0) << n;
    EXPECT_LT(l.first, 22.5) << n;
    EXPECT_NEAR(l.second, 0.25, 1e-9) << n;
    EXPECT_LT(l.second, CGAL_ext::defaults::concave_cut_share) << n;
    EXPECT_GT(t.first, l.first + 10) << n;
    EXPECT_GE(t.first, CGAL_ext::defaults::concave_turning_degrees) << n;
    EXPECT_LT(t.first, 45.0) << n;
    // The crease test does not refine a cut that the turning keeps; the turning is the same.
    const double enough = CGAL_ext::defaults::concave_turning_degrees;
    EXPECT_EQ(turning_at_x1({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}}, n, enough), std::make_pair(t.first, -1.0));
    EXPECT_EQ(turning_at_x1({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, n, enough),
              std::make_pair(l.first, l.first >= enough ? -1.0 : l.second))
        << n;
  }
}

TEST(Segmentation, GeodesicsOfATurnedMeshAreExactlyTheOriginals)
{
  // Paths of equal length (a regular triangulation has many) stay exactly equal in a turned
  // copy, so Dijkstra breaks their ties alike: the lengths are whole units, rounded from
  // centroid distances that agree to the last few bits. Before, rounding broke them at random
  // and PSB 310, a bust, lost a fifth of its answer when turned.
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  const Mesh turned = transformed(m, rotation_about(1, 2, 3, 1.2));
  auto geometry_of = [](const Mesh& mesh) {
    auto geometry = CGAL_ext::internal::read_mesh_geometry(mesh, CGAL::parameters::default_values());
    CGAL_ext::internal::move_to_principal_frame(geometry);
    return geometry;
  };
  auto dual_of = [&](const Mesh& mesh) {
    const auto geometry = geometry_of(mesh);
    return std::make_pair(dual_graph_for(mesh, geometry, CGAL::parameters::default_values()),
                          CGAL_ext::internal::path_length_unit(geometry));
  };
  const auto a = dual_of(m), b = dual_of(turned);
  const double unit = a.second;
  EXPECT_EQ(unit, a.first.length_unit);
  EXPECT_NEAR(unit, b.second, 1e-12 * unit);
  EXPECT_EQ(b.second, b.first.length_unit);
  // Each length is the denoised surface's centroid distance (`denoised_geodesics`), in whole units.
  const auto geometry = geometry_of(m);
  const auto denoised = CGAL_ext::internal::denoised_points(geometry, CGAL_ext::defaults::crease_denoising_steps);
  auto centroid = [&](std::size_t f) {
    std::array<double, 3> c = {{0, 0, 0}};
    for(std::size_t v : geometry.faces[f])
      for(int k = 0; k < 3; ++k) c[k] += denoised[v][k] / geometry.faces[f].size();
    return c;
  };
  const std::size_t n = a.first.number_of_faces();
  std::size_t edges = 0;
  for(std::size_t f = 0; f < n; ++f)
    a.first.for_each_neighbour_and_length(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge&, double length) {
      const auto p = centroid(f), q = centroid(g);
      const double exact = std::sqrt(CGAL_ext::internal::dot3(CGAL_ext::internal::sub(q, p), CGAL_ext::internal::sub(q, p)));
      EXPECT_EQ(length, std::round(length)); // whole units
      EXPECT_LE(std::abs(length * unit - exact), 0.5 * unit);
      ++edges;
    });
  EXPECT_GT(edges, 2 * n);
  // Without it (and with the paper's strategy), the mesh's own centroids.
  for(const auto& raw : {dual_graph_for(m, geometry, P::experimental::denoised_geodesics(false)),
                         dual_graph_for(m, geometry,
                                                              P::decomposition_strategy(CGAL_ext::Decomposition_strategy::PAPER))})
    for(std::size_t f = 0; f < n; f += 7)
      raw.for_each_neighbour_and_length(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge&, double length) {
        const auto& p = raw.centroid[f];
        const auto& q = raw.centroid[g];
        EXPECT_LE(std::abs(length * unit - std::sqrt(CGAL_ext::internal::dot3(CGAL_ext::internal::sub(q, p),
                                                                                CGAL_ext::internal::sub(q, p)))),
                  0.5 * unit);
      });
  const std::vector<char> every(n, 1);
  // The unit scales with the mesh: a copy turned and scaled by 3.7 counts the same units.
  const auto c = dual_of(transformed(turned, Kernel::Aff_transformation_3(CGAL::SCALING, 3.7)));
  EXPECT_NEAR(c.second, 3.7 * unit, 1e-12 * unit);
  CGAL_ext::internal::Geodesic_search from_a(a.first), from_b(b.first), from_c(c.first);
  for(std::size_t source : {std::size_t(0), n / 2, n - 1}) {
    from_a.run({source}, every);
    from_b.run({source}, every);
    from_c.run({source}, every);
    EXPECT_EQ(from_a.distances(), from_b.distances()) << source;
    EXPECT_EQ(from_a.distances(), from_c.distances()) << source;
    EXPECT_EQ(from_a.settled(), from_b.settled()) << source;
    EXPECT_EQ(from_a.settled(), from_c.settled()) << source;
    for(std::size_t target : {n / 3, 2 * n / 3, static_cast<std::size_t>(from_a.settled().back())}) {
      EXPECT_EQ(from_a.path_to(target), from_b.path_to(target)) << source << " to " << target;
      EXPECT_EQ(from_a.path_to(target), from_c.path_to(target)) << source << " to " << target;
    }
  }
}

TEST(Segmentation, GeodesicsAfterACutAreThoseOfAFullSearch)
{
  // The decomposition takes each cut part out of the search from the core and searches again
  // only the faces whose path ran through it: the distances and the settled faces must be those
  // of a new search on what is left, whatever is taken out (a limb, a ring that cuts the rest in
  // two, scattered faces), and the paths real shortest paths.
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  const auto d = dual_graph_for(m, geometry, CGAL::parameters::default_values());
  const std::size_t n = d.number_of_faces();
  const std::vector<std::size_t> sources = {n / 2, n / 2 + 1};
  std::vector<char> allowed(n, 1);
  CGAL_ext::internal::Geodesic_search updated(d), full(d);
  updated.run(sources, allowed);
  const std::vector<double> first = updated.distances();
  const double farthest = first[updated.settled().back()];
  CGAL_ext::internal::Geodesic_search from_far(d);
  from_far.run({updated.settled().back()}, allowed);
  using Removal = std::function<bool(std::size_t)>;
  const std::vector<std::pair<std::string, Removal>> removals = {
      {"a limb", [&](std::size_t f) { return from_far.distance(f) < 0.3 * farthest; }},
      {"a ring", [&](std::size_t f) { return first[f] > 0.4 * farthest && first[f] < 0.45 * farthest; }},
      {"scattered faces", [&](std::size_t f) { return f % 37 == 5; }}};
  for(const auto& removal : removals) {
    std::size_t taken = 0;
    for(std::size_t f = 0; f < n; ++f)
      if(allowed[f] && removal.second(f) && std::find(sources.begin(), sources.end(), f) == sources.end()) {
        allowed[f] = 0;
        ++taken;
      }
    ASSERT_GT(taken, 0u) << removal.first;
    const std::vector<double> before = updated.distances();
    updated.run_after_removal(sources, allowed);
    full.run(sources, allowed);
    EXPECT_EQ(updated.distances(), full.distances()) << removal.first;
    EXPECT_NE(updated.distances(), before) << removal.first << ": some path should have run through it";
    CGAL_ext::internal::Geodesic_search::Face_list a = updated.settled(), b = full.settled();
    for(std::size_t i = 1; i < a.size(); ++i) ASSERT_LE(updated.distance(a[i - 1]), updated.distance(a[i])) << removal.first;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << removal.first;
    a = updated.reached();
    b = full.reached();
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << removal.first;
    // Whole-unit lengths add up exactly along a path.
    for(std::size_t target = 0; target < n; target += 97) {
      if(!allowed[target] || !(updated.distance(target) < std::numeric_limits<double>::infinity())) continue;
      const std::vector<std::size_t> path = updated.path_to(target);
      ASSERT_TRUE(std::find(sources.begin(), sources.end(), path.front()) != sources.end());
      double length = 0;
      for(std::size_t i = 1; i < path.size(); ++i) {
        ASSERT_TRUE(allowed[path[i]]);
        double edge = -1;
        d.for_each_neighbour_and_length(path[i - 1], [&](std::size_t g, const CGAL_ext::internal::Dual_edge&, double length) {
          if(g == path[i]) edge = length;
        });
        ASSERT_GE(edge, 0) << "not neighbours";
        length += edge;
      }
      EXPECT_EQ(length, updated.distance(target)) << removal.first << ", face " << target;
    }
  }
  // The ring leaves the far side unreachable.
  EXPECT_LT(updated.settled().size(), static_cast<std::size_t>(std::count(allowed.begin(), allowed.end(), 1)));
  // After a search stopped at a radius, a full one.
  updated.run(sources, allowed, 0.2 * farthest);
  allowed[updated.settled().back()] = 0;
  updated.run_after_removal(sources, allowed);
  full.run(sources, allowed);
  EXPECT_EQ(updated.distances(), full.distances());
}

TEST(Segmentation, DenoisedGeodesicsHardlyMoveUnderVertexNoise)
{
  // Noise of 0.1% of the diagonal along the normals (the stability benchmark's) lengthens every
  // dual edge of a fine mesh by its zigzag; measured on the denoised surface the distances stay
  // near the clean mesh's, as they must for the far faces and the cuts not to move.
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  // At the PSB's resolution (22k faces): on the elephant's own 5.6k faces the noise is small
  // against the edges and moves either length by 0.1%.
  CGAL::Subdivision_method_3::Loop_subdivision(m, CGAL::parameters::number_of_iterations(1));
  Mesh noisy = m;
  {
    const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
    const double diagonal = std::sqrt(CGAL_ext::internal::dot3(CGAL_ext::internal::sub(geometry.hi, geometry.lo),
                                                               CGAL_ext::internal::sub(geometry.hi, geometry.lo)));
    std::mt19937 random(11);
    for(auto v : vertices(noisy)) {
      const auto normal = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, m);
      // A uniform offset of the benchmark's standard deviation: sqrt(3) sigma wide each way.
      const double offset = 1e-3 * diagonal * std::sqrt(3.0) * (2.0 * random() / random.max() - 1);
      noisy.point(v) = noisy.point(v) + offset * normal;
    }
  }
  auto distances = [](const Mesh& mesh, bool denoised) {
    const auto geometry = CGAL_ext::internal::read_mesh_geometry(mesh, CGAL::parameters::default_values());
    const auto d = dual_graph_for(mesh, geometry, P::experimental::denoised_geodesics(denoised));
    CGAL_ext::internal::Geodesic_search search(d);
    search.run({0}, std::vector<char>(d.number_of_faces(), 1));
    std::vector<double> lengths = search.distances(); // in units of each mesh's own diagonal
    for(double& x : lengths) x *= d.length_unit;
    return lengths;
  };
  auto mean_relative_change = [&](bool denoised) {
    const auto clean = distances(m, denoised), moved = distances(noisy, denoised);
    double sum = 0;
    std::size_t count = 0;
    for(std::size_t f = 0; f < clean.size(); ++f)
      if(clean[f] > 0) {
        sum += std::abs(moved[f] - clean[f]) / clean[f];
        ++count;
      }
    return sum / count;
  };
  const double raw = mean_relative_change(false), denoised = mean_relative_change(true);
  EXPECT_GT(raw, 0.002) << "the noise should lengthen the mesh's own paths";
  EXPECT_LT(denoised, 0.5 * raw) << raw;
}

TEST(Segmentation, TheCutIsTheShortestContourInItsWindow)
{
  // Against a brute force: contours {f : dist(f) < r} of a search from a limb's tip measured
  // from scratch, every one in the narrow windows, 150 spread over each wide one.
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4)));
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  const auto dual = dual_graph_for(m, geometry, CGAL::parameters::default_values());
  const std::size_t n = dual.number_of_faces();
  const std::vector<char> remaining(n, 1);
  CGAL_ext::internal::Geodesic_search search(dual);
  search.run({0}, remaining);
  const std::size_t far = search.settled().back();
  search.run({far}, remaining);
  const CGAL_ext::internal::Geodesic_search::Face_list order = search.settled();
  const std::vector<double>& dist = search.distances();
  std::vector<char> in_core(n, 0), inside(n, 0);
  const std::size_t core = order[order.size() * 3 / 4];
  in_core[core] = 1;
  std::vector<std::array<double, 3>> edges; // the two faces' distances and the shared edge's length
  for(std::size_t f = 0; f < n; ++f)
    dual.for_each_neighbour(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge& e) {
      edges.push_back({{dist[f], dist[g], e.shared_edge_length}});
    });
  auto contour_length = [&](double r) {
    double length = 0;
    for(const auto& e : edges)
      if(e[0] < r && !(e[1] < r)) length += e[2];
    return length;
  };
  int moved = 0;
  for(double fraction : {0.1, 0.3, 0.5, 0.7}) {
    const double radius = dist[order[static_cast<std::size_t>(fraction * order.size())]];
    for(double window : {0.0, 0.01, 0.1, 0.4}) {
      const double lo = radius * (1 - window), hi = radius * (1 + window);
      const double chosen = CGAL_ext::internal::shortest_contour_radius(dual, order, dist, remaining, in_core, radius,
                                                                          lo, hi, inside);
      std::vector<double> candidates;
      for(std::size_t f : order)
        if(dist[f] >= lo && dist[f] <= hi && dist[f] <= dist[core]) candidates.push_back(dist[f]);
      const std::size_t step = (std::max)(std::size_t(1), candidates.size() / 150);
      const double chosen_length = contour_length(chosen);
      double best = contour_length(radius);
      for(std::size_t i = 0; i < candidates.size(); i += step) best = (std::min)(best, contour_length(candidates[i]));
      if(step == 1) EXPECT_NEAR(chosen_length, best, 1e-9 * best) << fraction << " " << window;
      EXPECT_LE(chosen_length, best * (1 + 1e-9)) << fraction << " " << window;
      EXPECT_TRUE(chosen >= lo && chosen <= (std::min)(hi, dist[core])) << fraction << " " << window;
      if(window == 0.0) EXPECT_EQ(chosen, radius);
      moved += chosen != radius;
    }
    EXPECT_TRUE(std::all_of(inside.begin(), inside.end(), [](char c) { return c == 0; }));
  }
  EXPECT_GT(moved, 0); // some window holds a shorter contour than the peak face's
}

TEST(Segmentation, ZeroSignatureFacesDoNotBreakTheDecomposition)
{
  // A limb thinner than a voxel has signature 0 (no inside voxel in reach): here limb 2's
  // faces are set to 0 by hand and the stages run on that signature.
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4));
  Mesh m = to_mesh(soup);
  const auto r = CGAL_ext::internal::compute_poisson_signature(m, CGAL::parameters::default_values(), CGAL_ext::internal::read_signature_settings(CGAL::parameters::default_values()));
  std::vector<double> signature;
  for(auto f : m.faces()) signature.push_back(soup.labels[f.idx()] == 2 ? 0.0 : r.face_signature[f.idx()]);
  const auto dual = dual_graph_for(m, *r.geometry, CGAL::parameters::default_values());
  const std::vector<char> all(signature.size(), 1);
  std::vector<int> label;
  CGAL_ext::internal::Decomposition_parameters p;
  // The default core face (Eq. 10's lands on a junction spike of these shapes, see the README).
  p.core_face = CGAL_ext::internal::deepest_voxel_core(
                    dual, *r.geometry, r.grid, r.solution.potential,
                    CGAL_ext::internal::voxel_regions(r.grid, r.solution.potential), CGAL_ext::defaults::signature_ring,
                    signature, all)
                    .face;
  CGAL_ext::internal::recursive_decomposition(dual, signature, all, p, label);
  std::size_t parts = CGAL_ext::internal::merge_small_parts(dual, label, signature.size() / 100);
  CGAL_ext::internal::Refinement_workspace workspace(dual);
  for(int part = 1; part < static_cast<int>(parts); ++part)
    CGAL_ext::internal::refine_part_boundary(dual, label, part, {}, workspace);
  CGAL_ext::internal::keep_parts_connected(dual, label);
  parts = CGAL_ext::internal::merge_small_parts(dual, label, signature.size() / 100);
  EXPECT_EQ(parts, 5u);
  for(int l : label) {
    EXPECT_GE(l, 0);
    EXPECT_LT(l, static_cast<int>(parts));
  }
  // The zero limb is a part of its own.
  std::map<int, std::size_t> of_limb;
  for(std::size_t f = 0; f < label.size(); ++f)
    if(soup.labels[f] == 2) ++of_limb[label[f]];
  const auto best = std::max_element(of_limb.begin(), of_limb.end(),
                                     [](const auto& a, const auto& b) { return a.second < b.second; });
  EXPECT_NE(best->first, 0);
  // A signature that is 0 everywhere: one part, no division by zero.
  const std::vector<double> zero(signature.size(), 0.0);
  EXPECT_EQ(CGAL_ext::internal::recursive_decomposition(dual, zero, all, p, label), 1u);
}

TEST(Segmentation, TheRefinementCostIsTheLesserOfTheMeshsAndTheDenoisedSurfaces)
{
  CGAL_ext::internal::Dual_edge noisy; // folded by noise, flat once denoised
  noisy.cos_angle = std::cos(0.3);
  noisy.concave = true;
  noisy.denoised_cos_angle = static_cast<float>(std::cos(0.02));
  noisy.denoised_concave = false;
  CGAL_ext::internal::Dual_edge crease = noisy; // sharp on the mesh, spread once denoised
  crease.cos_angle = std::cos(0.5);
  crease.denoised_cos_angle = static_cast<float>(std::cos(0.6));
  crease.denoised_concave = true;
  using CGAL_ext::internal::crease_cost;
  EXPECT_EQ(crease_cost(noisy, 0.3, false), 1 - noisy.cos_angle);
  EXPECT_EQ(crease_cost(noisy, 0.3, true), 0.3 * (1 - static_cast<double>(noisy.denoised_cos_angle)));
  EXPECT_EQ(crease_cost(crease, 0.3, true), 1 - crease.cos_angle);
  // On by default, off for the paper's strategy (its Eq. 14 reads the mesh), either way on request.
  using CGAL_ext::internal::read_segmentation_settings;
  const auto paper = P::decomposition_strategy(CGAL_ext::Decomposition_strategy::PAPER);
  EXPECT_TRUE(read_segmentation_settings(CGAL::parameters::default_values()).refinement.denoised_creases);
  EXPECT_TRUE(read_segmentation_settings(CGAL::parameters::default_values()).decomposition.refinement.denoised_creases);
  EXPECT_FALSE(read_segmentation_settings(paper).refinement.denoised_creases);
  EXPECT_TRUE(read_segmentation_settings(paper | P::experimental::refinement_denoised_creases(true)).refinement.denoised_creases);
  EXPECT_FALSE(read_segmentation_settings(P::experimental::refinement_denoised_creases(false)).refinement.denoised_creases);
}

TEST(Segmentation, RefinementMovesCutsOntoConcaveCreasesWithoutLengthening)
{
  std::vector<Mesh> meshes;
  for(int limbs : {3, 6}) meshes.push_back(to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(limbs))));
  for(const Mesh& m : meshes) {
    const auto coarse = segment(m, P::refine_boundaries(false));
    const auto refined = segment(m);
    const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
    const auto dual = dual_graph_for(m, geometry, CGAL::parameters::default_values());
    const auto before = boundary_measure(dual, coarse), after = boundary_measure(dual, refined);
    EXPECT_GT(after.second, before.second + 0.01); // more concave on average
    EXPECT_LE(after.first, before.first);          // and not longer
  }
}

TEST(Segmentation, APartDecomposedInPlaceGetsTheLabelsOfItsCopy)
{
  // A part of more than half the graph is decomposed again on the graph itself, its faces
  // marked; a smaller one on a copy of its faces. The same torso both ways: on the shape's own
  // graph (in place) and on a graph holding the shape twice, the second copy unlabelled, where
  // the torso is under half (a copy). Its second-level labels must be the same.
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4));
  Mesh m = to_mesh(soup);
  const auto np = CGAL::parameters::default_values();
  const auto r = CGAL_ext::internal::compute_poisson_signature(m, np, CGAL_ext::internal::read_signature_settings(np));
  const auto dual = dual_graph_for(m, *r.geometry, np);
  const std::size_t n = dual.number_of_faces();
  std::vector<int> label(soup.labels.begin(), soup.labels.end()); // the torso 0, the limbs 1..
  const int parts = *std::max_element(label.begin(), label.end()) + 1;
  const std::size_t torso = static_cast<std::size_t>(std::count(label.begin(), label.end(), 0));
  ASSERT_GT(2 * torso, n); // in place on the shape's own graph...
  ASSERT_LT(2 * torso, 2 * n); // ...and on a copy when the graph holds the shape twice

  // The graph twice: the same edges, lengths and faces, the second copy's indices shifted by n.
  CGAL_ext::internal::Dual_graph twice;
  std::vector<std::pair<std::size_t, std::size_t>> ends;
  std::vector<CGAL_ext::internal::Dual_edge> props;
  for(std::size_t copy = 0; copy < 2; ++copy)
    for(std::size_t f = 0; f < n; ++f)
      dual.for_each_neighbour_and_length(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge& e, double length) {
        ends.emplace_back(copy * n + f, copy * n + g);
        props.push_back(e);
        twice.edge_length.push_back(static_cast<std::uint32_t>(length));
      });
  twice.graph = CGAL_ext::internal::Dual_graph::Graph(boost::edges_are_sorted, ends.begin(), ends.end(), props.begin(), 2 * n);
  for(std::size_t copy = 0; copy < 2; ++copy) {
    twice.centroid.insert(twice.centroid.end(), dual.centroid.begin(), dual.centroid.end());
    twice.normal.insert(twice.normal.end(), dual.normal.begin(), dual.normal.end());
    twice.area.insert(twice.area.end(), dual.area.begin(), dual.area.end());
  }
  twice.length_unit = dual.length_unit;
  std::vector<double> signature = r.face_signature;
  std::vector<double> signature_twice = signature;
  signature_twice.insert(signature_twice.end(), signature.begin(), signature.end());
  std::vector<int> label_twice = label;
  label_twice.resize(2 * n, -1);

  CGAL_ext::internal::Level_parameters p;
  p.min_faces = n / 100;
  p.part_exit_threshold = 0.1; // cuts on the torso, so that there is something to compare
  p.decomposition.min_concave_share = 0;
  const auto subdivide = [&](const CGAL_ext::internal::Dual_graph& d, const std::vector<double>& s, std::vector<int>& l) {
    std::vector<CGAL_ext::internal::Part_node> nodes(static_cast<std::size_t>(parts));
    std::vector<CGAL_ext::Decomposition_step> log;
    CGAL_ext::Poisson_segmentation_statistics stats;
    CGAL_ext::internal::subdivide_parts(d, s, l, nodes, 1, p, log, stats);
    return nodes.size();
  };
  const std::size_t in_place = subdivide(dual, signature, label);
  const std::size_t on_copies = subdivide(twice, signature_twice, label_twice);
  EXPECT_EQ(in_place, on_copies);
  std::size_t torso_cut = 0;
  for(std::size_t f = 0; f < n; ++f) {
    EXPECT_EQ(label[f], label_twice[f]) << "face " << f;
    torso_cut += soup.labels[f] == 0 && label[f] != 0;
  }
  EXPECT_GT(torso_cut, 0u); // the torso was decomposed again, not left whole
  for(std::size_t f = n; f < 2 * n; ++f) EXPECT_EQ(label_twice[f], -1);
}
