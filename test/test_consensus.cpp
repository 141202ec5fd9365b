// SPDX-License-Identifier: GPL-3.0-or-later
// The consensus of grids: the grids' resolutions, the disagreement between labelings, the medoid,
// the support of a part, and labels that do not depend on threads.

#include "segmentation_support.h"

#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <random>

using namespace test_support;
namespace P = CGAL_ext::parameters;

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
