// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmark's metrics on hand-computed cases, identical and one-segment segmentations.

#include "test_support.h"

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>

using namespace test_support;

TEST(Metrics, HandComputedFourFaces)
{
  // a = {0,0,1,1}, b = {0,1,1,1}: sum C(n_a,2) = 2, sum C(n_b,2) = 3, sum C(n_ab,2) = 1.
  const std::vector<std::size_t> a = {0, 0, 1, 1}, b = {0, 1, 1, 1};
  EXPECT_DOUBLE_EQ(CGAL_ext::rand_index_error(a, b), (2.0 + 3.0 - 2.0) / 6.0);
  double gce = 0, lce = 0;
  CGAL_ext::consistency_errors(a, b, gce, lce);
  EXPECT_DOUBLE_EQ(gce, 1.0 / 4);   // min(1, 4/3) / 4
  EXPECT_DOUBLE_EQ(lce, 0.5 / 4);   // (0 + 1/2 + 0) / 4
  double rm = 0, rf = 0;
  EXPECT_DOUBLE_EQ(CGAL_ext::hamming_distance(a, b, {1, 1, 1, 1}, rm, rf), 0.25);
  EXPECT_DOUBLE_EQ(rm, 0.25);
  EXPECT_DOUBLE_EQ(rf, 0.25);
  // Area weighting: the face both disagree on weighs 3.
  CGAL_ext::hamming_distance(a, b, {1, 3, 1, 1}, rm, rf);
  // D12 = A - sum over b's segments of the best overlap: b_0 = {0} -> 1, b_1 = {1,2,3} -> a_0 (3): 6 - 4.
  EXPECT_DOUBLE_EQ(rm, 2.0 / 6);
  // D21 over a's segments: a_0 = {0,1} -> b_1 (3), a_1 = {2,3} -> b_1 (2): 6 - 5.
  EXPECT_DOUBLE_EQ(rf, 1.0 / 6);
}

TEST(Metrics, LabelsAreNamesNotNumbers)
{
  const std::vector<std::size_t> a = {0, 0, 1, 1, 2}, renamed = {7, 7, 3, 3, 0};
  EXPECT_DOUBLE_EQ(CGAL_ext::rand_index_error(a, renamed), 0.0);
  double gce = 1, lce = 1;
  CGAL_ext::consistency_errors(a, renamed, gce, lce);
  EXPECT_DOUBLE_EQ(gce, 0.0);
  EXPECT_DOUBLE_EQ(lce, 0.0);
}

TEST(Metrics, OneSegmentHasNoConsistencyErrorAndNoCut)
{
  const Mesh cube = to_mesh(tools::make_box({{0, 0, 0}}, {{1, 1, 1}}));
  const std::vector<std::size_t> one(12, 0);
  std::vector<std::size_t> halves(12, 0);
  for(std::size_t f = 6; f < 12; ++f) halves[f] = 1;
  double gce = 1, lce = 1;
  CGAL_ext::consistency_errors(one, halves, gce, lce);
  EXPECT_EQ(gce, 0.0);
  EXPECT_EQ(lce, 0.0);
  // One segment per face too.
  std::vector<std::size_t> each(12);
  for(std::size_t f = 0; f < 12; ++f) each[f] = f;
  CGAL_ext::consistency_errors(each, halves, gce, lce);
  EXPECT_EQ(gce, 0.0);
  EXPECT_EQ(lce, 0.0);
  EXPECT_TRUE(std::isnan(CGAL_ext::cut_discrepancy(cube, one, halves)));
  // 1 - RI of one segment against two halves: the 2 * C(6,2) = 30 pairs split apart of C(12,2) = 66.
  EXPECT_DOUBLE_EQ(CGAL_ext::rand_index_error(one, halves), 36.0 / 66.0);
  const auto s = CGAL_ext::compare_segmentations(cube, halves, halves);
  EXPECT_EQ(s.rand_error, 0.0);
  EXPECT_EQ(s.hamming, 0.0);
  EXPECT_EQ(s.cut_discrepancy, 0.0);
}

TEST(Metrics, CutDiscrepancyOnACube)
{
  // The face x = 1 against the face x = 0 of the unit cube: every cut vertex is one edge of
  // length 1 from the other cut; the average radius is sqrt(1/4 + 1/18) for every triangle.
  const auto soup = tools::make_box({{0, 0, 0}}, {{1, 1, 1}});
  const Mesh cube = to_mesh(soup);
  std::vector<std::size_t> a(12, 0), b(12, 0);
  for(std::size_t f = 0; f < 12; ++f) {
    bool all_x1 = true, all_x0 = true;
    for(std::size_t v : soup.triangles[f]) {
      all_x1 = all_x1 && soup.points[v][0] == 1;
      all_x0 = all_x0 && soup.points[v][0] == 0;
    }
    a[f] = all_x1;
    b[f] = all_x0;
  }
  EXPECT_NEAR(CGAL_ext::cut_discrepancy(cube, a, b), 1.0 / std::sqrt(0.25 + 1.0 / 18), 1e-12);
  EXPECT_EQ(CGAL_ext::cut_discrepancy(cube, a, a), 0.0);
}
