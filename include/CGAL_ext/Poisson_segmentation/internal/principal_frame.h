// SPDX-License-Identifier: GPL-3.0-or-later
// The shape's own frame, so that the voxel grid does not depend on the mesh's pose: the
// area-weighted principal axes of the surface about its centroid, their signs set by the third
// moment. A rotated or moved copy of a mesh gets the same grid up to rounding.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PRINCIPAL_FRAME_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PRINCIPAL_FRAME_H

#include <CGAL_ext/Poisson_segmentation/internal/mesh_geometry.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The principal frame of the surface of `g` (its own faces, not the hole patches): origin at
/// the area-weighted centroid; axes the eigenvectors of the area-weighted second moments, the
/// largest first; each axis pointing where the surface's third moment along it is positive,
/// except the last, which makes the frame right-handed. Where two moments are (nearly) equal
/// the axes in their plane are what the eigensolver returns: deterministic, but not invariant.
inline void compute_principal_frame(const Mesh_geometry& g, std::array<double, 3>& origin,
                                    std::array<std::array<double, 3>, 3>& axes)
{
  // About the box's centre, to keep the sums well conditioned.
  std::array<double, 3> c;
  for(int a = 0; a < 3; ++a) c[a] = 0.5 * (g.lo[a] + g.hi[a]);
  double total = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  const auto triangles = g.triangles();
  std::vector<double> area(triangles.size());
  auto vertex = [&](std::size_t v) {
    return Eigen::Vector3d(g.points[v][0] - c[0], g.points[v][1] - c[1], g.points[v][2] - c[2]);
  };
  for(std::size_t k = 0; k < triangles.size(); ++k) {
    const auto& t = triangles[k];
    const Eigen::Vector3d p = vertex(t[0]), q = vertex(t[1]), r = vertex(t[2]);
    area[k] = 0.5 * (q - p).cross(r - p).norm();
    const Eigen::Vector3d s = p + q + r;
    total += area[k];
    first += area[k] / 3 * s;
    // The exact integral of x x^T over a triangle.
    second += area[k] / 12 * (p * p.transpose() + q * q.transpose() + r * r.transpose() + s * s.transpose());
  }
  if(!(total > 0)) return; // no area: keep the identity
  const Eigen::Vector3d mean = first / total;
  const Eigen::Matrix3d covariance = second / total - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  Eigen::Matrix3d e;
  for(int i = 0; i < 3; ++i) e.col(i) = eigen.eigenvectors().col(2 - i); // largest moment first
  // The exact integral of l^3 over a triangle, l linear with vertex values l1, l2, l3: area / 10
  // times the sum of the ten monomials of degree 3 in them; along the first two axes at once.
  double third[2] = {0, 0};
  for(std::size_t k = 0; k < triangles.size(); ++k) {
    const auto& t = triangles[k];
    const Eigen::Vector3d p = vertex(t[0]) - mean, q = vertex(t[1]) - mean, r = vertex(t[2]) - mean;
    for(int i = 0; i < 2; ++i) {
      const double l1 = e.col(i).dot(p), l2 = e.col(i).dot(q), l3 = e.col(i).dot(r);
      third[i] += area[k] / 10 *
                  (l1 * l1 * l1 + l2 * l2 * l2 + l3 * l3 * l3 + l1 * l1 * (l2 + l3) + l2 * l2 * (l1 + l3) +
                   l3 * l3 * (l1 + l2) + l1 * l2 * l3);
    }
  }
  for(int i = 0; i < 2; ++i)
    if(third[i] < 0) e.col(i) = -e.col(i);
  e.col(2) = e.col(0).cross(e.col(1));
  for(int a = 0; a < 3; ++a) origin[a] = mean[a] + c[a];
  for(int i = 0; i < 3; ++i)
    for(int a = 0; a < 3; ++a) axes[i][a] = e(a, i);
}

/// Expresses the points of `g` (the hole centres too) and its box in its principal frame;
/// `g.to_mesh_coordinates()` maps back.
inline void move_to_principal_frame(Mesh_geometry& g)
{
  compute_principal_frame(g, g.frame_origin, g.frame_axes);
  for(auto& p : g.points) {
    const std::array<double, 3> d = sub(p, g.frame_origin);
    for(int i = 0; i < 3; ++i) p[i] = dot3(d, g.frame_axes[i]);
  }
  // The box of the faces' vertices (points that no face uses do not move the grid).
  g.lo.fill(std::numeric_limits<double>::infinity());
  g.hi.fill(-std::numeric_limits<double>::infinity());
  for(std::size_t f = 0; f < g.faces.size(); ++f)
    for(std::size_t v : g.faces[f])
      for(int i = 0; i < 3; ++i) {
        g.lo[i] = (std::min)(g.lo[i], g.points[v][i]);
        g.hi[i] = (std::max)(g.hi[i], g.points[v][i]);
      }
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PRINCIPAL_FRAME_H
