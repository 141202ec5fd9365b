// SPDX-License-Identifier: GPL-3.0-or-later
// Stages 4 and 5 and the public poisson_segmentation(): Otsu and the peak face on hand-made
// sequences, generated shapes with known parts, invariance, determinism, refinement, and the
// decisions the paper leaves open.

#include "segmentation_support.h"

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/transform.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>

using namespace test_support;
namespace P = CGAL_ext::parameters;

namespace {

// The dual graph as the engine builds it for the named parameters `np`.
template <typename NamedParameters>
CGAL_ext::internal::Dual_graph dual_graph_for(const Mesh& m, const CGAL_ext::internal::Mesh_geometry& geometry,
                                              const NamedParameters& np)
{
  return CGAL_ext::internal::build_dual_graph(m, geometry, np, CGAL_ext::internal::read_segmentation_settings(np).dual_graph);
}

std::vector<std::size_t> known_labels(const tools::Triangle_soup& soup)
{
  return std::vector<std::size_t>(soup.labels.begin(), soup.labels.end());
}

// Boundary between labels: total shared-edge length and mean signed crease measure
// (+(1 - cos) on concave edges, -(1 - cos) on convex ones).
std::pair<double, double> boundary_measure(const CGAL_ext::internal::Dual_graph& d, const std::vector<std::size_t>& label)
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

} // namespace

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

TEST(Segmentation, RecoversTheLimbsOfGeneratedShapes)
{
  for(int limbs = 1; limbs <= 8; ++limbs) {
    const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(limbs));
    std::size_t parts = 0;
    const auto labels = segment(to_mesh(soup), &parts);
    EXPECT_EQ(parts, static_cast<std::size_t>(limbs) + 1) << limbs << " limbs";
    EXPECT_LT(CGAL_ext::rand_index_error(labels, known_labels(soup)), 0.03) << limbs << " limbs";
    // The main part (label 0) is the torso.
    std::size_t torso = 0, torso_main = 0;
    for(std::size_t f = 0; f < labels.size(); ++f)
      if(soup.labels[f] == 0) {
        ++torso;
        torso_main += labels[f] == 0;
      }
    EXPECT_GT(torso_main, 0.95 * torso) << limbs << " limbs";
    // The limbs have no parts: one level finds the same parts.
    std::size_t flat_parts = 0;
    const auto flat = segment(to_mesh(soup), P::max_depth(1), &flat_parts);
    EXPECT_EQ(flat_parts, static_cast<std::size_t>(limbs) + 1) << limbs << " limbs, depth 1";
    EXPECT_LT(CGAL_ext::rand_index_error(flat, known_labels(soup)), 0.03) << limbs << " limbs, depth 1";
  }
}

TEST(Segmentation, PartsOfPartsRefineTheFirstLevel)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  std::size_t flat_parts = 0, deep_parts = 0;
  std::vector<CGAL_ext::Segmented_part> flat_tree, tree;
  CGAL_ext::Poisson_segmentation_statistics stats;
  // At the defaults: the five grids vote at one depth whatever the depth asked for.
  const auto flat = segment(m, P::max_depth(1) | P::segmentation_hierarchy(&flat_tree), &flat_parts);
  const auto deep = segment(m, P::max_depth(2) | P::segmentation_hierarchy(&tree) | P::segmentation_statistics(&stats),
                            &deep_parts);
  // The default is two levels, and the elephant's parts have parts (its head and trunk).
  EXPECT_EQ(deep, segment(m));
  EXPECT_GT(deep_parts, flat_parts);
  EXPECT_EQ(stats.levels, 2);
  ASSERT_EQ(flat_tree.size(), flat_parts);
  for(const auto& part : flat_tree) {
    EXPECT_EQ(part.level, 1);
    EXPECT_EQ(part.parent, -1);
  }
  // Every part has its label, a parent one level up with a smaller label, and the faces it
  // reports; a level-1 part's w_diff passed the exit test, a deeper one's the parts' test.
  ASSERT_EQ(tree.size(), deep_parts);
  std::vector<std::size_t> faces(deep_parts, 0);
  for(std::size_t l : deep) ++faces[l];
  for(std::size_t l = 0; l < tree.size(); ++l) {
    EXPECT_EQ(tree[l].label, l);
    EXPECT_EQ(tree[l].faces, faces[l]) << l;
    if(tree[l].level == 1) {
      EXPECT_EQ(tree[l].parent, -1) << l;
      if(l > 0) EXPECT_GE(tree[l].w_diff, CGAL_ext::defaults::exit_threshold) << l;
    } else {
      ASSERT_GE(tree[l].parent, 0) << l;
      ASSERT_LT(static_cast<std::size_t>(tree[l].parent), l);
      EXPECT_EQ(tree[tree[l].parent].level, tree[l].level - 1) << l;
      EXPECT_GE(tree[l].w_diff, CGAL_ext::defaults::part_exit_threshold) << l;
    }
  }
  // Parts of parts only split parts: each label's ancestor at level 1 is its depth-1 label.
  for(std::size_t f = 0; f < deep.size(); ++f) {
    long l = static_cast<long>(deep[f]);
    while(tree[l].level > 1) l = tree[l].parent;
    ASSERT_EQ(static_cast<std::size_t>(l), flat[f]) << "face " << f;
  }
  // The paper's strategy is the paper's: one level.
  std::size_t paper_parts = 0;
  std::vector<CGAL_ext::Segmented_part> paper_tree;
  segment(m, P::decomposition_strategy(CGAL_ext::Decomposition_strategy::PAPER) | P::segmentation_hierarchy(&paper_tree),
          &paper_parts);
  for(const auto& part : paper_tree) EXPECT_EQ(part.level, 1);
}

// Every depth refines the one above it, on one grid and on the consensus's five, and a deeper
// hierarchy cut at a depth gives that depth's labels: the grids vote at one depth (2) whatever
// the depth asked for, so that every depth keeps the same grid.
TEST(Segmentation, EveryDepthRefinesTheDepthAbove)
{
  std::size_t meshes = 0;
  for(const char* name : {"elephant.off", "dino.off", "camel.off", "bull.off", "cactus.off"}) {
    Mesh m;
    if(!test_support::read_sample_mesh(name, m)) continue;
    ++meshes;
    for(int grids : {1, 5}) {
      std::vector<std::vector<std::size_t>> labels;
      std::vector<CGAL_ext::Segmented_part> tree;
      for(int depth = 1; depth <= 3; ++depth)
        labels.push_back(segment(m, P::consensus_grids(grids) | P::max_depth(depth) | P::segmentation_hierarchy(&tree)));
      for(std::size_t d = 1; d < labels.size(); ++d) {
        // Each part of depth d + 1 within one part of depth d: the map from fine to coarse labels
        // is a function.
        std::map<std::size_t, std::size_t> coarse_of;
        for(std::size_t f = 0; f < labels[d].size(); ++f)
          ASSERT_EQ(coarse_of.emplace(labels[d][f], labels[d - 1][f]).first->second, labels[d - 1][f])
              << name << ", " << grids << " grids, depth " << d + 1 << ", face " << f;
      }
      // The depth-3 tree cut at depth 1 and 2 groups the faces as those depths' labels do (a
      // one-to-one map between the two numberings).
      for(int depth = 1; depth <= 2; ++depth) {
        std::map<long, std::size_t> shallow_of;
        std::map<std::size_t, long> cut_of;
        for(std::size_t f = 0; f < labels[2].size(); ++f) {
          long l = static_cast<long>(labels[2][f]);
          while(tree[l].level > depth) l = tree[l].parent;
          const std::size_t shallow = labels[depth - 1][f];
          ASSERT_EQ(shallow_of.emplace(l, shallow).first->second, shallow) << name << ", depth " << depth << ", face " << f;
          ASSERT_EQ(cut_of.emplace(shallow, l).first->second, l) << name << ", depth " << depth << ", face " << f;
        }
      }
    }
  }
  if(meshes == 0) GTEST_SKIP() << "no sample meshes (install libcgal-demo, or set MESH_DIR)";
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

TEST(Segmentation, HierarchyParametersOutOfRangeAreRefused)
{
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(2)));
  auto refused = [&](const auto& np, const char* parameter) {
    try {
      segment(m, np);
      ADD_FAILURE() << parameter << " accepted";
    } catch(const CGAL_ext::Invalid_input_error& e) {
      EXPECT_EQ(e.parameter(), parameter);
    }
  };
  refused(P::max_depth(0), "max_depth");
  refused(P::experimental::part_exit_threshold(1.5), "part_exit_threshold");
  refused(P::experimental::part_exit_threshold(std::nan("")), "part_exit_threshold");
  refused(P::experimental::core_region_slack(-0.1), "core_region_slack");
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
    if(step.concave_share < 0) continue;
    ++judged;
    EXPECT_LT(step.concave_share, CGAL_ext::defaults::concave_cut_share);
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
    if(step.cut && step.extends_part == 0) EXPECT_GE(step.concave_share, CGAL_ext::defaults::concave_cut_share);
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

TEST(Segmentation, ConsistentUnderRigidMotionScaleAndShear)
{
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(5));
  const Mesh m = to_mesh(soup);
  const auto reference = segment(m);
  const double c = std::cos(0.6), s = std::sin(0.6);
  const std::vector<std::pair<const char*, Kernel::Aff_transformation_3>> transforms = {
      {"translation", Kernel::Aff_transformation_3(CGAL::TRANSLATION, Kernel::Vector_3(5.5, -2.25, 1.0))},
      {"rotation", Kernel::Aff_transformation_3(c, -s, 0, s, c, 0, 0, 0, 1)},
      {"rotation about x", Kernel::Aff_transformation_3(1, 0, 0, 0, c, -s, 0, s, c)},
      {"scale", Kernel::Aff_transformation_3(CGAL::SCALING, 7.3)},
      {"shear", Kernel::Aff_transformation_3(1, 0.15, 0, 0, 1, 0, 0, 0, 1)}};
  for(const auto& t : transforms) {
    std::size_t parts = 0;
    const auto labels = segment(transformed(m, t.second), &parts);
    EXPECT_EQ(parts, 6u) << t.first;
    EXPECT_LT(CGAL_ext::rand_index_error(labels, reference), 0.02) << t.first;
  }
}

TEST(Segmentation, SamePartsOnRealMeshesUnderRotationAndTranslation)
{
  // The grid lies in the shape's principal frame: a turned or moved copy gets the same grid up
  // to rounding, so the same parts (in the mesh's own axes, PAPER's, rotations flipped 0.15 of
  // the answer on average over the PSB).
  for(const char* name : {"elephant.off", "dino.off", "camel.off"}) {
    Mesh m;
    REQUIRE_SAMPLE_MESH(name, m);
    std::size_t parts = 0;
    const auto reference = segment(m, &parts);
    const std::vector<std::pair<const char*, Kernel::Aff_transformation_3>> motions = {
        {"about y by 0.5", rotation_about(0, 1, 0, 0.5)},
        {"about (1, 2, 3) by 1.2", rotation_about(1, 2, 3, 1.2)},
        {"about (-3, 1, 1) by 2.9", rotation_about(-3, 1, 1, 2.9)},
        {"translation", Kernel::Aff_transformation_3(CGAL::TRANSLATION, Kernel::Vector_3(3.5, -1.25, 0.5))}};
    for(const auto& motion : motions) {
      std::size_t moved_parts = 0;
      const auto labels = segment(transformed(m, motion.second), &moved_parts);
      EXPECT_EQ(moved_parts, parts) << name << " " << motion.first;
      EXPECT_LT(CGAL_ext::rand_index_error(labels, reference), 0.02) << name << " " << motion.first;
    }
    // The lengths count units of the diagonal: a scale changes nothing at all, a power of two
    // (exact in floating point) or not.
    for(double scale : {2.0, 3.7})
      EXPECT_EQ(segment(transformed(m, Kernel::Aff_transformation_3(CGAL::SCALING, scale))), reference)
          << name << " scaled by " << scale;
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
    a.first.for_each_neighbour(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge& e) {
      const auto p = centroid(f), q = centroid(g);
      const double exact = std::sqrt(CGAL_ext::internal::dot3(CGAL_ext::internal::sub(q, p), CGAL_ext::internal::sub(q, p)));
      EXPECT_EQ(e.length, std::round(e.length)); // whole units
      EXPECT_LE(std::abs(e.length * unit - exact), 0.5 * unit);
      ++edges;
    });
  EXPECT_GT(edges, 2 * n);
  // Without it (and with the paper's strategy), the mesh's own centroids.
  for(const auto& raw : {dual_graph_for(m, geometry, P::experimental::denoised_geodesics(false)),
                         dual_graph_for(m, geometry,
                                                              P::decomposition_strategy(CGAL_ext::Decomposition_strategy::PAPER))})
    for(std::size_t f = 0; f < n; f += 7)
      raw.for_each_neighbour(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge& e) {
        const auto& p = raw.centroid[f];
        const auto& q = raw.centroid[g];
        EXPECT_LE(std::abs(e.length * unit - std::sqrt(CGAL_ext::internal::dot3(CGAL_ext::internal::sub(q, p),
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
    for(std::size_t target : {n / 3, 2 * n / 3, from_a.settled().back()}) {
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
    std::vector<std::size_t> a = updated.settled(), b = full.settled();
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
        d.for_each_neighbour(path[i - 1], [&](std::size_t g, const CGAL_ext::internal::Dual_edge& e) {
          if(g == path[i]) edge = e.length;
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

TEST(Segmentation, AnEmptyOptionalIsTheDefaultAndTheStatisticsSayWhatWasUsed)
{
  using CGAL_ext::internal::read_segmentation_settings;
  namespace D = CGAL_ext::defaults;
  const auto paper = P::decomposition_strategy(CGAL_ext::Decomposition_strategy::PAPER);
  const std::optional<double> unset;
  const auto s = read_segmentation_settings(P::exit_threshold(unset) | P::max_depth(std::optional<int>()) | paper |
                                            P::experimental::principal_frame(std::optional<bool>()));
  EXPECT_EQ(s.decomposition.exit_threshold, D::exit_threshold_for(CGAL_ext::Decomposition_strategy::PAPER));
  EXPECT_EQ(s.max_depth, D::max_depth_for(CGAL_ext::Decomposition_strategy::PAPER));
  EXPECT_EQ(s.signature.in_principal_frame, D::principal_frame_for(CGAL_ext::Decomposition_strategy::PAPER));
  EXPECT_EQ(read_segmentation_settings(P::exit_threshold(std::optional<double>(0.3))).decomposition.exit_threshold, 0.3);
  EXPECT_THROW(read_segmentation_settings(P::exit_threshold(std::optional<double>(1.5))), CGAL_ext::Invalid_input_error);

  Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(3), 0.08));
  auto label = m.add_property_map<Mesh::Face_index, std::size_t>("f:label", 0).first;
  CGAL_ext::Poisson_segmentation_statistics stats;
  CGAL_ext::poisson_segmentation(m, label, P::exit_threshold(unset) | P::consensus_grids(1) | P::segmentation_statistics(&stats));
  EXPECT_EQ(stats.exit_threshold, D::exit_threshold);
  EXPECT_EQ(stats.max_depth, D::max_depth);
  EXPECT_EQ(stats.signature.principal_frame, D::principal_frame);
  EXPECT_EQ(stats.signature.interpolated_signature, D::interpolated_signature);
  EXPECT_EQ(stats.signature.surface_boundary, D::surface_boundary);
}

TEST(Segmentation, PrincipalFrameGivesTheSameGridToATurnedMesh)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  const Mesh turned = transformed(m, rotation_about(2, -1, 1, 0.8));
  auto statistics = [](const Mesh& mesh, bool frame) {
    CGAL_ext::Poisson_signature_statistics s;
    std::vector<double> w(mesh.number_of_faces());
    CGAL_ext::poisson_shape_signature(mesh, CGAL::make_property_map(w), P::experimental::principal_frame(frame) | P::statistics(&s));
    return s;
  };
  const auto a = statistics(m, true), b = statistics(turned, true);
  for(int i = 0; i < 3; ++i) EXPECT_EQ(a.grid_size[i], b.grid_size[i]);
  EXPECT_NEAR(double(a.inside_voxels), double(b.inside_voxels), 1e-3 * a.inside_voxels);
  // Along the mesh's own axes the turned copy's box, and so its grid, is another.
  const auto c = statistics(m, false), d = statistics(turned, false);
  EXPECT_NE(c.grid_size[0] * 10000 + c.grid_size[1] * 100 + c.grid_size[2],
            d.grid_size[0] * 10000 + d.grid_size[1] * 100 + d.grid_size[2]);
  // The paper's strategy voxelizes the mesh's bounding box, as the paper does.
  CGAL_ext::Poisson_segmentation_statistics paper;
  std::vector<std::size_t> labels(m.number_of_faces());
  CGAL_ext::poisson_segmentation(
      m, CGAL::make_property_map(labels), P::decomposition_strategy(CGAL_ext::Decomposition_strategy::PAPER) | P::segmentation_statistics(&paper));
  for(int i = 0; i < 3; ++i) EXPECT_EQ(paper.signature.grid_size[i], c.grid_size[i]);
}

TEST(Segmentation, Deterministic)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("dino.off", m);
  const auto first = segment(m);
  for(int run = 0; run < 3; ++run) EXPECT_EQ(segment(m), first);
}

TEST(Segmentation, EveryConsensusGridRunsOnceWhateverTheThreadCount)
{
  // The consensus hands its grids to the threads as they finish: each task once, a failure
  // reported by the calling thread, whichever thread met it.
  for(unsigned threads : {1u, 2u, 3u, 8u}) {
    std::vector<int> runs(7, 0);
    CGAL_ext::internal::for_each_task(runs.size(), threads, [&](std::size_t i) { ++runs[i]; });
    EXPECT_EQ(runs, std::vector<int>(7, 1)) << threads << " threads";
    EXPECT_THROW(CGAL_ext::internal::for_each_task(5, threads,
                                                   [](std::size_t i) {
                                                     if(i == 3) throw std::runtime_error("task 3");
                                                   }),
                 std::runtime_error);
  }
  CGAL_ext::internal::for_each_task(0, 2, [](std::size_t) { FAIL() << "no task to run"; });
}

TEST(Segmentation, AnyThreadCountGivesTheSameSignatureAndLabels)
{
  // Threads split the voxelization by grid columns, the signature by vertices and the dual graph
  // by faces: each range is computed as one thread would, so the count changes nothing, not even
  // the last bit. The elephant is subdivided twice (89k faces, 44k vertices) so that every one of
  // those stages splits (ranges of at least 20,000 faces, 5,000 vertices, 64 columns).
  Mesh elephant;
  REQUIRE_SAMPLE_MESH("elephant.off", elephant);
  CGAL::Subdivision_method_3::Loop_subdivision(elephant, CGAL::parameters::number_of_iterations(2));
  ASSERT_GT(elephant.number_of_faces(), 2 * 20000u);
  const Mesh torso = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(5)));
  for(const Mesh* m : std::vector<const Mesh*>{&elephant, &torso}) {
    auto signature = [m](int threads) {
      CGAL_ext::Poisson_signature_statistics s;
      std::vector<double> w(m->number_of_faces());
      CGAL_ext::poisson_shape_signature(*m, CGAL::make_property_map(w), P::threads(threads) | P::statistics(&s));
      EXPECT_EQ(s.threads, static_cast<unsigned>(threads));
      return w;
    };
    const auto one = signature(1);
    const auto labels = segment(*m, P::threads(1));
    for(int threads : {2, 3, 8}) {
      EXPECT_EQ(signature(threads), one) << threads << " threads";
      EXPECT_EQ(segment(*m, P::threads(threads)), labels) << threads << " threads";
    }
  }
  std::vector<double> w(torso.number_of_faces());
  EXPECT_THROW(CGAL_ext::poisson_shape_signature(torso, CGAL::make_property_map(w), P::threads(-1)),
               CGAL_ext::Invalid_input_error);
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
  const std::vector<std::size_t> order = search.settled();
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

TEST(Segmentation, SurfaceMeshAndPolyhedronAgree)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("hand.off", m);
  std::size_t parts = 0;
  const auto labels = segment(m, &parts);
  CGAL::Polyhedron_3<Kernel> poly;
  CGAL::copy_face_graph(m, poly);
  std::map<CGAL::Polyhedron_3<Kernel>::Face_handle, int> poly_labels;
  const std::size_t poly_parts = CGAL_ext::poisson_segmentation(poly, boost::make_assoc_property_map(poly_labels));
  EXPECT_EQ(poly_parts, parts);
  std::size_t f = 0;
  for(auto fh : faces(poly)) EXPECT_EQ(static_cast<std::size_t>(poly_labels[fh]), labels[f++]);
  EXPECT_GE(parts, 2u); // CGAL's hand is a fist: the thumb comes off
}

TEST(Segmentation, ComponentsAreSegmentedApartWithDisjointLabels)
{
  auto big = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4));
  auto small = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(2));
  // The soup has one grid, coarser on the small shape than its own: its limbs' coarse cuts land
  // farther from the junctions, beyond the reach of the crease test's refinement band, which
  // then refuses them. The test is of the components' bookkeeping, so it is made without it, at
  // exit thresholds for w_diff alone (the lower defaults rely on the crease test): 0.36 is above
  // the 1/3 of a capsule body's rounded end, which the default core region offers as a branch.
  const auto no_crease_test = P::experimental::concave_cut_share(0.0) | P::exit_threshold(0.36) | P::experimental::part_exit_threshold(0.6);
  const std::size_t alone_big = [&] { std::size_t k = 0; segment(to_mesh(big), no_crease_test, &k); return k; }();
  const std::size_t alone_small = [&] { std::size_t k = 0; segment(to_mesh(small), no_crease_test, &k); return k; }();
  // The small shape, shrunk and moved away, after the big one in the same soup.
  tools::Triangle_soup both = big;
  const std::size_t offset = both.points.size();
  for(const auto& p : small.points) both.points.push_back({{10 + 0.8 * p[0], 0.8 * p[1], 0.8 * p[2]}});
  for(const auto& t : small.triangles) both.triangles.push_back({{t[0] + offset, t[1] + offset, t[2] + offset}});
  CGAL_ext::Poisson_segmentation_statistics stats;
  std::size_t parts = 0;
  const auto labels = segment(to_mesh(both), P::segmentation_statistics(&stats) | no_crease_test, &parts);
  EXPECT_EQ(stats.components, 2u);
  EXPECT_EQ(parts, alone_big + alone_small);
  ASSERT_EQ(stats.main_part_labels.size(), 2u);
  EXPECT_EQ(stats.main_part_labels[0], 0u);             // the larger component first
  EXPECT_EQ(stats.main_part_labels[1], alone_big);
  std::set<std::size_t> first, second;
  for(std::size_t f = 0; f < big.triangles.size(); ++f) first.insert(labels[f]);
  for(std::size_t f = big.triangles.size(); f < labels.size(); ++f) second.insert(labels[f]);
  for(std::size_t l : first) EXPECT_EQ(second.count(l), 0u);
  EXPECT_EQ(first.size() + second.size(), parts); // dense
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

TEST(Segmentation, GorelickBaselineKeepsTheTorsoAsMainPart)
{
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4));
  std::size_t parts = 0;
  const auto labels = segment(to_mesh(soup), P::segmentation_method(CGAL_ext::Segmentation_method::GORELICK), &parts);
  EXPECT_GE(parts, 5u);
  std::size_t torso = 0, torso_main = 0;
  for(std::size_t f = 0; f < labels.size(); ++f)
    if(soup.labels[f] == 0) {
      ++torso;
      torso_main += labels[f] == 0;
    }
  EXPECT_GT(torso_main, 0.8 * torso);
}

TEST(Segmentation, BadParametersThrow)
{
  const Mesh m = to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 2));
  EXPECT_THROW(segment(m, P::exit_threshold(1.5)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::experimental::min_part_size(-0.1)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::experimental::refinement_band(0.0)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::experimental::max_part_fraction(0.0)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::consensus_grids(0)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::consensus_grids(16)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::experimental::cut_window(-0.1)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::experimental::cut_window(0.95)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::experimental::concave_cut_share(-0.1)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(m, P::experimental::concave_cut_share(1.5)), CGAL_ext::Invalid_input_error);
  // A ball has no limbs: one part.
  std::size_t parts = 0;
  segment(m, &parts);
  EXPECT_EQ(parts, 1u);
}

TEST(Consensus, GridsStepBySixteenthsAroundTheRequestedResolution)
{
  using CGAL_ext::internal::consensus_resolutions;
  EXPECT_EQ(consensus_resolutions(64, 5), (std::vector<int>{64, 60, 68, 56, 72}));
  EXPECT_EQ(consensus_resolutions(64, 1), (std::vector<int>{64}));
  EXPECT_EQ(consensus_resolutions(64, 2), (std::vector<int>{64, 60}));
  EXPECT_EQ(consensus_resolutions(16, 3), (std::vector<int>{16, 15, 17}));
  // Never below 2 voxels: the coarser side runs out first.
  EXPECT_EQ(consensus_resolutions(3, 4), (std::vector<int>{3, 2, 4, 5}));
}

TEST(Consensus, DisagreementIsTheAreaWeightedRandError)
{
  // Against the definition, pair by pair: the share of (area x area) of ordered pairs of faces
  // that one labeling puts together and the other apart, on random labelings and areas.
  std::mt19937 random(7);
  for(int trial = 0; trial < 20; ++trial) {
    const std::size_t n = 1 + random() % 40;
    std::vector<int> a(n), b(n);
    std::vector<double> area(n);
    for(std::size_t f = 0; f < n; ++f) {
      a[f] = static_cast<int>(random() % 4);
      b[f] = static_cast<int>(random() % 3);
      area[f] = 0.1 + (random() % 100) / 10.0;
    }
    double apart = 0, total = 0;
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = 0; j < n; ++j) {
        total += area[i] * area[j];
        if((a[i] == a[j]) != (b[i] == b[j])) apart += area[i] * area[j];
      }
    EXPECT_NEAR(CGAL_ext::internal::labeling_disagreement(a, b, area), apart / total, 1e-12);
  }
  // Names of parts do not matter; a part split in two halves of equal area: 2 (1/2)(1/2) / 1.
  const std::vector<double> unit(4, 1.0);
  EXPECT_EQ(CGAL_ext::internal::labeling_disagreement({0, 0, 1, 1}, {1, 1, 0, 0}, unit), 0.0);
  EXPECT_DOUBLE_EQ(CGAL_ext::internal::labeling_disagreement({0, 0, 0, 0}, {0, 0, 1, 1}, unit), 0.5);
}

TEST(Consensus, TheMedoidIsTheLabelingNearestTheOthers)
{
  const std::vector<double> area(6, 1.0);
  // Two agree, a third differs: one of the two (the first); with a unique middle one, that one.
  EXPECT_EQ(CGAL_ext::internal::medoid_labeling({{0, 0, 0, 1, 1, 1}, {0, 0, 0, 0, 1, 1}, {0, 0, 0, 0, 1, 1}}, area), 1u);
  EXPECT_EQ(CGAL_ext::internal::medoid_labeling({{0, 0, 0, 0, 0, 1}, {0, 0, 0, 0, 1, 1}, {0, 0, 0, 1, 1, 1}}, area), 1u);
  EXPECT_EQ(CGAL_ext::internal::medoid_labeling({{0, 1, 2, 3, 4, 5}}, area), 0u);
}

TEST(Consensus, SpreadIsTheMeanDisagreementOverAllPairs)
{
  std::mt19937 random(11);
  const std::size_t n = 30;
  std::vector<double> area(n);
  for(double& a : area) a = 0.5 + (random() % 10) / 4.0;
  std::vector<std::vector<int>> labelings(4, std::vector<int>(n));
  for(auto& l : labelings)
    for(int& x : l) x = static_cast<int>(random() % 3);
  double sum = 0;
  for(std::size_t i = 0; i < 4; ++i)
    for(std::size_t j = i + 1; j < 4; ++j) sum += CGAL_ext::internal::labeling_disagreement(labelings[i], labelings[j], area);
  double spread = -1;
  CGAL_ext::internal::medoid_labeling(labelings, area, &spread);
  EXPECT_NEAR(spread, sum / 6, 1e-15);
  CGAL_ext::internal::medoid_labeling({labelings[0]}, area, &spread);
  EXPECT_EQ(spread, 0.0);
}

TEST(Consensus, SupportCountsTheLabelingsThatMakeAPart)
{
  using CGAL_ext::internal::part_support;
  const std::vector<double> unit(6, 1.0);
  const std::vector<int> labels = {0, 0, 0, 1, 1, 2};
  // Itself: every part once. Names do not matter.
  EXPECT_EQ(part_support(labels, {labels, {2, 2, 2, 0, 0, 1}}, unit), (std::vector<int>{2, 2, 2}));
  // Part 1 = {3, 4} against {3, 4, 5}: Jaccard 2/3, a match; part 2 = {5} against it: 1/3, none.
  EXPECT_EQ(part_support(labels, {{0, 0, 0, 1, 1, 1}}, unit), (std::vector<int>{1, 1, 0}));
  // Exactly 1/2 matches: part 1 against {4}, part 2 against {3, 5}.
  EXPECT_EQ(part_support(labels, {{0, 0, 0, 1, 2, 1}}, unit), (std::vector<int>{1, 1, 1}));
  // Part 0 against {0, 1, 4, 5}: 2/5; part 1 against {2, 3}: 1/3; part 2 against {0, 1, 4, 5}: 1/4.
  EXPECT_EQ(part_support(labels, {{0, 0, 1, 1, 0, 0}}, unit), (std::vector<int>{0, 0, 0}));
  // By area, not by face count: {3, 4, 5} against {5} is 1/3 by count, 5/7 when face 5 weighs 5.
  const std::vector<double> area = {1, 1, 1, 1, 1, 5};
  EXPECT_EQ(part_support({0, 0, 0, 1, 1, 1}, {{0, 0, 0, 0, 0, 1}}, unit), (std::vector<int>{1, 0}));
  EXPECT_EQ(part_support({0, 0, 0, 1, 1, 1}, {{0, 0, 0, 0, 0, 1}}, area), (std::vector<int>{1, 1}));
}

TEST(Consensus, TheLabelsAreThoseOfOneGridAndDoNotDependOnThreads)
{
  // The consensus keeps one grid's segmentation as it is: the same labels as that grid alone,
  // and each grid runs as on its own, whatever the number of threads.
  for(const char* name : {"elephant.off", "dino.off"}) {
    Mesh m;
    REQUIRE_SAMPLE_MESH(name, m);
    CGAL_ext::Poisson_segmentation_statistics stats;
    const auto labels = segment(m, P::segmentation_statistics(&stats) | P::threads(1));
    EXPECT_EQ(stats.consensus_grids, std::size_t(CGAL_ext::defaults::consensus_grids)) << name;
    const std::vector<int> grids = CGAL_ext::internal::consensus_resolutions(64, 5);
    EXPECT_NE(std::find(grids.begin(), grids.end(), stats.consensus_resolution), grids.end()) << name;
    CGAL_ext::Poisson_segmentation_statistics alone;
    EXPECT_EQ(segment(m, P::consensus_grids(1) | P::voxel_resolution(stats.consensus_resolution) |
                             P::segmentation_statistics(&alone)),
              labels)
        << name << " at resolution " << stats.consensus_resolution;
    EXPECT_EQ(alone.consensus_resolution, stats.consensus_resolution);
    EXPECT_EQ(stats.parts, alone.parts);
    // The spread and the parts' support, against the five grids segmented one by one.
    std::vector<CGAL_ext::Segmented_part> tree, single_tree;
    segment(m, P::segmentation_hierarchy(&tree));
    segment(m, P::consensus_grids(1) | P::segmentation_hierarchy(&single_tree));
    std::vector<std::vector<int>> each;
    for(int resolution : grids) {
      const auto l = segment(m, P::consensus_grids(1) | P::voxel_resolution(resolution));
      each.emplace_back(l.begin(), l.end());
    }
    std::vector<double> area;
    for(auto f : faces(m)) area.push_back(CGAL::Polygon_mesh_processing::face_area(f, m));
    double spread = 0;
    CGAL_ext::internal::medoid_labeling(each, area, &spread);
    EXPECT_NEAR(stats.consensus_spread, spread, 1e-9) << name;
    EXPECT_GE(stats.consensus_spread, 0.0);
    EXPECT_LT(stats.consensus_spread, 0.5);
    const std::vector<int> support =
        CGAL_ext::internal::part_support(std::vector<int>(labels.begin(), labels.end()), each, area);
    ASSERT_EQ(tree.size(), stats.parts);
    for(const CGAL_ext::Segmented_part& part : tree) {
      EXPECT_EQ(part.support, support[part.label]) << name << ", part " << part.label;
      EXPECT_GE(part.support, 1); // its own grid has it
      EXPECT_LE(part.support, 5);
    }
    for(const CGAL_ext::Segmented_part& part : single_tree) EXPECT_EQ(part.support, 1);
    for(int threads : {2, 3}) EXPECT_EQ(segment(m, P::threads(threads)), labels) << name << ", " << threads << " threads";
  }
}

TEST(Consensus, TheSignatureIsTheRequestedGrids)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  std::vector<double> alone(m.number_of_faces()), with_consensus(m.number_of_faces());
  CGAL_ext::poisson_shape_signature(m, CGAL::make_property_map(alone));
  std::vector<std::size_t> labels(m.number_of_faces());
  CGAL_ext::Poisson_segmentation_statistics stats;
  CGAL_ext::poisson_segmentation(m, CGAL::make_property_map(labels),
                                 P::signature_map(CGAL::make_property_map(with_consensus)) |
                                     P::segmentation_statistics(&stats));
  EXPECT_EQ(with_consensus, alone);
  EXPECT_EQ(stats.signature.grid_size[0], 64);
}
