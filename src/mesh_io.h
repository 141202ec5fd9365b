// SPDX-License-Identifier: GPL-3.0-or-later
// Reading meshes for the command-line tools, and writing their outputs atomically.

#ifndef CGAL_EXT_SRC_MESH_IO_H
#define CGAL_EXT_SRC_MESH_IO_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tools {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// A mesh as read from a file, triangulated: triangle t of `mesh` comes from input face
/// `input_face[t]`, so per-face outputs can be written in the input file's face order.
struct Input_mesh
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons; // as in the file
  Mesh mesh;
  std::vector<std::size_t> input_face;
  bool reoriented = false; // the soup needed orient_polygon_soup (non-manifold or inconsistent)
};

/// Reads OFF, OBJ, PLY or STL (by extension) through CGAL's IO; throws std::runtime_error with a
/// one-line reason on a missing, unreadable, empty or invalid file.
inline Input_mesh read_input_mesh(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if(!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": not a regular file");
  Input_mesh in;
  if(!CGAL::IO::read_polygon_soup(path, in.points, in.polygons))
    throw std::runtime_error(path + ": cannot read it as a mesh (OFF, OBJ, PLY or STL by extension)");
  if(in.polygons.empty()) throw std::runtime_error(path + ": the mesh has no faces");
  for(const Point& p : in.points)
    if(!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z())))
      throw std::runtime_error(path + ": a vertex has a non-finite coordinate");
  std::vector<std::vector<std::size_t>> triangles;
  for(std::size_t f = 0; f < in.polygons.size(); ++f) {
    const auto& poly = in.polygons[f];
    if(poly.size() < 3) throw std::runtime_error(path + ": face " + std::to_string(f) + " has fewer than 3 vertices");
    for(std::size_t v : poly)
      if(v >= in.points.size())
        throw std::runtime_error(path + ": face " + std::to_string(f) + " refers to vertex " + std::to_string(v) +
                                 " of " + std::to_string(in.points.size()));
    for(std::size_t i = 1; i + 1 < poly.size(); ++i) {
      triangles.push_back({poly[0], poly[i], poly[i + 1]});
      in.input_face.push_back(f);
    }
  }
  std::vector<Point> points = in.points;
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles)) {
    // Keeps the triangles and their order; duplicates vertices where the soup is not manifold.
    PMP::orient_polygon_soup(points, triangles);
    in.reoriented = true;
  }
  PMP::polygon_soup_to_polygon_mesh(points, triangles, in.mesh);
  if(in.mesh.number_of_faces() != triangles.size())
    throw std::runtime_error(path + ": the faces do not form a valid surface");
  return in;
}

/// Writes a file through `write` into a temporary name beside `path`, then renames it, so that a
/// failure leaves no partial output; throws std::runtime_error with the reason.
inline void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  const std::string tmp = path + ".tmp~";
  {
    std::ofstream out(tmp, std::ios::binary);
    if(!out) throw std::runtime_error(path + ": cannot write here");
    write(out);
    out.flush();
    if(!out) {
      out.close();
      std::remove(tmp.c_str());
      throw std::runtime_error(path + ": writing failed");
    }
  }
  if(std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write here");
  }
}

/// An ASCII PLY of the input polygons with one colour per face.
inline void write_coloured_ply(const std::string& path, const Input_mesh& in,
                               const std::vector<std::array<unsigned char, 3>>& colour)
{
  write_file_atomically(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\nelement vertex " << in.points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << in.polygons.size()
        << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    out.precision(9);
    for(const Point& p : in.points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    for(std::size_t f = 0; f < in.polygons.size(); ++f) {
      out << in.polygons[f].size();
      for(std::size_t v : in.polygons[f]) out << ' ' << v;
      out << ' ' << int(colour[f][0]) << ' ' << int(colour[f][1]) << ' ' << int(colour[f][2]) << '\n';
    }
  });
}

/// Reads a segmentation in the benchmark's .seg format: one 0-based label per line, `faces` of
/// them; throws std::runtime_error with the reason otherwise.
inline std::vector<std::size_t> read_segmentation(const std::string& path, std::size_t faces)
{
  std::ifstream in(path);
  if(!in) throw std::runtime_error(path + ": cannot read");
  std::vector<std::size_t> labels;
  std::string token;
  while(in >> token) {
    std::size_t used = 0;
    long long v = -1;
    try {
      v = std::stoll(token, &used);
    } catch(...) {
      used = 0;
    }
    if(used != token.size() || v < 0)
      throw std::runtime_error(path + ": line " + std::to_string(labels.size() + 1) + " is not a label ('" + token + "')");
    labels.push_back(static_cast<std::size_t>(v));
  }
  if(labels.size() != faces)
    throw std::runtime_error(path + ": " + std::to_string(labels.size()) + " labels for a mesh of " + std::to_string(faces) +
                             " faces");
  return labels;
}

} // namespace tools

#endif // CGAL_EXT_SRC_MESH_IO_H
