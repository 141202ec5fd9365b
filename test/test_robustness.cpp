// SPDX-License-Identifier: GPL-3.0-or-later
// Awkward and bad input for the library: open meshes, orientation, overlapping shells, huge and
// tiny coordinates, meshes with no volume or non-finite points, and the memory bound.

#include "segmentation_support.h"

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>
#include <CGAL_ext/voxelize.h>
#include <CGAL_ext/poisson_segmentation.h>
#include <tools/input_mesh.h>

#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/transform.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <limits>
#include <set>

using namespace test_support;
namespace P = CGAL_ext::parameters;

namespace {

// The mesh without the faces around the vertex farthest along `direction` (their 2-ring): a
// hole at a limb's tip. `kept` receives, per remaining face, its index in `m`.
Mesh with_hole(const Mesh& m, const std::array<double, 3>& direction, std::vector<std::size_t>& kept)
{
  Mesh::Vertex_index tip;
  double best = -std::numeric_limits<double>::infinity();
  for(auto v : m.vertices()) {
    const Point& p = m.point(v);
    const double d = p.x() * direction[0] + p.y() * direction[1] + p.z() * direction[2];
    if(d > best) {
      best = d;
      tip = v;
    }
  }
  std::set<Mesh::Face_index> removed;
  std::set<Mesh::Vertex_index> ring = {tip};
  for(int r = 0; r < 2; ++r) {
    std::set<Mesh::Vertex_index> next = ring;
    for(auto v : ring)
      for(auto f : CGAL::faces_around_target(m.halfedge(v), m))
        if(f != Mesh::null_face()) {
          removed.insert(f);
          for(auto w : CGAL::vertices_around_face(m.halfedge(f), m)) next.insert(w);
        }
    ring = next;
  }
  // Built anew, face by face: collect_garbage() would not keep the faces' order.
  Mesh open;
  for(auto v : m.vertices()) open.add_vertex(m.point(v));
  kept.clear();
  for(auto f : m.faces()) {
    if(removed.count(f)) continue;
    std::vector<Mesh::Vertex_index> ids;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) ids.push_back(v);
    open.add_face(ids);
    kept.push_back(f.idx());
  }
  return open;
}

CGAL_ext::Poisson_signature_statistics signature_statistics(const Mesh& m, bool principal_frame = true)
{
  Mesh copy = m;
  auto w = copy.add_property_map<Mesh::Face_index, double>("f:w", 0).first;
  CGAL_ext::Poisson_signature_statistics s;
  CGAL_ext::poisson_shape_signature(copy, w, P::statistics(&s) | P::experimental::principal_frame(principal_frame));
  return s;
}

} // namespace

TEST(Robustness, HolesAreClosedForTheInsideTest)
{
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(5));
  const Mesh closed = to_mesh(soup);
  std::size_t closed_parts = 0;
  const auto closed_labels = segment(closed, CGAL::parameters::default_values(), &closed_parts);
  const auto closed_stats = signature_statistics(closed);
  for(const std::array<double, 3>& direction : {std::array<double, 3>{{1, 0, 0}}, std::array<double, 3>{{0, 0, 1}},
                                                 std::array<double, 3>{{-0.3, 1, 0.2}}}) {
    std::vector<std::size_t> kept;
    const Mesh open = with_hole(closed, direction, kept);
    ASSERT_FALSE(CGAL::is_closed(open));
    const auto stats = signature_statistics(open);
    EXPECT_EQ(stats.holes_closed, 1u);
    EXPECT_GT(stats.border_edges, 6u);
    // The fan closes the hole about where the surface was: nearly the same volume.
    EXPECT_NEAR(double(stats.inside_voxels), double(closed_stats.inside_voxels), 0.003 * closed_stats.inside_voxels);
    std::size_t parts = 0;
    const auto labels = segment(open, CGAL::parameters::default_values(), &parts);
    EXPECT_EQ(parts, closed_parts);
    std::vector<std::size_t> truth, reference;
    for(std::size_t f : kept) {
      truth.push_back(soup.labels[f]);
      reference.push_back(closed_labels[f]);
    }
    EXPECT_LT(CGAL_ext::rand_index_error(labels, truth), 0.03);
    EXPECT_LT(CGAL_ext::rand_index_error(labels, reference), 0.02);
    EXPECT_THROW(segment(open, P::close_holes(false)), CGAL_ext::Invalid_input_error);
  }
}

TEST(Robustness, ARealOpenMeshIsClosedLikeItsHole)
{
  Mesh mushroom;
  REQUIRE_SAMPLE_MESH("mushroom.off", mushroom);
  ASSERT_FALSE(CGAL::is_closed(mushroom));
  const auto stats = signature_statistics(mushroom);
  EXPECT_EQ(stats.holes_closed, 1u);
  // Open at the bottom of its stem: closed, the stem is solid, nothing is thinner than a voxel.
  const auto along_mesh_axes = signature_statistics(mushroom, false);
  EXPECT_GT(along_mesh_axes.inside_voxels, 40000u);
  EXPECT_EQ(stats.zero_signature_faces, 0u);
  // The grid in the principal frame holds the same volume.
  auto volume = [](const CGAL_ext::Poisson_signature_statistics& s) { return s.inside_voxels * std::pow(s.voxel_size, 3); };
  EXPECT_NEAR(volume(stats), volume(along_mesh_axes), 0.03 * volume(along_mesh_axes));
}

TEST(Robustness, OrientationDoesNotMatter)
{
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4)));
  Mesh inverted = m;
  CGAL::Polygon_mesh_processing::reverse_face_orientations(inverted);
  const auto a = CGAL_ext::voxelize(m), b = CGAL_ext::voxelize(inverted);
  EXPECT_EQ(a.inside_flags(), b.inside_flags());
  EXPECT_EQ(segment(m, CGAL::parameters::default_values()), segment(inverted, CGAL::parameters::default_values()));
}

TEST(Robustness, OverlappingShellsEncloseTheirUnion)
{
  // Two unit cubes overlapping in a 0.5 x 1 x 1 slab, as one mesh of two components: parity
  // would leave the slab outside; the winding number counts it twice, inside.
  tools::Triangle_soup soup = tools::make_box({{0, 0, 0}}, {{1, 1, 1}});
  const tools::Triangle_soup second = tools::make_box({{0.5, 0.0, 0.0}}, {{1.5, 1, 1}});
  const std::size_t offset = soup.points.size();
  soup.points.insert(soup.points.end(), second.points.begin(), second.points.end());
  for(auto t : second.triangles) soup.triangles.push_back({{t[0] + offset, t[1] + offset, t[2] + offset}});
  soup.labels.resize(soup.triangles.size(), 0);
  const Mesh m = to_mesh(soup);
  const CGAL_ext::Voxel_grid grid = CGAL_ext::voxelize(m, P::voxel_resolution(64));
  EXPECT_NEAR(grid.inside_volume(), 1.5, 0.03);
  EXPECT_TRUE(grid.is_inside(grid.cell(0, 0.75), grid.cell(1, 0.5), grid.cell(2, 0.5)));
}

TEST(Robustness, HugeAndTinyCoordinatesGiveTheSameParts)
{
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(5)));
  std::size_t parts = 0;
  const auto reference = segment(m, CGAL::parameters::default_values(), &parts);
  // The geometry is computed with at the shape's own size (a power of two), so that squares of
  // 1e-200 or 1e200 neither underflow nor overflow: the very labels at every scale, and the
  // signature scaled by s^2 (as long as that is a double).
  Mesh with_signature = m;
  auto reference_signature = with_signature.add_property_map<Mesh::Face_index, double>("f:w", 0).first;
  CGAL_ext::poisson_segmentation(with_signature, with_signature.add_property_map<Mesh::Face_index, std::size_t>("f:l", 0).first,
                                 P::signature_map(reference_signature) | P::consensus_grids(1));
  for(const double scale : {1e-200, 1e-100, 1e-6, 3.7, 1e6, 1e100, 1e200}) {
    Mesh scaled = m;
    CGAL::Polygon_mesh_processing::transform(Kernel::Aff_transformation_3(CGAL::SCALING, scale), scaled);
    std::size_t k = 0;
    const auto labels = segment(scaled, CGAL::parameters::default_values(), &k);
    EXPECT_EQ(k, parts) << scale;
    EXPECT_EQ(labels, reference) << scale;
    auto signature = scaled.add_property_map<Mesh::Face_index, double>("f:w", 0).first;
    CGAL_ext::poisson_segmentation(scaled, scaled.add_property_map<Mesh::Face_index, std::size_t>("f:l", 0).first,
                                   P::signature_map(signature) | P::consensus_grids(1));
    if(std::abs(std::log10(scale)) < 100)
      for(auto f : m.faces())
        EXPECT_NEAR(signature[f] / (scale * scale), reference_signature[f], 1e-9 * reference_signature[f]) << scale;
  }
  // Far from the origin: 1e6 away, the shape (about 3 units) keeps 10 digits of precision.
  Mesh far = m;
  CGAL::Polygon_mesh_processing::transform(Kernel::Aff_transformation_3(CGAL::TRANSLATION, Kernel::Vector_3(1e6, -2e6, 3e6)), far);
  std::size_t k = 0;
  const auto labels = segment(far, CGAL::parameters::default_values(), &k);
  EXPECT_EQ(k, parts);
  EXPECT_LT(CGAL_ext::rand_index_error(labels, reference), 0.01);
}

// A body with no limb is one part, however few or many its faces: no cut of a convex surface
// lies on a concave crease (on a tetrahedron, denoising folds the faces through each other: such
// faces keep the mesh's own folds).
TEST(Robustness, ConvexBodiesAreOnePart)
{
  std::vector<std::pair<std::string, tools::Triangle_soup>> bodies;
  tools::Triangle_soup tetrahedron;
  tetrahedron.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}};
  tetrahedron.triangles = {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}};
  bodies.emplace_back("tetrahedron", tetrahedron);
  bodies.emplace_back("box", tools::make_box({{0, 0, 0}}, {{1, 2, 3}}));
  for(int subdivisions : {0, 1, 3, 5})
    bodies.emplace_back("icosphere " + std::to_string(subdivisions), tools::make_icosphere({{0, 0, 0}}, 1, subdivisions));
  for(const auto& [name, soup] : bodies) {
    std::size_t parts = 0;
    segment(to_mesh(soup), CGAL::parameters::default_values(), &parts);
    EXPECT_EQ(parts, 1u) << name;
    // The same body at an extreme scale, and on one grid.
    tools::Triangle_soup tiny = soup;
    for(auto& p : tiny.points)
      for(double& x : p) x *= 1e-200;
    segment(to_mesh(tiny), P::consensus_grids(1), &parts);
    EXPECT_EQ(parts, 1u) << name << " scaled by 1e-200";
  }
}

TEST(Robustness, NoVolumeAndNonFinitePointsAreRefused)
{
  Mesh flat;
  const auto a = flat.add_vertex(Point(0, 0, 0)), b = flat.add_vertex(Point(1, 0, 0)), c = flat.add_vertex(Point(1, 1, 0)),
             d = flat.add_vertex(Point(0, 1, 0));
  flat.add_face(a, b, c);
  flat.add_face(a, c, d);
  try {
    segment(flat, CGAL::parameters::default_values());
    ADD_FAILURE() << "a flat mesh was segmented";
  } catch(const CGAL_ext::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("no voxel centre is inside"), std::string::npos) << e.what();
  }
  Mesh nan = to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 1));
  nan.point(*nan.vertices().begin()) = Point(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(segment(nan, CGAL::parameters::default_values()), CGAL_ext::Invalid_input_error);
  Mesh infinite = to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 1));
  infinite.point(*infinite.vertices().begin()) = Point(0, std::numeric_limits<double>::infinity(), 0);
  EXPECT_THROW(segment(infinite, CGAL::parameters::default_values()), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(segment(Mesh(), CGAL::parameters::default_values()), CGAL_ext::Invalid_input_error);
}

TEST(Robustness, MemoryBoundIsCheckedBeforeAllocating)
{
  const Mesh m = to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 2));
  try {
    segment(m, P::memory_limit(1e6));
    ADD_FAILURE() << "no refusal";
  } catch(const CGAL_ext::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("over the memory limit of 0.00 GB"), std::string::npos) << e.what();
  }
  // 2048^3 voxels (8.6e9, about 120 GB): refused from the box alone, before the grid exists
  // (the refusal after voxelizing would name the inside voxels instead of the grid).
  try {
    segment(m, P::voxel_resolution(2048) | P::experimental::maximum_voxels(1e12) | P::memory_limit(64e9));
    ADD_FAILURE() << "no refusal";
  } catch(const CGAL_ext::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("a grid of 2048x2048x2048 voxels would need about"), std::string::npos)
        << e.what();
  }
  // The dual graph's estimate (about 420 bytes per face) is checked before it is built: 81,920
  // faces need about 35 MB, where the grids' would fit in 20 MB.
  const Mesh fine = to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 6));
  try {
    segment(fine, P::memory_limit(20e6));
    ADD_FAILURE() << "no refusal";
  } catch(const CGAL_ext::Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find("the dual graph of 81920 faces would need about 0.0"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.parameter()), "memory_limit");
  }
  // The estimate is filled in and below the limit on an accepted run.
  const auto s = signature_statistics(m);
  EXPECT_GT(s.estimated_bytes, 14.0 * s.grid_size[0] * s.grid_size[1] * s.grid_size[2]);
}

TEST(Robustness, FastPolygonMeshCheckAgreesWithCGAL)
{
  // A closed mesh, then mutations that break it in each way CGAL's check knows (a flipped
  // triangle, a repeated one, two fans glued at a vertex, an edge of three triangles) or not
  // (triangles removed: holes, pinched vertices), each compared with CGAL's answer.
  const auto soup = tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(2), 0.2);
  const std::vector<std::array<std::size_t, 3>> base(soup.triangles.begin(), soup.triangles.end());
  const std::size_t points = soup.points.size();
  std::mt19937 random(7);
  auto pick = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(random); };
  std::size_t meshes = 0;
  for(int trial = 0; trial < 400; ++trial) {
    auto t = base;
    const int mutations = trial == 0 ? 0 : 1 + static_cast<int>(pick(3));
    for(int m = 0; m < mutations; ++m) {
      switch(pick(5)) {
      case 0: std::swap(t[pick(t.size())][0], t[pick(t.size())][1]); break; // may also mix two triangles
      case 1: t.push_back(t[pick(t.size())]); break;
      case 2: t.erase(t.begin() + static_cast<std::ptrdiff_t>(pick(t.size()))); break;
      case 3: { // a triangle between a vertex and an edge elsewhere: an extra fan
        const auto& a = t[pick(t.size())];
        const auto& b = t[pick(t.size())];
        if(a[0] != b[0] && a[0] != b[1]) t.push_back({{a[0], b[0], b[1]}});
        break;
      }
      default: { // remove a vertex's whole fan but one triangle
        const std::size_t v = t[pick(t.size())][0];
        bool kept_one = false;
        t.erase(std::remove_if(t.begin(), t.end(), [&](const std::array<std::size_t, 3>& x) {
                  const bool at = x[0] == v || x[1] == v || x[2] == v;
                  if(at && !kept_one) { kept_one = true; return false; }
                  return at;
                }), t.end());
      }
      }
    }
    bool distinct = true;
    for(const auto& x : t) distinct = distinct && x[0] != x[1] && x[1] != x[2] && x[0] != x[2];
    if(!distinct) continue; // outside both functions' domain here
    const bool cgal = CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(t);
    ASSERT_EQ(tools::is_triangle_soup_a_polygon_mesh(t, points), cgal) << "trial " << trial;
    meshes += cgal;
  }
  EXPECT_GT(meshes, 20u); // both answers were met often
  EXPECT_LT(meshes, 380u);
}
