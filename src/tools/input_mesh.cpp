// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/input_mesh.h>
#include <tools/generated_shapes.h>
#include <tools/gzip_file.h>

#include <CGAL_ext/Poisson_segmentation/parameters.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tools {

std::vector<std::array<std::size_t, 3>> triangulate_soup(Input_mesh& in, const std::string& name)
{
  if(in.polygons.empty())
    throw std::runtime_error(in.points.empty() ? name + ": the mesh is empty (no points, no faces)"
                                               : name + ": a point cloud of " + std::to_string(in.points.size()) +
                                                     " points: this tool needs a surface mesh");
  for(const Point& p : in.points)
    if(!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())))
      throw std::runtime_error(name + ": a vertex has a non-finite coordinate");
  // The first vertex at each position stands for all of them.
  std::vector<std::size_t> order(in.points.size()), representative(in.points.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in.points[a] < in.points[b]; });
  for(std::size_t i = 0; i < order.size(); ++i) {
    const bool same = i > 0 && in.points[order[i]] == in.points[order[i - 1]];
    representative[order[i]] = same ? representative[order[i - 1]] : order[i];
    if(same) ++in.repairs.merged_points;
  }
  // The fan triangles of every face, in order; a triangle on the vertices of an earlier one is
  // a repeat. Repeats are found by sorting the triangles' sorted vertex triples (no tree).
  struct Candidate
  {
    std::array<std::size_t, 3> triangle, key;
    std::size_t face;
  };
  std::vector<Candidate> candidates;
  candidates.reserve(in.polygons.size());
  std::vector<std::size_t> face_of_dropped, ring, distinct;
  for(std::size_t f = 0; f < in.polygons.size(); ++f) {
    const auto& poly = in.polygons[f];
    if(poly.empty()) throw std::runtime_error(name + ": face " + std::to_string(f) + " has no vertices");
    ring.clear();
    for(std::size_t v : poly) {
      if(v >= in.points.size())
        throw std::runtime_error(name + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                 " of " + std::to_string(in.points.size()));
      const std::size_t r = representative[v];
      if(ring.empty() || ring.back() != r) ring.push_back(r);
    }
    while(ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    distinct = ring;
    std::sort(distinct.begin(), distinct.end());
    if(std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 3) {
      ++in.repairs.degenerate_faces;
      face_of_dropped.push_back(f);
      continue;
    }
    if(ring.size() > 3) ++in.repairs.polygons_split;
    for(std::size_t i = 1; i + 1 < ring.size(); ++i) {
      const std::array<std::size_t, 3> t = {{ring[0], ring[i], ring[i + 1]}};
      std::array<std::size_t, 3> key = t;
      std::sort(key.begin(), key.end());
      if(key[0] == key[1] || key[1] == key[2]) continue; // a fan triangle on a repeated vertex
      candidates.push_back({t, key, f});
    }
  }
  // first[c]: the earliest candidate on the same vertices as candidate c.
  std::vector<std::size_t> by_key(candidates.size()), first(candidates.size());
  for(std::size_t c = 0; c < by_key.size(); ++c) by_key[c] = c;
  std::sort(by_key.begin(), by_key.end(), [&](std::size_t a, std::size_t b) {
    return candidates[a].key != candidates[b].key ? candidates[a].key < candidates[b].key : a < b;
  });
  for(std::size_t i = 0; i < by_key.size(); ++i)
    first[by_key[i]] =
        i > 0 && candidates[by_key[i]].key == candidates[by_key[i - 1]].key ? first[by_key[i - 1]] : by_key[i];
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::size_t> triangle_of(candidates.size());
  triangles.reserve(candidates.size());
  in.input_face.clear();
  in.input_face.reserve(candidates.size());
  in.stand_in.assign(in.polygons.size(), 0);
  std::vector<char> kept(in.polygons.size(), 0); // 2: dropped as degenerate
  for(std::size_t f : face_of_dropped) kept[f] = 2;
  for(std::size_t c = 0; c < candidates.size(); ++c) {
    const std::size_t f = candidates[c].face;
    if(first[c] != c) {
      in.stand_in[f] = triangle_of[first[c]];
      continue;
    }
    triangle_of[c] = triangles.size();
    triangles.push_back(candidates[c].triangle);
    in.input_face.push_back(f);
    kept[f] = 1;
  }
  for(char k : kept) in.repairs.duplicate_faces += k == 0;
  if(triangles.empty()) throw std::runtime_error(name + ": no face has three distinct vertices");
  // A dropped face takes the outputs of a triangle on one of its vertices.
  std::vector<std::size_t> triangle_at(in.points.size(), triangles.size());
  for(std::size_t t = triangles.size(); t-- > 0;)
    for(std::size_t v : triangles[t]) triangle_at[v] = t;
  for(std::size_t f : face_of_dropped)
    for(std::size_t v : in.polygons[f])
      if(triangle_at[representative[v]] < triangles.size()) {
        in.stand_in[f] = triangle_at[representative[v]];
        break;
      }
  return triangles;
}

bool is_triangle_soup_a_polygon_mesh(const std::vector<std::array<std::size_t, 3>>& triangles, std::size_t points)
{
  // The corners at each vertex v, as the link edge (next, prev) of v's triangle, grouped by v.
  std::vector<std::size_t> start(points + 1, 0);
  for(const auto& t : triangles)
    for(std::size_t v : t) ++start[v + 1];
  for(std::size_t v = 0; v < points; ++v) start[v + 1] += start[v];
  std::vector<std::pair<std::size_t, std::size_t>> corner(start[points]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  for(const auto& t : triangles)
    for(int i = 0; i < 3; ++i) corner[fill[t[i]]++] = {t[(i + 1) % 3], t[(i + 2) % 3]};
  std::vector<std::size_t> prev;
  for(std::size_t v = 0; v < points; ++v) {
    const auto begin = corner.begin() + static_cast<std::ptrdiff_t>(start[v]);
    const auto end = corner.begin() + static_cast<std::ptrdiff_t>(start[v + 1]);
    if(begin == end) continue;
    // Every oriented edge v -> next is a corner at v: each must be there once.
    std::sort(begin, end);
    for(auto c = begin + 1; c < end; ++c)
      if(c->first == (c - 1)->first) return false;
    // The link of v is then paths and cycles (in and out degrees at most 1): it must be one.
    prev.clear();
    for(auto c = begin; c < end; ++c) prev.push_back(c->second);
    std::sort(prev.begin(), prev.end());
    auto start_of_path = end;
    std::size_t path_starts = 0;
    for(auto c = begin; c < end; ++c)
      if(!std::binary_search(prev.begin(), prev.end(), c->first)) {
        ++path_starts;
        start_of_path = c;
      }
    if(path_starts > 1) return false;
    auto c = start_of_path == end ? begin : start_of_path;
    std::size_t walked = 0;
    for(const std::size_t first = c->first; walked < static_cast<std::size_t>(end - begin);) {
      ++walked;
      const std::size_t to = c->second;
      if(to == first) break; // the cycle closed
      c = std::lower_bound(begin, end, std::make_pair(to, std::size_t(0)));
      if(c == end || c->first != to) break; // the path ended
    }
    if(walked != static_cast<std::size_t>(end - begin)) return false;
  }
  return true;
}

void build_mesh(Input_mesh& in, std::vector<std::array<std::size_t, 3>>& triangles, const std::string& name)
{
  std::vector<Point> points = in.points;
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(!is_triangle_soup_a_polygon_mesh(triangles, points.size())) {
    // Keeps the triangles and their order; duplicates vertices where the soup is not manifold.
    PMP::orient_polygon_soup(points, triangles);
    in.repairs.reoriented = true;
    in.repairs.points_split = points.size() - in.points.size();
  }
  PMP::polygon_soup_to_polygon_mesh(points, triangles, in.mesh);
  if(in.mesh.number_of_faces() != triangles.size())
    throw std::runtime_error(name + ": the faces do not form a valid surface");
}

Input_mesh read_input_mesh(const std::string& path, double memory_limit)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if(!fs::is_regular_file(path, ec))
    throw std::runtime_error(path + ": not a regular file" +
                             (fs::is_directory(path, ec) ? " (a folder: segment its meshes with --output-dir DIR)" : ""));
  const std::string format = mesh_format(path);
  if(format.empty())
    throw std::runtime_error(path + ": unknown extension '" + fs::path(path).extension().string() +
                             "' (OFF, OBJ, PLY or STL, each also gzip-compressed as .gz)");
  // The file's bytes are held whole while read: refused up front past the limit (the soup they
  // make is at most about as large again, which the readers check against the byte count).
  if(!(memory_limit > 0)) memory_limit = CGAL_ext::defaults::memory_limit();
  const std::uintmax_t limit = static_cast<std::uintmax_t>((std::min)(memory_limit, 1.8e19));
  auto over_limit = [&](std::uintmax_t bytes) {
    return std::runtime_error(path + ": the file has " + std::to_string(bytes) + " bytes, more than the memory limit (" +
                              std::to_string(limit) + " bytes)");
  };
  Input_mesh in;
  std::string problem;
  if(is_gzip_path(path)) {
    // Decompressed into one buffer, then read by the same checked readers as a plain file.
    const Byte_buffer data = read_gzip_file(path, limit);
    problem = read_polygon_soup(data.view(), format, in.points, in.polygons);
  } else {
    std::ifstream file(path, std::ios::binary);
    if(!file || file.peek() == std::ifstream::traits_type::eof())
      throw std::runtime_error(path + (file ? ": the file is empty" : ": cannot open it"));
    const std::uintmax_t size = fs::file_size(path, ec);
    if(size > limit) throw over_limit(size);
    problem = read_polygon_soup(file, format, size, in.points, in.polygons);
  }
  if(!problem.empty()) throw std::runtime_error(path + ": cannot read it as " + format + " (" + problem + ")");
  std::vector<std::array<std::size_t, 3>> triangles = triangulate_soup(in, path);
  build_mesh(in, triangles, path);
  return in;
}

std::string mesh_format(const std::string& path)
{
  const std::filesystem::path name = is_gzip_path(path) ? std::filesystem::path(path).stem() : std::filesystem::path(path);
  std::string extension = name.extension().string();
  for(char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for(const char* format : {"off", "obj", "ply", "stl"})
    if(extension == std::string(".") + format) return format;
  return "";
}

std::string flat_shape(const Input_mesh& in)
{
  const std::size_t n = in.points.size();
  if(n == 0) return "";
  // In units of the box's size (a power of two, exact): the squares of a mesh of 1e-200 or
  // 1e200 units would underflow or overflow.
  double extent = 0;
  for(int a = 0; a < 3; ++a) {
    double lo = in.points[0][a], hi = lo;
    for(const Point& p : in.points) {
      lo = (std::min)(lo, p[a]);
      hi = (std::max)(hi, p[a]);
    }
    extent = (std::max)(extent, hi / 2 - lo / 2);
  }
  if(!(extent > 0)) return "all " + std::to_string(n) + " points coincide: there is no surface";
  const int k = -std::ilogb(extent);
  const auto scaled = [k](const Point& p) {
    return Eigen::Vector3d(std::ldexp(p.x(), k), std::ldexp(p.y(), k), std::ldexp(p.z(), k));
  };
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(const Point& p : in.points) mean += scaled(p) / static_cast<double>(n);
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(const Point& p : in.points) {
    const Eigen::Vector3d d = scaled(p) - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance / static_cast<double>(n));
  const Eigen::Vector3d spread = solver.eigenvalues().cwiseMax(0.0).cwiseSqrt(); // ascending
  const std::string points = std::to_string(n) + " points";
  if(!(spread[2] > 0)) return "all " + points + " coincide: there is no surface";
  // Eigenvalues carry a rounding error of about 1e-16 of the largest, so their square roots
  // one of about 1e-8: below 1e-6 of the extent, the points are on a line or in a plane.
  if(spread[1] <= 1e-6 * spread[2]) return "all " + points + " lie on one line: there is no surface";
  if(spread[0] <= 1e-6 * spread[2]) return "a flat surface: all " + points + " lie in one plane, so it encloses no volume";
  return "";
}

std::string mesh_name(const std::string& path)
{
  const std::filesystem::path name = is_gzip_path(path) ? std::filesystem::path(path).stem() : std::filesystem::path(path);
  return name.stem().string();
}

Input_mesh generated_input_mesh()
{
  const Triangle_soup soup = make_articulated_shape_mesh(make_standard_articulated_shape(5));
  Input_mesh in;
  for(const auto& p : soup.points) in.points.emplace_back(p[0], p[1], p[2]);
  for(const auto& t : soup.triangles) in.polygons.push_back({t[0], t[1], t[2]});
  soup.to_mesh(in.mesh);
  in.input_face.resize(soup.triangles.size());
  for(std::size_t t = 0; t < in.input_face.size(); ++t) in.input_face[t] = t;
  in.stand_in.assign(soup.triangles.size(), 0);
  return in;
}

std::vector<double> per_input_face_mean(const Input_mesh& in, const std::vector<double>& value)
{
  std::vector<double> sum(in.stand_in.size(), 0.0);
  std::vector<int> count(in.stand_in.size(), 0);
  for(std::size_t t = 0; t < value.size(); ++t) {
    sum[in.input_face[t]] += value[t];
    ++count[in.input_face[t]];
  }
  for(std::size_t f = 0; f < sum.size(); ++f)
    sum[f] = count[f] > 0 ? sum[f] / count[f] : value[in.stand_in[f]];
  return sum;
}

std::vector<std::size_t> per_input_face_label(const Input_mesh& in, const std::vector<std::size_t>& label)
{
  std::vector<std::size_t> result(in.stand_in.size(), 0);
  std::vector<std::vector<std::size_t>> of_face(in.stand_in.size());
  for(std::size_t t = 0; t < label.size(); ++t) of_face[in.input_face[t]].push_back(label[t]);
  for(std::size_t f = 0; f < of_face.size(); ++f) {
    auto& l = of_face[f];
    if(l.empty()) {
      result[f] = label[in.stand_in[f]];
      continue;
    }
    std::sort(l.begin(), l.end());
    std::size_t best = l[0], best_count = 0;
    for(std::size_t i = 0; i < l.size();) {
      std::size_t j = i;
      while(j < l.size() && l[j] == l[i]) ++j;
      if(j - i > best_count) {
        best_count = j - i;
        best = l[i];
      }
      i = j;
    }
    result[f] = best;
  }
  return result;
}

std::vector<double> input_face_areas(const Input_mesh& in)
{
  std::vector<double> area(in.stand_in.size(), 0.0);
  for(auto f : in.mesh.faces())
    area[in.input_face[static_cast<std::size_t>(f)]] += CGAL::Polygon_mesh_processing::face_area(f, in.mesh);
  return area;
}

} // namespace tools
