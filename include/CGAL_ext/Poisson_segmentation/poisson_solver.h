// SPDX-License-Identifier: GPL-3.0-or-later
// Stage 2 (paper 4.1, 4.3): the discrete Poisson equation Delta U = -1 on the inside voxels,
// U = 0 on every outside voxel, in grid units (h = 1; U in mesh units is h^2 times this).

#ifndef CGAL_EXT_POISSON_SEGMENTATION_POISSON_SOLVER_H
#define CGAL_EXT_POISSON_SEGMENTATION_POISSON_SOLVER_H

#include <CGAL_ext/Poisson_segmentation/Voxel_grid.h>
#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL_ext {

/// The solution of the Poisson equation on a `Voxel_grid`.
struct Poisson_solution
{
  std::vector<double> potential; ///< U per voxel of the grid (by `Voxel_grid::index`), 0 outside
  int iterations = 0;            ///< solver iterations (0 for Cholesky)
  double relative_residual = 0;  ///< ||b - A u|| / ||b|| of the returned solution
  double max_potential = 0;      ///< the maximum of U
};

namespace internal {

// The 7-point Laplacian on a set of cells of a box, unknowns numbered compactly:
// (A x)_p = scale * (d_p x_p - sum of x over the inside neighbours of p), d_p = 6, or
// `diagonal[p]` where the boundary lies between the centres (`surface_boundary_terms`).
struct Grid_laplacian
{
  std::array<int, 3> n = {{0, 0, 0}};
  double scale = 1;
  std::vector<double> diagonal; // per unknown; empty: 6 for every unknown
  std::vector<std::array<int, 3>> cell;         // (i, j, k) of each unknown
  std::vector<std::array<std::int32_t, 6>> adj; // neighbouring unknowns, -1 outside
  std::vector<std::int32_t> red, black;         // unknowns by parity of i + j + k

  std::size_t size() const { return cell.size(); }
  double diagonal_at(std::size_t p) const { return diagonal.empty() ? 6.0 : diagonal[p]; }

  // Numbers the cells flagged in `inside` (a box of n[0] x n[1] x n[2]) and links neighbours.
  template <typename Flags>
  void build(const std::array<int, 3>& dims, const Flags& inside, double s, std::vector<std::int32_t>& number)
  {
    n = dims;
    scale = s;
    const std::size_t total = static_cast<std::size_t>(n[0]) * n[1] * n[2];
    number.assign(total, -1);
    cell.clear();
    for(int k = 0; k < n[2]; ++k)
      for(int j = 0; j < n[1]; ++j)
        for(int i = 0; i < n[0]; ++i) {
          const std::size_t v = lin(i, j, k);
          if(inside[v]) {
            number[v] = static_cast<std::int32_t>(cell.size());
            cell.push_back({{i, j, k}});
          }
        }
    adj.resize(cell.size());
    red.clear();
    black.clear();
    for(std::size_t p = 0; p < cell.size(); ++p) {
      const auto& c = cell[p];
      int q = 0;
      for(int a = 0; a < 3; ++a)
        for(int d = -1; d <= 1; d += 2) {
          std::array<int, 3> m = c;
          m[a] += d;
          adj[p][q++] = (m[a] < 0 || m[a] >= n[a]) ? -1 : number[lin(m[0], m[1], m[2])];
        }
      ((c[0] + c[1] + c[2]) % 2 == 0 ? red : black).push_back(static_cast<std::int32_t>(p));
    }
  }

  std::size_t lin(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * k);
  }

  double neighbour_sum(const std::vector<double>& x, std::size_t p) const
  {
    double s = 0;
    for(std::int32_t q : adj[p])
      if(q >= 0) s += x[static_cast<std::size_t>(q)];
    return s;
  }

  void apply(const std::vector<double>& x, std::vector<double>& y) const
  {
    y.resize(size());
    for(std::size_t p = 0; p < size(); ++p)
      y[p] = scale * (diagonal_at(p) * x[p] - neighbour_sum(x, p));
  }

  // One Gauss-Seidel pass over the unknowns of one colour (they do not touch each other).
  void relax(const std::vector<std::int32_t>& colour, const std::vector<double>& b, std::vector<double>& x) const
  {
    for(std::int32_t p : colour)
      x[static_cast<std::size_t>(p)] = (b[static_cast<std::size_t>(p)] / scale + neighbour_sum(x, static_cast<std::size_t>(p))) /
                                       diagonal_at(static_cast<std::size_t>(p));
  }

  Eigen::SparseMatrix<double> assemble() const
  {
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(7 * size());
    for(std::size_t p = 0; p < size(); ++p) {
      t.emplace_back(static_cast<int>(p), static_cast<int>(p), diagonal_at(p) * scale);
      for(std::int32_t q : adj[p])
        if(q >= 0) t.emplace_back(static_cast<int>(p), q, -scale);
    }
    Eigen::SparseMatrix<double> A(static_cast<int>(size()), static_cast<int>(size()));
    A.setFromTriplets(t.begin(), t.end());
    return A;
  }
};

inline double dot(const std::vector<double>& a, const std::vector<double>& b)
{
  double s = 0;
  for(std::size_t i = 0; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}

inline double residual_norm(const Grid_laplacian& A, const std::vector<double>& b, const std::vector<double>& x)
{
  std::vector<double> ax;
  A.apply(x, ax);
  double s = 0;
  for(std::size_t i = 0; i < b.size(); ++i) s += (b[i] - ax[i]) * (b[i] - ax[i]);
  return std::sqrt(s);
}

// Geometric multigrid on the inside cells: a coarse cell is inside when at least 4 of its 8
// children are (any-child coarsening made V-cycles diverge), restriction sums the children,
// prolongation copies the parent (its transpose), so the Galerkin operator is 4 times the
// coarse 7-point Laplacian. Red-black Gauss-Seidel, forward before and backward after the
// coarse correction, and an exact coarsest solve make the V-cycle symmetric: a valid
// preconditioner for conjugate gradients.
class Multigrid_preconditioner
{
public:
  explicit Multigrid_preconditioner(const Grid_laplacian& fine, int smoothing_steps = 2)
    : m_fine(fine), m_steps(smoothing_steps)
  {
    const Grid_laplacian* current = &fine;
    std::vector<std::int32_t> number;
    // Coarsening down to 1000 unknowns: factoring a coarsest level of up to 4000 was most of
    // the solve on meshes of a few thousand faces (PSB 125, all five grids: 350M instructions,
    // 144M now), for 8 to 11 iterations instead of 8.
    while(current->size() > coarsest_size && m_coarse.size() < 12) {
      const std::array<int, 3> cn = {{(current->n[0] + 1) / 2, (current->n[1] + 1) / 2, (current->n[2] + 1) / 2}};
      std::vector<std::uint8_t> count(static_cast<std::size_t>(cn[0]) * cn[1] * cn[2], 0);
      auto coarse_lin = [&cn](int i, int j, int k) {
        return static_cast<std::size_t>(i) + static_cast<std::size_t>(cn[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(cn[1]) * k);
      };
      for(const auto& c : current->cell) ++count[coarse_lin(c[0] / 2, c[1] / 2, c[2] / 2)];
      std::vector<std::uint8_t> inside(count.size());
      for(std::size_t v = 0; v < count.size(); ++v) inside[v] = count[v] >= 4;
      auto level = std::make_unique<Grid_laplacian>();
      level->build(cn, inside, 4 * current->scale, number);
      if(level->size() == 0 || level->size() * 2 > current->size()) break;
      std::vector<std::int32_t> parent(current->size());
      for(std::size_t p = 0; p < current->size(); ++p) {
        const auto& c = current->cell[p];
        parent[p] = number[coarse_lin(c[0] / 2, c[1] / 2, c[2] / 2)];
      }
      m_parent.push_back(std::move(parent));
      m_coarse.push_back(std::move(level));
      current = m_coarse.back().get();
    }
    // A coarsest level that stayed large (thin shapes lose their cells when coarsened) is
    // smoothed instead of factored.
    m_factor_coarsest = current->size() <= 20000;
    if(m_factor_coarsest) m_coarsest_solver.compute(current->assemble());
    m_work.resize(m_coarse.size() + 1);
  }


  // z = M^{-1} r by one V-cycle from a zero initial guess.
  void apply(const std::vector<double>& r, std::vector<double>& z) const { v_cycle(0, r, z); }

private:
  static constexpr std::size_t coarsest_size = 1000;

  const Grid_laplacian& level(std::size_t l) const { return l == 0 ? m_fine : *m_coarse[l - 1]; }

  void v_cycle(std::size_t l, const std::vector<double>& b, std::vector<double>& x) const
  {
    const Grid_laplacian& A = level(l);
    if(l == m_coarse.size() && !m_factor_coarsest) {
      x.assign(A.size(), 0.0);
      for(int s = 0; s < 8 * m_steps; ++s) {
        A.relax(A.red, b, x);
        A.relax(A.black, b, x);
      }
      for(int s = 0; s < 8 * m_steps; ++s) {
        A.relax(A.black, b, x);
        A.relax(A.red, b, x);
      }
      return;
    }
    if(l == m_coarse.size()) {
      Eigen::Map<const Eigen::VectorXd> bb(b.data(), static_cast<Eigen::Index>(b.size()));
      const Eigen::VectorXd xx = m_coarsest_solver.solve(bb);
      x.assign(xx.data(), xx.data() + xx.size());
      return;
    }
    x.assign(A.size(), 0.0);
    for(int s = 0; s < m_steps; ++s) {
      A.relax(A.red, b, x);
      A.relax(A.black, b, x);
    }
    Work& w = m_work[l];
    A.apply(x, w.residual);
    for(std::size_t p = 0; p < A.size(); ++p) w.residual[p] = b[p] - w.residual[p];
    const std::vector<std::int32_t>& parent = m_parent[l];
    w.coarse_rhs.assign(level(l + 1).size(), 0.0);
    for(std::size_t p = 0; p < A.size(); ++p)
      if(parent[p] >= 0) w.coarse_rhs[static_cast<std::size_t>(parent[p])] += w.residual[p];
    v_cycle(l + 1, w.coarse_rhs, w.coarse_solution);
    for(std::size_t p = 0; p < A.size(); ++p)
      if(parent[p] >= 0) x[p] += w.coarse_solution[static_cast<std::size_t>(parent[p])];
    for(int s = 0; s < m_steps; ++s) {
      A.relax(A.black, b, x);
      A.relax(A.red, b, x);
    }
  }

  struct Work
  {
    std::vector<double> residual, coarse_rhs, coarse_solution;
  };

  const Grid_laplacian& m_fine;
  int m_steps;
  std::vector<std::unique_ptr<Grid_laplacian>> m_coarse;
  std::vector<std::vector<std::int32_t>> m_parent; // m_parent[l][p]: cell of level l+1 holding cell p of level l
  bool m_factor_coarsest = true;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> m_coarsest_solver;
  mutable std::vector<Work> m_work;
};

struct Identity_preconditioner
{
  void apply(const std::vector<double>& r, std::vector<double>& z) const { z = r; }
};

// Preconditioned conjugate gradients from x = 0 until ||b - A x|| <= tolerance ||b||.
template <typename Preconditioner>
int conjugate_gradient(const Grid_laplacian& A, const std::vector<double>& b, const Preconditioner& M,
                       double tolerance, int max_iterations, std::vector<double>& x)
{
  const std::size_t n = A.size();
  x.assign(n, 0.0);
  std::vector<double> r = b, z, p, q;
  const double target = tolerance * std::sqrt(dot(b, b));
  M.apply(r, z);
  p = z;
  double rz = dot(r, z);
  int it = 0;
  while(it < max_iterations && std::sqrt(dot(r, r)) > target) {
    A.apply(p, q);
    const double alpha = rz / dot(p, q);
    for(std::size_t i = 0; i < n; ++i) {
      x[i] += alpha * p[i];
      r[i] -= alpha * q[i];
    }
    M.apply(r, z);
    const double rz_new = dot(r, z);
    const double beta = rz_new / rz;
    rz = rz_new;
    for(std::size_t i = 0; i < n; ++i) p[i] = z[i] + beta * p[i];
    ++it;
  }
  return it;
}

} // namespace internal

/// Solves `Delta U = -1` on the inside voxels of `grid` with `U = 0` outside (7-point stencil,
/// h = 1) to the relative residual `tolerance` with the chosen solver. All solvers reach the same
/// solution to that tolerance. The iterative solvers give up after `max_iterations` and report
/// the residual they reached in `Poisson_solution::relative_residual`. With `boundary_terms`
/// (voxel index, what its diagonal gains; `internal::surface_boundary_terms`), U = 0 holds on
/// the surface between the centres rather than at the outside centres.
inline Poisson_solution solve_poisson(const Voxel_grid& grid, Poisson_solver solver = defaults::poisson_solver,
                                      double tolerance = defaults::solver_tolerance, int max_iterations = 20000,
                                      const std::vector<std::pair<std::size_t, double>>* boundary_terms = nullptr)
{
  Poisson_solution result;
  result.potential.assign(grid.number_of_voxels(), 0.0);
  internal::Grid_laplacian A;
  std::vector<std::int32_t> number;
  A.build(grid.sizes(), grid.inside_flags(), 1.0, number);
  if(A.size() == 0) return result;
  if(boundary_terms && !boundary_terms->empty()) {
    A.diagonal.assign(A.size(), 6.0);
    for(const auto& term : *boundary_terms)
      if(number[term.first] >= 0) A.diagonal[static_cast<std::size_t>(number[term.first])] += term.second;
  }

  const std::vector<double> b(A.size(), 1.0);
  std::vector<double> x;
  switch(solver) {
  case Poisson_solver::CHOLESKY: {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A.assemble());
    if(ldlt.info() != Eigen::Success)
      throw Invalid_input_error("the Cholesky factorization failed (out of memory?)");
    const Eigen::VectorXd xx = ldlt.solve(Eigen::VectorXd::Ones(static_cast<Eigen::Index>(A.size())));
    x.assign(xx.data(), xx.data() + xx.size());
    break;
  }
  case Poisson_solver::CONJUGATE_GRADIENT:
    result.iterations = internal::conjugate_gradient(A, b, internal::Identity_preconditioner(), tolerance, max_iterations, x);
    break;
  case Poisson_solver::MULTIGRID: {
    const internal::Multigrid_preconditioner mg(A);
    result.iterations = internal::conjugate_gradient(A, b, mg, tolerance, max_iterations, x);
    break;
  }
  }
  result.relative_residual = internal::residual_norm(A, b, x) / std::sqrt(static_cast<double>(A.size()));
  for(std::size_t p = 0; p < A.size(); ++p) {
    const auto& c = A.cell[p];
    result.potential[grid.index(c[0], c[1], c[2])] = x[p];
    result.max_potential = (std::max)(result.max_potential, x[p]);
  }
  return result;
}

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_POISSON_SOLVER_H
