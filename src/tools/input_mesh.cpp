// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/input_mesh.h>
#include <tools/generated_shapes.h>

#include <CGAL_ext/Segmentation_evaluation/segmentation_metrics.h>

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace tools {

std::vector<std::array<std::size_t, 3>> triangulate_soup(Input_mesh& in, const std::string& name)
{
  if(in.polygons.empty()) throw std::runtime_error(name + ": the mesh has no faces");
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
  std::vector<std::array<std::size_t, 3>> triangles;
  std::map<std::array<std::size_t, 3>, std::size_t> seen; // sorted vertices -> triangle
  in.input_face.clear();
  in.stand_in.assign(in.polygons.size(), 0);
  std::vector<std::size_t> face_of_dropped;
  for(std::size_t f = 0; f < in.polygons.size(); ++f) {
    const auto& poly = in.polygons[f];
    if(poly.empty()) throw std::runtime_error(name + ": face " + std::to_string(f) + " has no vertices");
    std::vector<std::size_t> ring;
    for(std::size_t v : poly) {
      if(v >= in.points.size())
        throw std::runtime_error(name + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                 " of " + std::to_string(in.points.size()));
      const std::size_t r = representative[v];
      if(ring.empty() || ring.back() != r) ring.push_back(r);
    }
    while(ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    std::vector<std::size_t> distinct = ring;
    std::sort(distinct.begin(), distinct.end());
    if(std::unique(distinct.begin(), distinct.end()) - distinct.begin() < 3) {
      ++in.repairs.degenerate_faces;
      face_of_dropped.push_back(f);
      continue;
    }
    if(ring.size() > 3) ++in.repairs.polygons_split;
    bool kept = false;
    for(std::size_t i = 1; i + 1 < ring.size(); ++i) {
      const std::array<std::size_t, 3> t = {{ring[0], ring[i], ring[i + 1]}};
      std::array<std::size_t, 3> key = t;
      std::sort(key.begin(), key.end());
      if(key[0] == key[1] || key[1] == key[2]) continue; // a fan triangle on a repeated vertex
      const auto found = seen.find(key);
      if(found != seen.end()) {
        in.stand_in[f] = found->second;
        continue;
      }
      seen.emplace(key, triangles.size());
      triangles.push_back(t);
      in.input_face.push_back(f);
      kept = true;
    }
    if(!kept) ++in.repairs.duplicate_faces;
  }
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

void build_mesh(Input_mesh& in, std::vector<std::array<std::size_t, 3>>& triangles, const std::string& name)
{
  std::vector<Point> points = in.points;
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles)) {
    // Keeps the triangles and their order; duplicates vertices where the soup is not manifold.
    PMP::orient_polygon_soup(points, triangles);
    in.repairs.reoriented = true;
    in.repairs.points_split = points.size() - in.points.size();
  }
  PMP::polygon_soup_to_polygon_mesh(points, triangles, in.mesh);
  if(in.mesh.number_of_faces() != triangles.size())
    throw std::runtime_error(name + ": the faces do not form a valid surface");
}

Input_mesh read_input_mesh(const std::string& path)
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
                             "' (OFF, OBJ, PLY or STL)");
  Input_mesh in;
  std::ifstream file(path, std::ios::binary);
  if(!file || file.peek() == std::ifstream::traits_type::eof())
    throw std::runtime_error(path + (file ? ": the file is empty" : ": cannot open it"));
  if(const std::string problem = read_polygon_soup(file, format, fs::file_size(path, ec), in.points, in.polygons); !problem.empty())
    throw std::runtime_error(path + ": cannot read it as " + format + " (" + problem + ")");
  std::vector<std::array<std::size_t, 3>> triangles = triangulate_soup(in, path);
  build_mesh(in, triangles, path);
  return in;
}

std::string mesh_format(const std::string& path)
{
  std::string extension = std::filesystem::path(path).extension().string();
  for(char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for(const char* format : {"off", "obj", "ply", "stl"})
    if(extension == std::string(".") + format) return format;
  return "";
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
  std::vector<double> sum(in.polygons.size(), 0.0);
  std::vector<int> count(in.polygons.size(), 0);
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
  std::vector<std::size_t> result(in.polygons.size(), 0);
  std::vector<std::vector<std::size_t>> of_face(in.polygons.size());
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
  const std::vector<double> triangle_area = CGAL_ext::face_areas(in.mesh);
  std::vector<double> area(in.polygons.size(), 0.0);
  for(std::size_t t = 0; t < triangle_area.size(); ++t) area[in.input_face[t]] += triangle_area[t];
  return area;
}

} // namespace tools
