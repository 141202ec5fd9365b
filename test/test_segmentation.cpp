// SPDX-License-Identifier: GPL-3.0-or-later
// The public poisson_segmentation(): generated shapes with known parts, the hierarchy of depths,
// invariance, determinism, threads, components, the Gorelick baseline and bad parameters.

#include "segmentation_support.h"

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>
#include <CGAL_ext/poisson_segmentation.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <map>
#include <optional>
#include <set>
#include <stdexcept>

using namespace test_support;
namespace P = CGAL_ext::parameters;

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
  EXPECT_EQ(stats.strategy, D::decomposition_strategy);
  EXPECT_EQ(stats.voxel_resolution, D::voxel_resolution);
  EXPECT_EQ(stats.signature.resolution, D::voxel_resolution);
  EXPECT_EQ(stats.signature.voxelizer, D::voxelizer);
  EXPECT_EQ(stats.signature.solver, D::poisson_solver);
  EXPECT_EQ(stats.signature.ring, D::signature_ring);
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
