// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 1: the three voxelizers agree where they must, and converge to the analytic volume.

#include "test_support.h"

#include <CGAL_ext/voxelize.h>

#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>

using namespace test_support;
namespace P = CGAL_ext::parameters;
using CGAL_ext::Voxelizer;

namespace {

CGAL_ext::Voxel_grid voxelize(const Mesh& m, Voxelizer v, int resolution)
{
  return CGAL_ext::voxelize(m, P::experimental::voxelizer(v) | P::voxel_resolution(resolution));
}

std::size_t mismatches(const CGAL_ext::Voxel_grid& a, const CGAL_ext::Voxel_grid& b)
{
  EXPECT_EQ(a.sizes(), b.sizes());
  std::size_t n = 0;
  for(std::size_t v = 0; v < a.number_of_voxels(); ++v) n += a.is_inside(v) != b.is_inside(v);
  return n;
}

// Voxels inside `a` but not inside `b`.
std::size_t missing_from(const CGAL_ext::Voxel_grid& a, const CGAL_ext::Voxel_grid& b)
{
  std::size_t n = 0;
  for(std::size_t v = 0; v < a.number_of_voxels(); ++v) n += a.is_inside(v) && !b.is_inside(v);
  return n;
}

// Mismatches between ray parity and the oracle other than voxel centres lying exactly on the
// surface (Side_of_triangle_mesh says ON_BOUNDARY; there "inside" is a matter of convention).
std::size_t mismatches_off_surface(const Mesh& m, const CGAL_ext::Voxel_grid& ray, const CGAL_ext::Voxel_grid& oracle,
                                   std::size_t& on_surface)
{
  const CGAL::Side_of_triangle_mesh<Mesh, Kernel> side(m);
  std::size_t n = 0;
  on_surface = 0;
  for(int k = 0; k < ray.size(2); ++k)
    for(int j = 0; j < ray.size(1); ++j)
      for(int i = 0; i < ray.size(0); ++i) {
        if(ray.is_inside(i, j, k) == oracle.is_inside(i, j, k)) continue;
        if(side(Point(ray.centre(0, i), ray.centre(1, j), ray.centre(2, k))) == CGAL::ON_BOUNDARY) ++on_surface;
        else ++n;
      }
  return n;
}

} // namespace

TEST(Voxel_grid, ResolutionAlongLongestSideAndMargin)
{
  const CGAL_ext::Voxel_grid g({{0, 0, 0}}, {{2, 1, 0.5}}, 64);
  EXPECT_EQ(g.size(0), 64);
  EXPECT_NEAR(g.voxel_size(), 2.0 / 60, 1e-15);
  EXPECT_EQ(g.size(1), 30 + 4);
  EXPECT_EQ(g.size(2), 15 + 4);
  // The box lies at least `margin` voxels inside the grid on every side.
  for(int a = 0; a < 3; ++a) EXPECT_LE(g.origin()[a] + CGAL_ext::Voxel_grid::margin * g.voxel_size(), 0.0 + 1e-12);
  EXPECT_THROW(CGAL_ext::Voxel_grid({{0, 0, 0}}, {{0, 0, 0}}, 64), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(CGAL_ext::Voxel_grid({{0, 0, 0}}, {{1, 1, 1}}, 4), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(CGAL_ext::Voxel_grid({{0, 0, 0}}, {{1, 1, 1}}, 2000, 1e8), CGAL_ext::Invalid_input_error);
}

// On a closed mesh the winding number is odd exactly where parity is: the two agree unless the
// surface passes through itself, and there the winding number's inside is a superset.
TEST(Voxelize, RayParityEqualsOracleOnRealMeshes)
{
  for(const char* name : {"elephant.off", "hand.off", "dino.off", "camel.off", "cactus.off", "bull.off", "cow.off", "anchor.off"}) {
    Mesh m;
    REQUIRE_SAMPLE_MESH(name, m);
    const bool self_intersecting = CGAL::Polygon_mesh_processing::does_self_intersect(m);
    // camel, bull and cow pass through themselves (PMP::self_intersections: 20, 3 and 101 pairs).
    EXPECT_EQ(self_intersecting, std::string(name) == "camel.off" || std::string(name) == "bull.off" ||
                                     std::string(name) == "cow.off")
        << name;
    for(int resolution : {48, 64, 101}) {
      const auto ray = voxelize(m, Voxelizer::AABB_RAY_PARITY, resolution);
      const auto oracle = voxelize(m, Voxelizer::SIDE_OF_TRIANGLE_MESH, resolution);
      EXPECT_GT(oracle.number_of_inside_voxels(), 100u) << name;
      EXPECT_EQ(missing_from(oracle, ray), 0u) << name << " at " << resolution;
      if(self_intersecting) continue;
      std::size_t on_surface = 0;
      EXPECT_EQ(mismatches_off_surface(m, ray, oracle, on_surface), 0u) << name << " at " << resolution;
      // Only the CAD-like anchor has faces in grid planes.
      if(std::string(name) != "anchor.off") EXPECT_EQ(on_surface, 0u) << name << " at " << resolution;
    }
  }
}

TEST(Voxelize, RayParityEqualsOracleOnGeneratedShapes)
{
  const std::vector<tools::Triangle_soup> shapes = {
      tools::make_icosphere({{0.1, -0.2, 0.3}}, 1.0, 3), tools::make_torus({{0, 0, 0}}, 1.0, 0.35, 48, 24),
      tools::make_box({{0, 0, 0}}, {{1, 0.7, 0.45}}),
      // A box whose faces pass exactly through voxel centres and columns through its edges.
      tools::make_box({{0, 0, 0}}, {{1, 1, 1}}),
      tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(6), 0.08)};
  for(std::size_t s = 0; s < shapes.size(); ++s) {
    const Mesh m = to_mesh(shapes[s]);
    for(int resolution : {32, 64}) {
      const auto ray = voxelize(m, Voxelizer::AABB_RAY_PARITY, resolution);
      const auto oracle = voxelize(m, Voxelizer::SIDE_OF_TRIANGLE_MESH, resolution);
      EXPECT_GT(oracle.number_of_inside_voxels(), 50u) << "shape " << s;
      EXPECT_EQ(mismatches(ray, oracle), 0u) << "shape " << s << " at " << resolution;
    }
  }
}

TEST(Voxelize, ZBufferExactOnConvexShapes)
{
  for(const auto& soup : {tools::make_icosphere({{0, 0, 0}}, 1.0, 3), tools::make_box({{0, 0, 0}}, {{1, 0.7, 0.45}})}) {
    const Mesh m = to_mesh(soup);
    for(int resolution : {32, 64, 96}) {
      const auto ray = voxelize(m, Voxelizer::AABB_RAY_PARITY, resolution);
      const auto zbuffer = voxelize(m, Voxelizer::Z_BUFFER, resolution);
      EXPECT_EQ(mismatches(ray, zbuffer), 0u) << "at " << resolution;
    }
  }
}

TEST(Voxelize, ZBufferIsSupersetOnConcaveShapes)
{
  std::vector<Mesh> meshes;
  meshes.push_back(to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(8), 0.08)));
  Mesh elephant;
  if(read_sample_mesh("elephant.off", elephant)) meshes.push_back(elephant);
  Mesh hand;
  if(read_sample_mesh("hand.off", hand)) meshes.push_back(hand);
  for(const Mesh& m : meshes) {
    const auto ray = voxelize(m, Voxelizer::AABB_RAY_PARITY, 64);
    const auto zbuffer = voxelize(m, Voxelizer::Z_BUFFER, 64);
    EXPECT_EQ(missing_from(ray, zbuffer), 0u);
    EXPECT_GE(zbuffer.number_of_inside_voxels(), ray.number_of_inside_voxels());
  }
  // The elephant's and the hand's concavities are seen by no axis: strictly more voxels.
  for(std::size_t i = 1; i < meshes.size(); ++i)
    EXPECT_GT(voxelize(meshes[i], Voxelizer::Z_BUFFER, 64).number_of_inside_voxels(),
              voxelize(meshes[i], Voxelizer::AABB_RAY_PARITY, 64).number_of_inside_voxels());
}

TEST(Voxelize, InsideVolumeConvergesToAnalyticVolume)
{
  const double pi = std::acos(-1.0);
  struct Case
  {
    tools::Triangle_soup soup;
    double volume, area;
  };
  const double a = 1.0, b = 0.73, c = 0.41;
  const std::vector<Case> cases = {
      {tools::make_icosphere({{0, 0, 0}}, 1.0, 5), 4.0 / 3.0 * pi, 4 * pi},
      {tools::make_torus({{0, 0, 0}}, 1.0, 0.4, 256, 128), 2 * pi * pi * 1.0 * 0.4 * 0.4, 4 * pi * pi * 1.0 * 0.4},
      {tools::make_box({{0, 0, 0}}, {{a, b, c}}), a * b * c, 2 * (a * b + b * c + c * a)}};
  for(std::size_t i = 0; i < cases.size(); ++i) {
    const Mesh m = to_mesh(cases[i].soup);
    std::vector<double> error;
    for(int resolution : {24, 48, 96, 192}) {
      const auto g = voxelize(m, Voxelizer::AABB_RAY_PARITY, resolution);
      const double e = std::abs(g.inside_volume() - cases[i].volume);
      // Voxel centres misclassified lie within h/2 of the surface: |error| <= area * h / 2.
      EXPECT_LE(e, cases[i].area * g.voxel_size() / 2) << "shape " << i << " at " << resolution;
      error.push_back(e / cases[i].volume);
    }
    EXPECT_LT(error.back() * 2.5, error.front()) << "shape " << i;
    EXPECT_LT(error.back(), 0.02) << "shape " << i;
  }
}

TEST(Voxelize, PolyhedronAndCustomPointMapAgreeWithSurfaceMesh)
{
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4), 0.08));
  const auto reference = voxelize(m, Voxelizer::AABB_RAY_PARITY, 48);

  CGAL::Polyhedron_3<Kernel> poly;
  CGAL::copy_face_graph(m, poly);
  for(Voxelizer v : {Voxelizer::AABB_RAY_PARITY, Voxelizer::SIDE_OF_TRIANGLE_MESH}) {
    const auto g = CGAL_ext::voxelize(poly, P::experimental::voxelizer(v) | P::voxel_resolution(48));
    EXPECT_EQ(mismatches(reference, g), 0u);
  }

  // The same shape read through a vertex point map that translates every point by 2^-1.
  Mesh moved = m;
  auto shifted = moved.add_property_map<Mesh::Vertex_index, Point>("v:shifted").first;
  for(auto v : moved.vertices()) shifted[v] = moved.point(v) + Kernel::Vector_3(0.5, 0.5, 0.5);
  const auto g = CGAL_ext::voxelize(moved, P::voxel_resolution(48) | CGAL::parameters::vertex_point_map(shifted));
  EXPECT_EQ(mismatches(reference, g), 0u);
  EXPECT_NEAR(g.origin()[0], reference.origin()[0] + 0.5, 1e-12);
}

TEST(Voxelize, BadInputThrows)
{
  Mesh empty;
  EXPECT_THROW(CGAL_ext::voxelize(empty), CGAL_ext::Invalid_input_error);
  Mesh m = to_mesh(tools::make_box({{0, 0, 0}}, {{1, 1, 1}}));
  m.point(*m.vertices().begin()) = Point(std::nan(""), 0, 0);
  EXPECT_THROW(CGAL_ext::voxelize(m), CGAL_ext::Invalid_input_error);
}
