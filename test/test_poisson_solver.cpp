// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2: the discrete Poisson solve against the ball's analytic solution, and the solvers
// against each other.

#include "test_support.h"

#include <CGAL_ext/Poisson_segmentation/internal/surface_boundary.h>
#include <CGAL_ext/Poisson_segmentation/poisson_solver.h>
#include <CGAL_ext/voxelize.h>

using namespace test_support;
using CGAL_ext::Poisson_solver;

namespace {

// The voxels of a grid at `resolution` whose centres lie within `radius` of the origin,
// marked analytically so that the test sees the solver alone.
CGAL_ext::Voxel_grid ball_grid(double radius, int resolution)
{
  CGAL_ext::Voxel_grid g({{-radius, -radius, -radius}}, {{radius, radius, radius}}, resolution);
  for(int k = 0; k < g.size(2); ++k)
    for(int j = 0; j < g.size(1); ++j)
      for(int i = 0; i < g.size(0); ++i) {
        const double x = g.centre(0, i), y = g.centre(1, j), z = g.centre(2, k);
        g.set_inside(g.index(i, j, k), x * x + y * y + z * z < radius * radius);
      }
  return g;
}

// Max over inside voxels of |h^2 U - (R^2 - r^2) / 6|, relative to the analytic maximum R^2 / 6.
double ball_error(const CGAL_ext::Voxel_grid& g, const CGAL_ext::Poisson_solution& s, double radius)
{
  const double h2 = g.voxel_size() * g.voxel_size();
  double worst = 0;
  for(int k = 0; k < g.size(2); ++k)
    for(int j = 0; j < g.size(1); ++j)
      for(int i = 0; i < g.size(0); ++i) {
        if(!g.is_inside(i, j, k)) continue;
        const double x = g.centre(0, i), y = g.centre(1, j), z = g.centre(2, k);
        const double exact = (radius * radius - (x * x + y * y + z * z)) / 6;
        worst = std::max(worst, std::abs(h2 * s.potential[g.index(i, j, k)] - exact));
      }
  return worst / (radius * radius / 6);
}

double relative_difference(const std::vector<double>& a, const std::vector<double>& b)
{
  double d = 0, n = 0;
  for(std::size_t i = 0; i < a.size(); ++i) {
    d += (a[i] - b[i]) * (a[i] - b[i]);
    n += b[i] * b[i];
  }
  return std::sqrt(d / n);
}

} // namespace

TEST(Poisson, BallMatchesAnalyticSolutionAndConverges)
{
  const double radius = 1.5;
  std::vector<double> errors;
  for(int resolution : {16, 32, 64, 128}) {
    const auto g = ball_grid(radius, resolution);
    const auto s = CGAL_ext::solve_poisson(g);
    EXPECT_LE(s.relative_residual, CGAL_ext::defaults::solver_tolerance);
    errors.push_back(ball_error(g, s, radius));
  }
  // The boundary is a staircase within h of the sphere: the error falls as h does.
  for(std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], 0.75 * errors[i - 1]) << i;
  EXPECT_LT(errors.back(), 0.03);
}

TEST(Poisson, AllSolversReachTheSameSolution)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  const auto g = CGAL_ext::voxelize(m, CGAL_ext::parameters::voxel_resolution(64));
  const auto cholesky = CGAL_ext::solve_poisson(g, Poisson_solver::CHOLESKY);
  EXPECT_LT(cholesky.relative_residual, 1e-10);
  for(double tolerance : {1e-6, 1e-10}) {
    for(Poisson_solver solver : {Poisson_solver::MULTIGRID, Poisson_solver::CONJUGATE_GRADIENT}) {
      const auto s = CGAL_ext::solve_poisson(g, solver, tolerance);
      EXPECT_LE(s.relative_residual, tolerance);
      // ||e|| / ||u|| <= cond(A) * residual; cond(A) stays below 1000 on this grid.
      EXPECT_LT(relative_difference(s.potential, cholesky.potential), 1000 * tolerance);
    }
  }
}

// With U = 0 on the surface (Gibou et al. 2002) rather than at the outside centres, the ball's
// potential is far nearer the exact one: the staircase error of O(h) is gone, what is left is
// the polyhedron's (its vertices on the sphere) and O(h^2).
TEST(Poisson, SurfaceBoundaryMatchesTheBallFarMoreClosely)
{
  const Mesh m = to_mesh(tools::make_icosphere({{0, 0, 0}}, 1.0, 5));
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  for(int resolution : {32, 64}) {
    CGAL_ext::Voxel_grid g(geometry.lo, geometry.hi, resolution);
    CGAL_ext::internal::voxelize_by_ray_parity(geometry, geometry.closed_triangles(), g);
    const auto terms = CGAL_ext::internal::surface_boundary_terms(geometry, geometry.closed_triangles(), g);
    // Every voxel with an outside neighbour, and only those, gains a term.
    std::size_t next_to_outside = 0;
    for(int k = 1; k + 1 < g.size(2); ++k)
      for(int j = 1; j + 1 < g.size(1); ++j)
        for(int i = 1; i + 1 < g.size(0); ++i)
          if(g.is_inside(i, j, k) && !(g.is_inside(i - 1, j, k) && g.is_inside(i + 1, j, k) && g.is_inside(i, j - 1, k) &&
                                       g.is_inside(i, j + 1, k) && g.is_inside(i, j, k - 1) && g.is_inside(i, j, k + 1)))
            ++next_to_outside;
    EXPECT_EQ(terms.size(), next_to_outside) << resolution;
    for(const auto& term : terms) EXPECT_TRUE(g.is_inside(term.first) && term.second > 0);
    const auto at_centres = CGAL_ext::solve_poisson(g);
    const auto on_surface = CGAL_ext::solve_poisson(g, Poisson_solver::MULTIGRID, CGAL_ext::defaults::solver_tolerance,
                                                    20000, &terms);
    EXPECT_LE(on_surface.relative_residual, CGAL_ext::defaults::solver_tolerance);
    EXPECT_LE(on_surface.iterations, at_centres.iterations + 3); // the same multigrid preconditions it
    const double centres_error = ball_error(g, at_centres, 1.0), surface_error = ball_error(g, on_surface, 1.0);
    EXPECT_LT(surface_error, 0.1 * centres_error) << resolution;
    EXPECT_LT(surface_error, 0.002) << resolution;
  }
}

// The surface's terms change the stencil's diagonal in every solver alike.
TEST(Poisson, AllSolversReachTheSameSolutionWithTheSurfaceBoundary)
{
  Mesh m;
  REQUIRE_SAMPLE_MESH("elephant.off", m);
  const auto geometry = CGAL_ext::internal::read_mesh_geometry(m, CGAL::parameters::default_values());
  const auto g = CGAL_ext::voxelize(m, CGAL_ext::parameters::voxel_resolution(64));
  const auto terms = CGAL_ext::internal::surface_boundary_terms(geometry, geometry.closed_triangles(), g, 2);
  ASSERT_FALSE(terms.empty());
  // Any number of threads sums each voxel's terms in the same order: the same terms to the bit.
  for(unsigned threads : {1u, 3u})
    EXPECT_TRUE(terms == CGAL_ext::internal::surface_boundary_terms(geometry, geometry.closed_triangles(), g, threads));
  const auto cholesky = CGAL_ext::solve_poisson(g, Poisson_solver::CHOLESKY, 1e-6, 20000, &terms);
  EXPECT_LT(cholesky.relative_residual, 1e-10);
  for(Poisson_solver solver : {Poisson_solver::MULTIGRID, Poisson_solver::CONJUGATE_GRADIENT}) {
    const auto s = CGAL_ext::solve_poisson(g, solver, 1e-10, 20000, &terms);
    EXPECT_LE(s.relative_residual, 1e-10);
    EXPECT_LT(relative_difference(s.potential, cholesky.potential), 1e-6);
  }
  // Nearer the surface than the centres, U is lower everywhere, and still positive inside.
  const auto at_centres = CGAL_ext::solve_poisson(g, Poisson_solver::CHOLESKY);
  for(std::size_t v = 0; v < g.number_of_voxels(); ++v)
    if(g.is_inside(v)) {
      EXPECT_GT(cholesky.potential[v], 0.0);
      EXPECT_LE(cholesky.potential[v], at_centres.potential[v] + 1e-9);
    }
}

TEST(Poisson, MultigridIterationsStayFewAsTheGridGrows)
{
  int previous_cg = 0;
  for(int resolution : {32, 64, 128}) {
    const auto g = ball_grid(1.0, resolution);
    const auto mg = CGAL_ext::solve_poisson(g, Poisson_solver::MULTIGRID);
    const auto cg = CGAL_ext::solve_poisson(g, Poisson_solver::CONJUGATE_GRADIENT);
    EXPECT_LE(mg.iterations, 20) << resolution;
    EXPECT_GT(cg.iterations, previous_cg); // plain CG needs more as h shrinks; multigrid does not
    previous_cg = cg.iterations;
  }
}

TEST(Poisson, EmptyGridGivesZero)
{
  CGAL_ext::Voxel_grid g({{0, 0, 0}}, {{1, 1, 1}}, 16);
  const auto s = CGAL_ext::solve_poisson(g);
  EXPECT_EQ(s.max_potential, 0.0);
  for(double u : s.potential) EXPECT_EQ(u, 0.0);
}
