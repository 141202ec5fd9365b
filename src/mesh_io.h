// SPDX-License-Identifier: GPL-3.0-or-later
// Reading meshes for the command-line tools, and writing their outputs atomically.

#ifndef CGAL_EXT_SRC_MESH_IO_H
#define CGAL_EXT_SRC_MESH_IO_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/IO/io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <iostream>
#include <map>
#include <sstream>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tools {

/// Sends std::cerr nowhere while it lives.
class Silenced_cerr
{
public:
  Silenced_cerr() : m_saved(std::cerr.rdbuf(nullptr)) {}
  ~Silenced_cerr() { std::cerr.rdbuf(m_saved); }
  Silenced_cerr(const Silenced_cerr&) = delete;
  Silenced_cerr& operator=(const Silenced_cerr&) = delete;

private:
  std::streambuf* m_saved;
};

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;

/// A mesh as read from a file, triangulated: triangle t of `mesh` comes from input face
/// `input_face[t]`, so per-face outputs can be written in the input file's face order. An input
/// face that gave no triangle (degenerate, or a duplicate of an earlier face) takes the outputs
/// of triangle `stand_in[f]`.
struct Input_mesh
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons; // as in the file
  Mesh mesh;
  std::vector<std::size_t> input_face;
  std::vector<std::size_t> stand_in; // per input face; meaningful where it gave no triangle
  // What reading repaired, for the tool's report.
  std::size_t merged_points = 0;     // vertices at the coordinates of an earlier one, merged
  std::size_t polygons_split = 0;    // faces of more than 3 vertices, triangulated
  std::size_t degenerate_faces = 0;  // faces of fewer than 3 distinct vertices, dropped
  std::size_t duplicate_faces = 0;   // faces on the vertices of an earlier face, dropped
  bool reoriented = false; // the soup needed orient_polygon_soup (non-manifold or inconsistent)
  std::size_t points_split = 0; // vertices duplicated by it at non-manifold vertices and edges
};

/// The triangles of a polygon soup, in order, with what reading them repaired: vertices with
/// equal coordinates merged, polygons fanned into triangles, repeated vertices removed, faces
/// with fewer than 3 distinct vertices and repeats of an earlier face dropped. Throws
/// std::runtime_error for an empty soup, non-finite coordinates or out-of-range indices.
inline std::vector<std::array<std::size_t, 3>> triangulate_soup(Input_mesh& in, const std::string& name)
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
    if(same) ++in.merged_points;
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
      ++in.degenerate_faces;
      face_of_dropped.push_back(f);
      continue;
    }
    if(ring.size() > 3) ++in.polygons_split;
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
    if(!kept) ++in.duplicate_faces;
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

/// An empty string when the PLY header in `is` is well formed enough for CGAL's reader and
/// its element counts fit in `size` bytes (every element takes at least 2), else the reason.
/// CGAL 5.5's PLY reader indexes past its element list on a `property` line that comes before
/// any `element` line, dereferences null on vertex coordinates that are not float or double
/// (both found by the fuzzer), and allocates what the header announces before reading, so such
/// headers never reach it. Reads the header only; the caller rewinds the stream.
inline std::string ply_header_problem(std::istream& is, std::uintmax_t size)
{
  std::string line;
  if(!std::getline(is, line) || line.rfind("ply", 0) != 0) return "not a PLY file";
  bool element = false;
  std::string element_name;
  std::uintmax_t announced = 0;
  for(std::size_t n = 0; std::getline(is, line); ++n) {
    if(n > 10000) return "a PLY header of more than 10000 lines";
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(keyword == "end_header") {
      if(announced > size / 2)
        return "the header announces " + std::to_string(announced) + " elements, more than a file of " +
               std::to_string(size) + " bytes can hold (truncated?)";
      return "";
    }
    if(keyword == "element") {
      element = true;
      long double count = 0;
      if(words >> element_name >> count) {
        if(count < 0) return "a negative element count";
        announced += static_cast<std::uintmax_t>((std::min)(count, 1e18L));
      }
    } else if(keyword == "property" && !element)
      return "a PLY property before any element";
    else if(keyword == "property" && element_name == "vertex") {
      // CGAL 5.5 reads coordinates as float or double only: another type is a null dereference.
      std::string type, name;
      words >> type >> name;
      if((name == "x" || name == "y" || name == "z") && type != "float" && type != "double" && type != "float32" &&
         type != "float64")
        return "vertex coordinate " + name + " of type " + type + " (CGAL reads float or double)";
    } else if(keyword != "format" && keyword != "comment" && keyword != "obj_info" && keyword != "property" &&
              !keyword.empty())
      return "an unknown PLY header line '" + line.substr(0, 40) + "'";
  }
  return "a PLY header without end_header";
}

/// Reads an ASCII OFF file ([ST][C][N][4]OFF, comments, colours and normals ignored) into a
/// polygon soup; returns the reason on malformed input, "binary" for OFF BINARY (left to CGAL).
/// Our own reader because CGAL 5.5's OFF scanner, fed mutated files, reads past a colour
/// buffer, sizes a face by an unchecked count and converts negative indices out of range (all
/// found by the fuzzer).
inline std::string read_ascii_off(std::istream& is, std::vector<Point>& points,
                                  std::vector<std::vector<std::size_t>>& polygons, std::uintmax_t size)
{
  std::string line;
  std::size_t line_number = 0;
  // The next line with content, its comment removed, split into words.
  auto next_words = [&](std::vector<std::string>& words) {
    while(std::getline(is, line)) {
      ++line_number;
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos) line.erase(hash);
      std::istringstream in(line);
      words.clear();
      for(std::string w; in >> w;) words.push_back(w);
      if(!words.empty()) return true;
    }
    return false;
  };
  auto number = [](const std::string& w, double& x) {
    char* end = nullptr;
    x = std::strtod(w.c_str(), &end);
    return end == w.c_str() + w.size();
  };
  auto count = [](const std::string& w, std::uintmax_t& n) {
    if(w.empty() || w.size() > 18 || w.find_first_not_of("0123456789") != std::string::npos) return false;
    n = std::stoull(w);
    return true;
  };
  std::vector<std::string> words;
  if(!next_words(words)) return "the file is empty";
  const std::string keyword = words[0];
  const std::size_t off = keyword.rfind("OFF");
  if(off == std::string::npos || off + 3 != keyword.size() ||
     keyword.substr(0, off).find_first_not_of("STCN4") != std::string::npos)
    return "not an OFF file (no OFF keyword)";
  const bool homogeneous = keyword.substr(0, off).find('4') != std::string::npos;
  words.erase(words.begin());
  if(!words.empty() && words[0] == "BINARY") return "binary";
  if(words.empty() && !next_words(words)) return "truncated: no vertex and face counts";
  std::uintmax_t nv = 0, nf = 0;
  if(words.size() < 2 || !count(words[0], nv) || !count(words[1], nf))
    return "line " + std::to_string(line_number) + ": not the vertex and face counts";
  if(nv + nf > size / 2)
    return "the header announces " + std::to_string(nv + nf) + " elements, more than a file of " +
           std::to_string(size) + " bytes can hold (truncated?)";
  points.clear();
  polygons.clear();
  points.reserve(static_cast<std::size_t>(nv));
  polygons.reserve(static_cast<std::size_t>(nf));
  for(std::uintmax_t v = 0; v < nv; ++v) {
    if(!next_words(words)) return "truncated: " + std::to_string(v) + " of " + std::to_string(nv) + " vertices";
    double c[4] = {0, 0, 0, 1};
    const std::size_t needed = homogeneous ? 4 : 3;
    if(words.size() < needed) return "line " + std::to_string(line_number) + ": a vertex needs " + std::to_string(needed) + " coordinates";
    for(std::size_t i = 0; i < needed; ++i)
      if(!number(words[i], c[i])) return "line " + std::to_string(line_number) + ": '" + words[i].substr(0, 20) + "' is not a number";
    points.emplace_back(c[0] / c[3], c[1] / c[3], c[2] / c[3]);
  }
  for(std::uintmax_t f = 0; f < nf; ++f) {
    if(!next_words(words)) return "truncated: " + std::to_string(f) + " of " + std::to_string(nf) + " faces";
    std::uintmax_t n = 0;
    if(!count(words[0], n) || n + 1 > words.size())
      return "face " + std::to_string(f) + " announces " + words[0].substr(0, 20) + " vertices (line " +
             std::to_string(line_number) + ")";
    std::vector<std::size_t> face(static_cast<std::size_t>(n));
    for(std::size_t i = 0; i < face.size(); ++i) {
      std::uintmax_t id = 0;
      if(!count(words[i + 1], id)) return "line " + std::to_string(line_number) + ": '" + words[i + 1].substr(0, 20) + "' is not a vertex index";
      if(id >= nv)
        return "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + " of " + std::to_string(nv);
      face[i] = static_cast<std::size_t>(id);
    }
    polygons.push_back(std::move(face));
  }
  return "";
}

/// Reads a polygon soup in `format` ("off", "obj", "ply" or "stl") of `size` bytes from `is`,
/// opened in binary mode, into `in.points` and `in.polygons`; returns "" or the reason. ASCII OFF
/// is read by `read_ascii_off()`, PLY headers are checked first, the rest is CGAL's readers.
inline std::string read_polygon_soup(std::istream& is, const std::string& format, std::uintmax_t size, Input_mesh& in)
{
  if(format == "ply") {
    if(const std::string problem = ply_header_problem(is, size); !problem.empty()) return problem;
    is.clear();
    is.seekg(0);
  }
  if(format == "off") {
    const std::string problem = read_ascii_off(is, in.points, in.polygons, size);
    if(problem != "binary") return problem;
    is.clear();
    is.seekg(0);
  }
  bool read = false;
  try {
    // CGAL's readers report on std::cerr; the tool's one-line reason is enough.
    Silenced_cerr quiet;
    const auto np = CGAL::parameters::verbose(false);
    CGAL::IO::set_mode(is, format == "obj" ? CGAL::IO::ASCII : CGAL::IO::BINARY);
    if(format == "ply") read = CGAL::IO::read_PLY(is, in.points, in.polygons, np);
    else if(format == "stl") read = CGAL::IO::read_STL(is, in.points, in.polygons, np);
    else if(format == "off") read = CGAL::IO::read_OFF(is, in.points, in.polygons, np);
    else read = CGAL::IO::read_OBJ(is, in.points, in.polygons, np);
  } catch(const std::exception&) {
    read = false; // CGAL's readers throw on some malformed input (length_error, bad_alloc)
  }
  return read ? "" : "truncated, a vertex index out of range, a number that is not one, or not a mesh";
}

/// Builds `in.mesh` from the triangles; orients the soup first when it is not a polygon mesh.
inline void build_mesh(Input_mesh& in, std::vector<std::array<std::size_t, 3>>& triangles, const std::string& name)
{
  std::vector<Point> points = in.points;
  namespace PMP = CGAL::Polygon_mesh_processing;
  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles)) {
    // Keeps the triangles and their order; duplicates vertices where the soup is not manifold.
    PMP::orient_polygon_soup(points, triangles);
    in.reoriented = true;
    in.points_split = points.size() - in.points.size();
  }
  PMP::polygon_soup_to_polygon_mesh(points, triangles, in.mesh);
  if(in.mesh.number_of_faces() != triangles.size())
    throw std::runtime_error(name + ": the faces do not form a valid surface");
}

/// Reads OFF, OBJ, PLY or STL (by extension) through CGAL's IO; throws std::runtime_error with a
/// one-line reason on a missing, unreadable, empty or invalid file.
inline Input_mesh read_input_mesh(const std::string& path)
{
  namespace fs = std::filesystem;
  std::error_code ec;
  if(!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if(!fs::is_regular_file(path, ec))
    throw std::runtime_error(path + ": not a regular file" +
                             (fs::is_directory(path, ec) ? " (a folder: segment its meshes with --output-dir DIR)" : ""));
  std::string extension = fs::path(path).extension().string();
  for(char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if(extension != ".off" && extension != ".obj" && extension != ".ply" && extension != ".stl")
    throw std::runtime_error(path + ": unknown extension '" + extension + "' (OFF, OBJ, PLY or STL)");
  const std::string format = extension.substr(1);
  Input_mesh in;
  std::ifstream file(path, std::ios::binary);
  if(!file || file.peek() == std::ifstream::traits_type::eof())
    throw std::runtime_error(path + (file ? ": the file is empty" : ": cannot open it"));
  if(const std::string problem = read_polygon_soup(file, format, fs::file_size(path, ec), in); !problem.empty())
    throw std::runtime_error(path + ": cannot read it as " + format + " (" + problem + ")");
  std::vector<std::array<std::size_t, 3>> triangles = triangulate_soup(in, path);
  build_mesh(in, triangles, path);
  return in;
}

/// Output files written as one transaction: each is written to a temporary name beside its
/// path by `stage()`, and `commit()` renames them all once every one is complete. Until then
/// nothing exists under the final names, and a failure (or an exception that destroys the
/// object) removes the temporary files: no partial output is ever left behind.
class Output_files
{
public:
  Output_files() = default;
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;
  ~Output_files()
  {
    for(const auto& f : m_staged) std::remove(f.second.c_str());
  }

  /// Writes `path`'s content through `write` into its temporary file; throws
  /// std::runtime_error with the reason when it cannot.
  void stage(const std::string& path, const std::function<void(std::ostream&)>& write)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    if(fs::is_directory(path, ec)) throw std::runtime_error(path + ": is a directory");
    const std::string tmp = path + ".tmp~";
    m_staged.emplace_back(path, tmp);
    std::ofstream out(tmp, std::ios::binary);
    if(!out) throw std::runtime_error(path + ": cannot write here (" + std::strerror(errno) + ")");
    write(out);
    out.flush();
    if(!out) throw std::runtime_error(path + ": writing failed (" + std::strerror(errno) + ")");
  }

  /// Renames every staged file to its path.
  void commit()
  {
    for(std::size_t i = 0; i < m_staged.size(); ++i)
      if(std::rename(m_staged[i].second.c_str(), m_staged[i].first.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        for(std::size_t j = 0; j < i; ++j) std::remove(m_staged[j].first.c_str());
        throw std::runtime_error(m_staged[i].first + ": cannot write here (" + reason + ")");
      }
    m_staged.clear();
  }

private:
  std::vector<std::pair<std::string, std::string>> m_staged; // path, temporary name
};

/// Writes one file through `write` atomically (see `Output_files`).
inline void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  Output_files files;
  files.stage(path, write);
  files.commit();
}

/// An ASCII PLY of the input polygons with one colour per face, staged in `files`.
inline void write_coloured_ply(Output_files& files, const std::string& path, const Input_mesh& in,
                               const std::vector<std::array<unsigned char, 3>>& colour)
{
  files.stage(path, [&](std::ostream& out) {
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
