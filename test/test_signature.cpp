// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 3: the face signature's invariances and its meaning on shapes with known parts.

#include "test_support.h"

#include <CGAL_ext/Poisson_segmentation/internal/face_signature.h>
#include <CGAL_ext/Poisson_segmentation/poisson_solver.h>
#include <CGAL_ext/voxelize.h>
#include <CGAL_ext/poisson_shape_signature.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/transform.h>

#include <map>
#include <random>

using namespace test_support;
namespace P = CGAL_ext::parameters;

namespace {

template <typename NP>
std::vector<double> signature(const Mesh& m, const NP& np)
{
  Mesh copy = m;
  auto map = copy.add_property_map<Mesh::Face_index, double>("f:poisson_signature", 0.0).first;
  CGAL_ext::poisson_shape_signature(copy, map, np);
  std::vector<double> w;
  for(auto f : copy.faces()) w.push_back(map[f]);
  return w;
}

std::vector<double> signature(const Mesh& m) { return signature(m, CGAL::parameters::default_values()); }

Kernel::Aff_transformation_3 rotation(double ax, double ay)
{
  const double cx = std::cos(ax), sx = std::sin(ax), cy = std::cos(ay), sy = std::sin(ay);
  // R = Ry * Rx
  return Kernel::Aff_transformation_3(cy, sy * sx, sy * cx, 0, cx, -sx, -sy, cy * sx, cy * cx);
}

} // namespace

TEST(Signature, InvariantUnderRotationAndTranslation)
{
  std::vector<Mesh> meshes = {to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(5)))};
  Mesh elephant;
  if(read_sample_mesh("elephant.off", elephant)) meshes.push_back(elephant);
  // The thin limbs of the generated shape (2 to 4 voxels across) vary most with the grid.
  const double bound[2] = {0.9, 0.95};
  for(std::size_t i = 0; i < meshes.size(); ++i) {
    const Mesh& m = meshes[i];
    const auto w = signature(m);
    const auto moved = transformed(m, Kernel::Aff_transformation_3(CGAL::TRANSLATION, Kernel::Vector_3(3.1, -7.3, 0.77)));
    EXPECT_GT(correlation(w, signature(moved)), 0.99);
    for(const auto& angles : {std::make_pair(0.3, 0.5), std::make_pair(1.1, -0.7), std::make_pair(0.785398, 0.615)}) {
      const auto rotated = transformed(m, rotation(angles.first, angles.second));
      EXPECT_GT(correlation(w, signature(rotated)), bound[i]) << m.number_of_faces() << " faces, " << angles.first << ", " << angles.second;
    }
  }
}

TEST(Signature, ScalesWithTheSquareOfTheMesh)
{
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(3)));
  const auto w = signature(m);
  // Scaling by a power of two is exact in floating point: the same voxels, U in grid units
  // unchanged, the signature times s^2 exactly.
  for(double s : {2.0, 0.125}) {
    const auto ws = signature(transformed(m, Kernel::Aff_transformation_3(CGAL::SCALING, s)));
    ASSERT_EQ(ws.size(), w.size());
    for(std::size_t f = 0; f < w.size(); ++f) ASSERT_DOUBLE_EQ(ws[f], s * s * w[f]) << f;
  }
  // Any other factor: the same up to voxel centres within rounding of the surface.
  const double s = 3.7;
  const auto ws = signature(transformed(m, Kernel::Aff_transformation_3(CGAL::SCALING, s)));
  std::size_t off = 0;
  for(std::size_t f = 0; f < w.size(); ++f) off += std::abs(ws[f] - s * s * w[f]) > 1e-9 * s * s * w[f];
  EXPECT_LE(off, w.size() / 1000);
}

TEST(Signature, ThickPartsAboveThinParts)
{
  const auto shape = tools::make_standard_articulated_shape(6);
  const auto soup = tools::make_articulated_shape_mesh(shape);
  const auto w = signature(to_mesh(soup));
  std::map<int, std::pair<double, int>> per_part;
  for(std::size_t f = 0; f < w.size(); ++f) {
    per_part[soup.labels[f]].first += w[f];
    per_part[soup.labels[f]].second += 1;
  }
  ASSERT_EQ(per_part.size(), shape.limbs.size() + 1);
  auto mean = [&](int part) { return per_part[part].first / per_part[part].second; };
  int thinnest = 1, thickest = 1;
  for(int l = 1; l <= static_cast<int>(shape.limbs.size()); ++l) {
    EXPECT_GT(mean(0), 1.5 * mean(l)) << "limb " << l;
    if(shape.limbs[l - 1].radius < shape.limbs[thinnest - 1].radius) thinnest = l;
    if(shape.limbs[l - 1].radius > shape.limbs[thickest - 1].radius) thickest = l;
  }
  EXPECT_GT(mean(thickest), 1.5 * mean(thinnest));
}

TEST(Signature, WiderRingNeverLowers)
{
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4)));
  std::vector<double> previous = signature(m, P::experimental::signature_ring(0));
  for(int k = 1; k <= 3; ++k) {
    const auto w = signature(m, P::experimental::signature_ring(k));
    for(std::size_t f = 0; f < w.size(); ++f) ASSERT_GE(w[f], previous[f]);
    previous = w;
  }
  // With the paper's k = 2 every face of this shape reaches an inside voxel.
  for(double x : signature(m)) EXPECT_GT(x, 0.0);
}

TEST(Signature, GenericOverMeshTypesAndParameters)
{
  const Mesh m = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4), 0.08));
  CGAL_ext::Poisson_signature_statistics stats;
  const auto w = signature(m, P::voxel_resolution(48) | P::statistics(&stats));
  EXPECT_EQ(std::max({stats.grid_size[0], stats.grid_size[1], stats.grid_size[2]}), 48);
  EXPECT_GT(stats.inside_voxels, 1000u);
  EXPECT_LE(stats.solver_relative_residual, CGAL_ext::defaults::solver_tolerance);

  // Polyhedron_3 with a dynamic face property map: the same values in the same face order.
  CGAL::Polyhedron_3<Kernel> poly;
  CGAL::copy_face_graph(m, poly);
  std::map<CGAL::Polyhedron_3<Kernel>::Face_handle, double> values;
  CGAL_ext::poisson_shape_signature(poly, boost::make_assoc_property_map(values), P::voxel_resolution(48));
  std::size_t f = 0;
  // (The principal frame's sums run over each face's vertices from where its halfedge starts:
  // the two meshes' frames differ by rounding.)
  for(auto fh : faces(poly)) {
    EXPECT_NEAR(values[fh], w[f], 1e-12 * w[f]);
    ++f;
  }

  // All solvers and the exact voxelizers give the same signature to solver accuracy.
  for(auto solver : {CGAL_ext::Poisson_solver::CHOLESKY, CGAL_ext::Poisson_solver::CONJUGATE_GRADIENT}) {
    const auto ws = signature(m, P::voxel_resolution(48) | P::experimental::poisson_solver(solver));
    EXPECT_GT(correlation(w, ws), 0.999999);
  }
  const auto wo = signature(m, P::voxel_resolution(48) | P::experimental::voxelizer(CGAL_ext::Voxelizer::SIDE_OF_TRIANGLE_MESH));
  for(std::size_t i = 0; i < w.size(); ++i) EXPECT_DOUBLE_EQ(w[i], wo[i]);
}

TEST(Signature, InterpolatedSignatureMovesContinuouslyWithThePoint)
{
  // Points walking through a ball in steps of 1/100 voxel, across voxel boundaries.
  const Mesh m = to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 3));
  const CGAL_ext::Voxel_grid grid = CGAL_ext::voxelize(m, P::voxel_resolution(32));
  const CGAL_ext::Poisson_solution u = CGAL_ext::solve_poisson(grid);
  std::vector<std::array<double, 3>> points;
  for(int i = 0; i <= 400; ++i) points.push_back({{0.5 + 0.01 * grid.voxel_size() * i, 0.1, 0.05}});
  const auto smooth = CGAL_ext::internal::interpolated_vertex_signature(points, grid, u.potential, 2);
  const auto voxel = CGAL_ext::internal::vertex_signature(points, grid, u.potential, 2);
  double smooth_step = 0, voxel_step = 0;
  for(std::size_t i = 1; i < points.size(); ++i) {
    smooth_step = std::max(smooth_step, std::abs(smooth[i] - smooth[i - 1]));
    voxel_step = std::max(voxel_step, std::abs(voxel[i] - voxel[i - 1]));
  }
  // The voxel maximum jumps where a ring boundary is crossed; the interpolated one changes by
  // about |grad U| times the step. Both read the same U: they agree to within a voxel's change.
  EXPECT_GT(voxel_step, 20 * smooth_step);
  for(std::size_t i = 0; i < points.size(); ++i) EXPECT_NEAR(smooth[i], voxel[i], voxel_step + 1e-9) << i;
  // On a shape whose signature varies (a torso and limbs) the two rules agree closely.
  const Mesh shape = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4)));
  auto faces = [&](bool interpolated) {
    std::vector<double> w(shape.number_of_faces());
    CGAL_ext::poisson_shape_signature(shape, CGAL::make_property_map(w), P::experimental::interpolated_signature(interpolated));
    return w;
  };
  EXPECT_GT(correlation(faces(true), faces(false)), 0.95);
}

// Vertex noise of a tenth of a voxel moves the grid's box and which centres are inside. With
// U = 0 at the outside centres, U near the surface jumps with them; with U = 0 on the surface
// it moves with the surface, and the signature moves several times less.
TEST(Signature, SurfaceBoundaryMovesLessUnderVertexNoise)
{
  const Mesh shape = to_mesh(tools::make_articulated_shape_mesh(tools::make_standard_articulated_shape(4)));
  Mesh noisy = shape;
  const auto box = CGAL::Polygon_mesh_processing::bbox(shape);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  std::mt19937 random(7);
  std::normal_distribution<double> gauss(0.0, 0.001 * diagonal);
  for(auto v : shape.vertices()) {
    const auto n = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, shape);
    noisy.point(v) = shape.point(v) + gauss(random) * n;
  }
  auto change = [&](bool on_surface) {
    const auto a = signature(shape, P::experimental::surface_boundary(on_surface));
    const auto b = signature(noisy, P::experimental::surface_boundary(on_surface));
    double moved = 0, total = 0;
    for(std::size_t f = 0; f < a.size(); ++f) {
      moved += std::abs(a[f] - b[f]);
      total += a[f];
    }
    return moved / total;
  };
  const double at_centres = change(false), on_surface = change(true);
  EXPECT_LT(on_surface, 0.6 * at_centres) << at_centres << " " << on_surface; // 0.0078 against 0.0172 here
}

TEST(Signature, FixedSizeBlockInterpolatesAsTheGenericOne)
{
  // The default ring's block (7^3 voxels) takes the unrolled path; any other ring the generic
  // one. Both must give the same maximum to the last bit, and it must be a real sample's.
  std::vector<double> block(343), along_x(7 * 7 * 6), along_xy(7 * 6 * 6);
  unsigned state = 12345;
  for(int trial = 0; trial < 50; ++trial) {
    for(double& u : block) {
      state = state * 1103515245u + 12345u;
      u = (state >> 8) % 3 == 0 ? 0.0 : ((state >> 8) % 1000) / 37.0;
    }
    const double f[3] = {(trial % 7) / 7.0, (trial % 5) / 5.0, (trial % 3) / 3.0};
    const double fixed = CGAL_ext::internal::largest_trilinear_sample<7>(block.data(), 7, f, along_x.data(), along_xy.data());
    const double generic = CGAL_ext::internal::largest_trilinear_sample<0>(block.data(), 7, f, along_x.data(), along_xy.data());
    EXPECT_EQ(fixed, generic) << trial;
    // The largest sample, by direct trilinear interpolation at each of the 6^3 sample points.
    double best = 0;
    auto at = [&](int i, int j, int k) { return block[static_cast<std::size_t>((k * 7 + j) * 7 + i)]; };
    for(int k = 0; k < 6; ++k)
      for(int j = 0; j < 6; ++j)
        for(int i = 0; i < 6; ++i) {
          double v = 0;
          for(int c = 0; c < 8; ++c) {
            const int di = c & 1, dj = (c >> 1) & 1, dk = (c >> 2) & 1;
            v += (di ? f[0] : 1 - f[0]) * (dj ? f[1] : 1 - f[1]) * (dk ? f[2] : 1 - f[2]) * at(i + di, j + dj, k + dk);
          }
          best = std::max(best, v);
        }
    EXPECT_NEAR(fixed, best, 1e-12 * best) << trial;
  }
}

TEST(Signature, BadParametersThrow)
{
  const Mesh m = to_mesh(tools::make_box({{0, 0, 0}}, {{1, 1, 1}}));
  EXPECT_THROW(signature(m, P::experimental::signature_ring(-1)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(signature(m, P::experimental::solver_tolerance(0.0)), CGAL_ext::Invalid_input_error);
  EXPECT_THROW(signature(m, P::voxel_resolution(3)), CGAL_ext::Invalid_input_error);
  // A flat square has no volume: no inside voxel.
  tools::Triangle_soup flat;
  flat.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}};
  flat.triangles = {{{0, 1, 2}}, {{0, 2, 3}}};
  EXPECT_THROW(signature(to_mesh(flat)), CGAL_ext::Invalid_input_error);
}
