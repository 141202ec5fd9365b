// SPDX-License-Identifier: GPL-3.0-or-later
// The regular grid of cubic voxels on which the Poisson equation is solved.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_VOXEL_GRID_H
#define CGAL_EXT_POISSON_SEGMENTATION_VOXEL_GRID_H

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL_ext {

/// A box of `nx * ny * nz` cubic voxels of edge `h` whose lowest corner is `origin`, with one
/// inside flag per voxel. Voxel (i, j, k) has index `i + nx * (j + ny * k)` and centre
/// `origin + h * (i + 1/2, j + 1/2, k + 1/2)`.
class Voxel_grid
{
public:
  /// Voxels of margin kept outside the bounding box on every side, so that the border
  /// of the grid is outside and the Dirichlet condition U = 0 holds there.
  static constexpr int margin = 2;

  Voxel_grid() = default;

  /// The shape of the grid over [lo, hi] at `resolution`, computed without allocating it.
  struct Dimensions
  {
    std::array<int, 3> n = {{0, 0, 0}};
    std::array<double, 3> origin = {{0, 0, 0}};
    double h = 0;
    double voxels = 0;
    std::string to_string() const
    {
      return std::to_string(n[0]) + "x" + std::to_string(n[1]) + "x" + std::to_string(n[2]);
    }
  };

  /// Throws `Invalid_input_error` for a box of no extent or a resolution below 8.
  static Dimensions dimensions(const std::array<double, 3>& lo, const std::array<double, 3>& hi, int resolution)
  {
    if(resolution < 8)
      throw Invalid_input_error("voxel resolution must be at least 8, got " + std::to_string(resolution));
    double longest = 0;
    for(int a = 0; a < 3; ++a) {
      if(!(std::isfinite(lo[a]) && std::isfinite(hi[a])))
        throw Invalid_input_error("the mesh has non-finite coordinates");
      longest = (std::max)(longest, hi[a] - lo[a]);
    }
    if(!(longest > 0))
      throw Invalid_input_error("the mesh has no extent (all points coincide)");
    if(!std::isfinite(longest))
      throw Invalid_input_error("the mesh's extent overflows a double");
    Dimensions d;
    d.h = longest / (resolution - 2 * margin);
    d.voxels = 1;
    for(int a = 0; a < 3; ++a) {
      const double extent = hi[a] - lo[a];
      // The small slack keeps the longest side at exactly `resolution` despite rounding.
      const int inner = (std::max)(1, static_cast<int>(std::ceil(extent / d.h - 1e-9)));
      d.n[a] = inner + 2 * margin;
      d.origin[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * d.n[a] * d.h;
      d.voxels *= d.n[a];
    }
    return d;
  }

  /// The grid over the box [lo, hi] with `resolution` voxels along its longest side,
  /// `margin` of them on each end. Throws `Invalid_input_error` for a box of no extent,
  /// a resolution below 8, or more than `maximum_voxels` voxels.
  Voxel_grid(const std::array<double, 3>& lo, const std::array<double, 3>& hi, int resolution,
             double maximum_voxels = defaults::maximum_voxels)
  {
    const Dimensions d = dimensions(lo, hi, resolution);
    if(d.voxels > maximum_voxels)
      throw Invalid_input_error("a grid of " + d.to_string() + " voxels exceeds the limit of " +
                                std::to_string(static_cast<long long>(maximum_voxels)) +
                                " voxels (lower the voxel resolution or raise maximum_voxels)");
    m_n = d.n;
    m_origin = d.origin;
    m_h = d.h;
    m_inside.assign(static_cast<std::size_t>(d.voxels), 0);
  }

  int size(int axis) const { return m_n[axis]; }
  const std::array<int, 3>& sizes() const { return m_n; }
  std::size_t number_of_voxels() const { return m_inside.size(); }
  double voxel_size() const { return m_h; }
  const std::array<double, 3>& origin() const { return m_origin; }

  std::size_t index(int i, int j, int k) const
  {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(m_n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(m_n[1]) * k);
  }

  /// Coordinate of the centre of the voxels of index `i` along `axis`.
  double centre(int axis, int i) const { return m_origin[axis] + (i + 0.5) * m_h; }

  /// Index along `axis` of the voxel that contains coordinate `x`, clamped to the grid.
  int cell(int axis, double x) const
  {
    const double t = std::floor((x - m_origin[axis]) / m_h);
    if(!(t >= 0)) return 0;
    if(t >= m_n[axis]) return m_n[axis] - 1;
    return static_cast<int>(t);
  }

  /// Calls `f(index)` for every voxel of the cube of (2 ring + 1)^3 voxels around the voxel
  /// that holds point `p` (the paper's k-ring, Eq. 6), clipped to the grid, in index order.
  template <typename Function>
  void for_each_voxel_near(const std::array<double, 3>& p, int ring, const Function& f) const
  {
    int lo[3], hi[3];
    for(int a = 0; a < 3; ++a) {
      const int c = cell(a, p[a]);
      lo[a] = (std::max)(0, c - ring);
      hi[a] = (std::min)(m_n[a] - 1, c + ring);
    }
    for(int k = lo[2]; k <= hi[2]; ++k)
      for(int j = lo[1]; j <= hi[1]; ++j)
        for(int i = lo[0]; i <= hi[0]; ++i) f(index(i, j, k));
  }

  bool is_inside(std::size_t v) const { return m_inside[v] != 0; }
  bool is_inside(int i, int j, int k) const { return m_inside[index(i, j, k)] != 0; }
  void set_inside(std::size_t v, bool inside) { m_inside[v] = inside ? 1 : 0; }
  const std::vector<std::uint8_t>& inside_flags() const { return m_inside; }
  std::vector<std::uint8_t>& inside_flags() { return m_inside; }

  std::size_t number_of_inside_voxels() const
  {
    std::size_t n = 0;
    for(std::uint8_t b : m_inside) n += b;
    return n;
  }

  /// Volume of the inside voxels, in mesh units.
  double inside_volume() const { return number_of_inside_voxels() * m_h * m_h * m_h; }

private:
  std::array<int, 3> m_n = {{0, 0, 0}};
  std::array<double, 3> m_origin = {{0, 0, 0}};
  double m_h = 0;
  std::vector<std::uint8_t> m_inside;
};

} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_VOXEL_GRID_H
