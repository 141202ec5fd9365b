// SPDX-License-Identifier: GPL-3.0-or-later
// Closed triangle meshes of known shape, for the tests and the tool's default input: a ball, a
// torus, a box, and articulated shapes (a torso with limbs) whose part of each face is known.

#ifndef CGAL_EXT_TOOLS_GENERATED_SHAPES_H
#define CGAL_EXT_TOOLS_GENERATED_SHAPES_H

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

namespace tools {

/// Triangles over a shared point list, outward oriented, with a known part label per triangle
/// (-1 where the shape has no parts).
struct Triangle_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<int> labels;

  /// Builds `tm` (a `MutableFaceGraph`) from the soup; face i of a `Surface_mesh` is triangle i.
  template <typename TriangleMesh>
  void to_mesh(TriangleMesh& tm) const
  {
    using Point = typename boost::property_traits<
        typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;
    std::vector<Point> pts;
    pts.reserve(points.size());
    for(const auto& p : points) pts.emplace_back(p[0], p[1], p[2]);
    std::vector<std::vector<std::size_t>> polygons;
    polygons.reserve(triangles.size());
    for(const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, polygons, tm);
  }
};

/// A sphere of radius `radius` around `centre`: an icosahedron subdivided `subdivisions` times
/// (20 * 4^s triangles), its vertices pushed onto the sphere.
inline Triangle_soup make_icosphere(const std::array<double, 3>& centre, double radius, int subdivisions)
{
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<std::array<double, 3>> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11},
                                               {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                               {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9},
                                               {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto normalize = [](std::array<double, 3> q) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    return std::array<double, 3>{{q[0] / n, q[1] / n, q[2] / n}};
  };
  for(auto& q : p) q = normalize(q);
  for(int s = 0; s < subdivisions; ++s) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto midpoint = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      p.push_back(normalize({{p[a][0] + p[b][0], p[a][1] + p[b][1], p[a][2] + p[b][2]}}));
      mid.emplace(key, p.size() - 1);
      return p.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> g;
    for(const auto& tri : f) {
      const std::size_t a = midpoint(tri[0], tri[1]), b = midpoint(tri[1], tri[2]), c = midpoint(tri[2], tri[0]);
      g.push_back({{tri[0], a, c}});
      g.push_back({{tri[1], b, a}});
      g.push_back({{tri[2], c, b}});
      g.push_back({{a, b, c}});
    }
    f.swap(g);
  }
  Triangle_soup soup;
  for(const auto& q : p) soup.points.push_back({{centre[0] + radius * q[0], centre[1] + radius * q[1], centre[2] + radius * q[2]}});
  soup.triangles = f;
  soup.labels.assign(f.size(), -1);
  return soup;
}

/// A torus around the z axis through `centre`: tube of radius `r` around a circle of radius `R`,
/// `nu` segments around z and `nv` around the tube.
inline Triangle_soup make_torus(const std::array<double, 3>& centre, double R, double r, int nu, int nv)
{
  const double pi = std::acos(-1.0);
  Triangle_soup soup;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, v = 2 * pi * j / nv;
      soup.points.push_back({{centre[0] + (R + r * std::cos(v)) * std::cos(u), centre[1] + (R + r * std::cos(v)) * std::sin(u),
                              centre[2] + r * std::sin(v)}});
    }
  auto id = [nu, nv](int i, int j) { return static_cast<std::size_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      soup.triangles.push_back({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}});
      soup.triangles.push_back({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}});
    }
  soup.labels.assign(soup.triangles.size(), -1);
  return soup;
}

/// The box [lo, hi] as 12 outward-oriented triangles.
inline Triangle_soup make_box(const std::array<double, 3>& lo, const std::array<double, 3>& hi)
{
  Triangle_soup soup;
  for(int k = 0; k < 2; ++k)
    for(int j = 0; j < 2; ++j)
      for(int i = 0; i < 2; ++i) soup.points.push_back({{i ? hi[0] : lo[0], j ? hi[1] : lo[1], k ? hi[2] : lo[2]}});
  // Corner c = i + 2 j + 4 k; each quad is given counterclockwise seen from outside.
  const std::size_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for(const auto& q : quads) {
    soup.triangles.push_back({{q[0], q[1], q[2]}});
    soup.triangles.push_back({{q[0], q[2], q[3]}});
  }
  soup.labels.assign(soup.triangles.size(), -1);
  return soup;
}

/// A capsule: the points within `radius` of the segment [a, b].
struct Capsule
{
  std::array<double, 3> a, b;
  double radius;

  double signed_distance(const std::array<double, 3>& p) const
  {
    double ab[3], ap[3], len2 = 0, t = 0;
    for(int i = 0; i < 3; ++i) {
      ab[i] = b[i] - a[i];
      ap[i] = p[i] - a[i];
      len2 += ab[i] * ab[i];
      t += ab[i] * ap[i];
    }
    t = len2 > 0 ? (std::min)(1.0, (std::max)(0.0, t / len2)) : 0.0;
    double d2 = 0;
    for(int i = 0; i < 3; ++i) d2 += (ap[i] - t * ab[i]) * (ap[i] - t * ab[i]);
    return std::sqrt(d2) - radius;
  }
};

/// An articulated shape: the union of a torso and limbs, all capsules. Part 0 is the torso,
/// part i the limb i - 1; a point belongs to the part it is deepest in (least signed distance).
struct Articulated_shape
{
  Capsule torso;
  std::vector<Capsule> limbs;

  int part(const std::array<double, 3>& p) const
  {
    int best = 0;
    double d = torso.signed_distance(p);
    for(std::size_t i = 0; i < limbs.size(); ++i) {
      const double e = limbs[i].signed_distance(p);
      if(e < d) {
        d = e;
        best = static_cast<int>(i) + 1;
      }
    }
    return best;
  }

  double signed_distance(const std::array<double, 3>& p) const
  {
    double d = torso.signed_distance(p);
    for(const auto& l : limbs) d = (std::min)(d, l.signed_distance(p));
    return d;
  }
};

/// A torso along x (length 2, radius 0.6) with `number_of_limbs` limbs (1 to 8) of varied
/// thickness (radius 0.16 to 0.3) and length (1.1 to 1.9), attached at spread-out positions and
/// directions so that no two limbs touch.
inline Articulated_shape make_standard_articulated_shape(int number_of_limbs)
{
  const double pi = std::acos(-1.0);
  Articulated_shape s;
  s.torso = {{{-1.0, 0, 0}}, {{1.0, 0, 0}}, 0.6};
  const int n = (std::max)(1, (std::min)(8, number_of_limbs));
  for(int i = 0; i < n; ++i) {
    // Alternate sides, spread along the torso; directions leave the torso at right angles.
    const double x = n == 1 ? 0.0 : -0.8 + 1.6 * (i / 2) / (std::max)(1, (n - 1) / 2);
    const double angle = (i % 2 == 0 ? 0.0 : pi) + 0.35 * ((i / 2) % 2 == 0 ? 1 : -1) + (i % 4 == 3 ? 0.3 : 0.0);
    const double radius = 0.16 + 0.14 * ((i * 5) % 8) / 7.0;
    const double length = 1.1 + 0.8 * ((i * 3) % 8) / 7.0;
    const std::array<double, 3> dir = {{0, std::cos(angle), std::sin(angle)}};
    const std::array<double, 3> a = {{x, 0.3 * dir[1], 0.3 * dir[2]}};
    const double reach = 0.6 + length;
    s.limbs.push_back({a, {{x, reach * dir[1], reach * dir[2]}}, radius});
  }
  // Limbs at the same x on the same side would touch: shift every second pair along x.
  for(int i = 2; i < n; i += 4)
    for(int j = i; j < (std::min)(n, i + 2); ++j) {
      s.limbs[j].a[0] += 0.1;
      s.limbs[j].b[0] += 0.1;
    }
  return s;
}

namespace internal {

// Marching tetrahedra on the Kuhn subdivision of a regular grid (six tetrahedra per cube around
// its main diagonal, consistent across cubes): the zero set of `f` as a closed, consistently
// oriented, manifold triangle soup (grid values are kept away from exactly zero).
template <typename Function>
Triangle_soup marching_tetrahedra(const Function& f, const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                                  double cell)
{
  std::array<int, 3> n;
  for(int a = 0; a < 3; ++a) n[a] = static_cast<int>(std::ceil((hi[a] - lo[a]) / cell)) + 1;
  auto lin = [&n](int i, int j, int k) {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(n[0]) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * k);
  };
  auto position = [&](std::size_t id) {
    const std::size_t i = id % n[0], j = (id / n[0]) % n[1], k = id / (static_cast<std::size_t>(n[0]) * n[1]);
    return std::array<double, 3>{{lo[0] + i * cell, lo[1] + j * cell, lo[2] + k * cell}};
  };
  std::vector<double> value(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
  const double nudge = 1e-6 * cell;
  for(int k = 0; k < n[2]; ++k)
    for(int j = 0; j < n[1]; ++j)
      for(int i = 0; i < n[0]; ++i) {
        double v = f(std::array<double, 3>{{lo[0] + i * cell, lo[1] + j * cell, lo[2] + k * cell}});
        if(std::abs(v) < nudge) v = nudge;
        value[lin(i, j, k)] = v;
      }

  Triangle_soup soup;
  std::unordered_map<std::uint64_t, std::size_t> edge_point;
  auto point_on_edge = [&](std::size_t p, std::size_t q) {
    if(p > q) std::swap(p, q);
    const std::uint64_t key = static_cast<std::uint64_t>(p) * value.size() + q;
    auto it = edge_point.find(key);
    if(it != edge_point.end()) return it->second;
    const double t = value[p] / (value[p] - value[q]);
    const auto a = position(p), b = position(q);
    soup.points.push_back({{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}});
    edge_point.emplace(key, soup.points.size() - 1);
    return soup.points.size() - 1;
  };
  // Adds triangle (a, b, c) oriented so that its normal points away from `inside_point`.
  auto add_triangle = [&](std::size_t a, std::size_t b, std::size_t c, const std::array<double, 3>& inside_point) {
    const auto& pa = soup.points[a];
    const auto& pb = soup.points[b];
    const auto& pc = soup.points[c];
    const double u[3] = {pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]};
    const double v[3] = {pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]};
    const double nrm[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    const double d = nrm[0] * (pa[0] - inside_point[0]) + nrm[1] * (pa[1] - inside_point[1]) + nrm[2] * (pa[2] - inside_point[2]);
    if(d >= 0) soup.triangles.push_back({{a, b, c}});
    else soup.triangles.push_back({{a, c, b}});
  };
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for(int k = 0; k + 1 < n[2]; ++k)
    for(int j = 0; j + 1 < n[1]; ++j)
      for(int i = 0; i + 1 < n[0]; ++i)
        for(const auto& perm : perms) {
          std::array<int, 3> c = {{i, j, k}};
          std::size_t tet[4];
          tet[0] = lin(c[0], c[1], c[2]);
          for(int s = 0; s < 3; ++s) {
            ++c[perm[s]];
            tet[s + 1] = lin(c[0], c[1], c[2]);
          }
          std::size_t in[4], out[4];
          int ni = 0, no = 0;
          for(std::size_t v : tet) (value[v] < 0 ? in[ni++] : out[no++]) = v;
          if(ni == 0 || no == 0) continue;
          std::array<double, 3> inside_point = {{0, 0, 0}};
          for(int s = 0; s < ni; ++s) {
            const auto q = position(in[s]);
            for(int a = 0; a < 3; ++a) inside_point[a] += q[a] / ni;
          }
          if(ni == 1)
            add_triangle(point_on_edge(in[0], out[0]), point_on_edge(in[0], out[1]), point_on_edge(in[0], out[2]), inside_point);
          else if(no == 1)
            add_triangle(point_on_edge(out[0], in[0]), point_on_edge(out[0], in[1]), point_on_edge(out[0], in[2]), inside_point);
          else {
            // Two in, two out: the quad in0-out0, in0-out1, in1-out1, in1-out0.
            const std::size_t a = point_on_edge(in[0], out[0]), b = point_on_edge(in[0], out[1]);
            const std::size_t c2 = point_on_edge(in[1], out[1]), d = point_on_edge(in[1], out[0]);
            add_triangle(a, b, c2, inside_point);
            add_triangle(a, c2, d, inside_point);
          }
        }
  return soup;
}

} // namespace internal

/// The surface of `shape` by marching tetrahedra on a grid of spacing `cell`, each triangle
/// labelled with the part that holds its centroid.
inline Triangle_soup make_articulated_shape_mesh(const Articulated_shape& shape, double cell = 0.06)
{
  std::array<double, 3> lo, hi;
  lo.fill(std::numeric_limits<double>::infinity());
  hi.fill(-std::numeric_limits<double>::infinity());
  auto extend = [&](const Capsule& c) {
    for(int a = 0; a < 3; ++a) {
      lo[a] = (std::min)({lo[a], c.a[a] - c.radius, c.b[a] - c.radius});
      hi[a] = (std::max)({hi[a], c.a[a] + c.radius, c.b[a] + c.radius});
    }
  };
  extend(shape.torso);
  for(const auto& l : shape.limbs) extend(l);
  for(int a = 0; a < 3; ++a) {
    lo[a] -= 2 * cell;
    hi[a] += 2 * cell;
  }
  Triangle_soup soup = internal::marching_tetrahedra(
      [&shape](const std::array<double, 3>& p) { return shape.signed_distance(p); }, lo, hi, cell);
  soup.labels.resize(soup.triangles.size());
  for(std::size_t t = 0; t < soup.triangles.size(); ++t) {
    std::array<double, 3> c = {{0, 0, 0}};
    for(std::size_t v : soup.triangles[t])
      for(int a = 0; a < 3; ++a) c[a] += soup.points[v][a] / 3;
    soup.labels[t] = shape.part(c);
  }
  return soup;
}

} // namespace tools

#endif // CGAL_EXT_TOOLS_GENERATED_SHAPES_H
