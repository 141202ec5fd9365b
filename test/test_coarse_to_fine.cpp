// SPDX-License-Identifier: GPL-3.0-or-later
// Large meshes, coarse to fine: the simplified copy keeps the surface and its topology, and the
// labels carried to the mesh and refined there agree with a segmentation of the mesh itself.

#include "segmentation_support.h"

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

using namespace test_support;
namespace P = CGAL_ext::parameters;
namespace X = CGAL_ext::parameters::experimental;

namespace {

// The generated torso with five limbs, finely triangulated (about 25,000 faces).
const tools::Triangle_soup& fine_shape()
{
  static const tools::Triangle_soup soup =
      tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(5), 0.025);
  return soup;
}

} // namespace

TEST(CoarseToFine, TheSimplifiedCopyKeepsTheSurfaceAndItsTopology)
{
  const Mesh m = to_mesh(fine_shape());
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  CGAL_ext::internal::Simplified_copy copy;
  const std::size_t target = m.number_of_faces() / 10;
  ASSERT_TRUE(CGAL_ext::internal::simplified_copy(geometry, target, 2, copy));
  const auto& c = copy.mesh;
  EXPECT_LE(c.number_of_faces(), target + 1);
  EXPECT_GE(c.number_of_faces(), target - 2);
  // Closed, and of the same genus: the Euler characteristic is the mesh's.
  EXPECT_TRUE(CGAL::is_closed(c));
  const long euler = static_cast<long>(m.number_of_vertices()) - static_cast<long>(m.number_of_edges()) +
                     static_cast<long>(m.number_of_faces());
  EXPECT_EQ(static_cast<long>(c.number_of_vertices()) - static_cast<long>(c.number_of_edges()) +
                static_cast<long>(c.number_of_faces()),
            euler);
  // Every face of the mesh lies near the copy's face it was given (within two of the copy's
  // edges), and that face is one of the copy's; every copy face came from a face of the mesh.
  ASSERT_EQ(copy.coarse_face.size(), m.number_of_faces());
  ASSERT_EQ(copy.origin.size(), c.number_of_faces());
  for(std::size_t f = 0; f < copy.coarse_face.size(); ++f) {
    ASSERT_LT(copy.coarse_face[f], c.number_of_faces());
    const auto h = c.halfedge(CGAL_ext::internal::Simplified_surface::Face_index(
        static_cast<CGAL_ext::internal::Simplified_surface::size_type>(copy.coarse_face[f])));
    const auto& corners = geometry.faces[f];
    const CGAL_ext::internal::Simplification_kernel::Point_3 centroid(
        (geometry.points[corners[0]][0] + geometry.points[corners[1]][0] + geometry.points[corners[2]][0]) / 3,
        (geometry.points[corners[0]][1] + geometry.points[corners[1]][1] + geometry.points[corners[2]][1]) / 3,
        (geometry.points[corners[0]][2] + geometry.points[corners[1]][2] + geometry.points[corners[2]][2]) / 3);
    const CGAL_ext::internal::Simplification_kernel::Triangle_3 t(c.point(c.source(h)), c.point(c.target(h)),
                                                                  c.point(c.target(c.next(h))));
    ASSERT_LT(std::sqrt(CGAL::squared_distance(centroid, t)), 2 * copy.edge_length) << "face " << f;
  }
  for(std::size_t o : copy.origin) ASSERT_LT(o, m.number_of_faces());
}

TEST(CoarseToFine, GivesTheLimbsAndTheLabelsOfTheMeshItself)
{
  const auto& soup = fine_shape();
  const Mesh m = to_mesh(soup);
  const std::size_t coarse = m.number_of_faces() / 8;
  std::size_t parts = 0, full_parts = 0;
  CGAL_ext::Poisson_segmentation_statistics stats, full_stats;
  std::vector<CGAL_ext::Segmented_part> tree;
  const auto labels = segment(m, X::coarse_faces(coarse) | P::segmentation_statistics(&stats) |
                                     P::segmentation_hierarchy(&tree), &parts);
  const auto full = segment(m, X::coarse_faces(0) | P::segmentation_statistics(&full_stats), &full_parts);
  EXPECT_GT(stats.simplified_faces, 0u);
  EXPECT_LE(stats.simplified_faces, coarse + 1);
  EXPECT_EQ(full_stats.simplified_faces, 0u);
  EXPECT_EQ(parts, 6u);
  EXPECT_EQ(full_parts, 6u);
  EXPECT_LT(CGAL_ext::rand_index_error(labels, known_labels(soup)), 0.03);
  EXPECT_LT(CGAL_ext::rand_index_error(labels, full), 0.03);
  // The hierarchy counts the mesh's faces; the refinement made no island.
  ASSERT_EQ(tree.size(), parts);
  std::vector<std::size_t> faces(parts, 0);
  for(std::size_t l : labels) ++faces[l];
  for(std::size_t l = 0; l < parts; ++l) EXPECT_EQ(tree[l].faces, faces[l]) << l;
  // The copy's signature statistics stand for the mesh's; a signature map asked for is the
  // mesh's own, and changes no label.
  EXPECT_GT(stats.signature.max_signature, 0.0);
  EXPECT_NEAR(stats.signature.max_signature, full_stats.signature.max_signature,
              0.1 * full_stats.signature.max_signature);
  Mesh with_map = m;
  auto signature = with_map.add_property_map<Mesh::Face_index, double>("f:signature", 0.0).first;
  CGAL_ext::Poisson_segmentation_statistics map_stats;
  EXPECT_EQ(segment(with_map, X::coarse_faces(coarse) | P::signature_map(signature) | P::segmentation_statistics(&map_stats)),
            labels);
  double largest = 0;
  for(auto f : with_map.faces()) largest = (std::max)(largest, signature[f]);
  EXPECT_EQ(map_stats.signature.max_signature, largest);
  EXPECT_NEAR(largest, full_stats.signature.max_signature, 1e-12 * largest);
  // The default copy is used only above twice its size.
  CGAL_ext::Poisson_segmentation_statistics default_stats;
  segment(m, P::segmentation_statistics(&default_stats) | P::consensus_grids(1));
  EXPECT_EQ(default_stats.simplified_faces, m.number_of_faces() > 2 * CGAL_ext::defaults::coarse_faces
                                                ? CGAL_ext::defaults::coarse_faces
                                                : 0u);
}

// Depth d refines depth d - 1 coarse to fine too, the labels do not depend on the threads, and
// the hierarchy's parts are connected.
TEST(CoarseToFine, EveryDepthRefinesTheDepthAboveWhateverTheThreads)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  const auto coarse = X::coarse_faces(1000);
  std::vector<std::vector<std::size_t>> labels;
  for(int depth = 1; depth <= 3; ++depth) labels.push_back(segment(m, coarse | P::max_depth(depth) | P::threads(1)));
  EXPECT_EQ(labels[1], segment(m, coarse | P::threads(2)));
  for(std::size_t d = 1; d < labels.size(); ++d) {
    std::map<std::size_t, std::size_t> coarse_of;
    for(std::size_t f = 0; f < labels[d].size(); ++f)
      ASSERT_EQ(coarse_of.emplace(labels[d][f], labels[d - 1][f]).first->second, labels[d - 1][f])
          << "depth " << d + 1 << ", face " << f;
  }
  // Each label is one connected piece of faces.
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  const auto d = dual_graph_for(m, geometry, CGAL::parameters::default_values());
  const std::vector<std::size_t>& label = labels[1];
  std::vector<char> seen(label.size(), 0);
  std::size_t pieces = 0;
  for(std::size_t s = 0; s < label.size(); ++s) {
    if(seen[s]) continue;
    ++pieces;
    std::vector<std::size_t> stack = {s};
    seen[s] = 1;
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      d.for_each_neighbour(f, [&](std::size_t g, const CGAL_ext::internal::Dual_edge&) {
        if(!seen[g] && label[g] == label[f]) {
          seen[g] = 1;
          stack.push_back(g);
        }
      });
    }
  }
  EXPECT_EQ(pieces, *std::max_element(label.begin(), label.end()) + 1);
}

TEST(CoarseToFine, ACopyTooSmallIsRefused)
{
  Mesh m = to_mesh(fine_shape());
  auto labels = m.add_property_map<Mesh::Face_index, std::size_t>("f:label", 0).first;
  try {
    CGAL_ext::poisson_segmentation(m, labels, X::coarse_faces(500));
    FAIL() << "500 faces accepted";
  } catch(const CGAL_ext::Invalid_input_error& e) {
    EXPECT_EQ(e.parameter(), "coarse_faces");
  }
}

// The boundaries carried to the mesh are refined on the dual graph of the faces near them
// alone: the labels are those of the whole mesh's dual graph, and a band graph too narrow for
// the refinement's searches says so instead of giving other labels.
TEST(CoarseToFine, TheBandGraphRefinesAsTheWholeDualGraph)
{
  namespace I = CGAL_ext::internal;
  const auto& soup = fine_shape();
  const Mesh m = to_mesh(soup);
  const auto np = CGAL::parameters::default_values();
  const auto geometry = I::read_mesh_geometry(m, np);
  const I::Segmentation_settings settings = I::read_segmentation_settings(np);
  const std::size_t n = m.number_of_faces();
  // The limbs (level 1) and a part of limb 1 beyond the middle of its faces along x (level 2),
  // a cut on no crease, which the refinement moves.
  std::vector<int> carried(soup.labels.begin(), soup.labels.end());
  const int limbs = *std::max_element(carried.begin(), carried.end()) + 1;
  std::vector<double> x;
  for(std::size_t f = 0; f < n; ++f)
    if(carried[f] == 1) x.push_back(geometry.points[geometry.faces[f][0]][0]);
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  const double middle = x[x.size() / 2];
  const bool outwards = geometry.points[geometry.faces[0][0]][0] < middle;
  for(std::size_t f = 0; f < n; ++f)
    if(carried[f] == 1 && (geometry.points[geometry.faces[f][0]][0] > middle) == outwards) carried[f] = limbs;
  std::vector<CGAL_ext::Segmented_part> parts(static_cast<std::size_t>(limbs) + 1);
  for(std::size_t l = 0; l < parts.size(); ++l) parts[l].label = l;
  parts.back().parent = 1;
  parts.back().level = 2;
  const std::vector<std::size_t> main_parts = {0};
  const auto dual = I::build_dual_graph(m, geometry, np, settings.dual_graph);
  const double band = 0.05 * std::sqrt(I::dot3(I::sub(geometry.hi, geometry.lo), I::sub(geometry.hi, geometry.lo)));
  std::vector<double> area(n);
  for(std::size_t f = 0; f < n; ++f) area[f] = dual.area[f];

  I::Band_graph whole;
  whole.dual = dual;
  for(std::size_t f = 0; f < n; ++f) {
    whole.face_of_node.push_back(f);
    whole.node_of_face.push_back(f);
  }
  whole.next_to_outside.assign(n, 0);
  std::vector<int> expected = carried;
  CGAL_ext::Poisson_segmentation_statistics stats;
  ASSERT_TRUE(I::refine_transferred_boundaries(whole, area, expected, parts, main_parts, band, settings.refinement, stats));
  std::size_t moved = 0;
  for(const auto& r : stats.refinements) moved += r.moved_to_part + r.moved_to_main;
  EXPECT_GT(moved, 100u);
  EXPECT_EQ(stats.refinements.size(), parts.size() - 1);

  const I::Face_adjacency adjacency = I::face_adjacency(m, np, 1);
  bool refused = false;
  for(double radius = band / 4;; radius *= 2) {
    const I::Band_graph b = I::band_graph(m, geometry, np, settings.dual_graph, adjacency, carried, radius);
    if(radius == band / 4) EXPECT_LT(b.face_of_node.size(), n / 2);
    std::vector<int> label = carried;
    CGAL_ext::Poisson_segmentation_statistics band_stats;
    if(!I::refine_transferred_boundaries(b, area, label, parts, main_parts, band, settings.refinement, band_stats)) {
      EXPECT_FALSE(b.closed);
      refused = true;
      continue;
    }
    EXPECT_EQ(label, expected) << "radius " << radius / band << " bands";
    EXPECT_GE(radius, 2 * band); // the searches reach twice the band
    break;
  }
  EXPECT_TRUE(refused);
}
