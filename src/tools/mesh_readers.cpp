// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/mesh_readers.h>

#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/IO/io.h>

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace tools {
namespace {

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

} // namespace

std::string ply_header_problem(std::istream& is, std::uintmax_t size)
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

std::string read_ascii_off(std::istream& is, std::vector<Point>& points,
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

std::string read_polygon_soup(std::istream& is, const std::string& format, std::uintmax_t size,
                                     std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  if(format == "ply") {
    if(const std::string problem = ply_header_problem(is, size); !problem.empty()) return problem;
    is.clear();
    is.seekg(0);
  }
  if(format == "off") {
    const std::string problem = read_ascii_off(is, points, polygons, size);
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
    if(format == "ply") read = CGAL::IO::read_PLY(is, points, polygons, np);
    else if(format == "stl") read = CGAL::IO::read_STL(is, points, polygons, np);
    else if(format == "off") read = CGAL::IO::read_OFF(is, points, polygons, np);
    else read = CGAL::IO::read_OBJ(is, points, polygons, np);
  } catch(const std::exception&) {
    read = false; // CGAL's readers throw on some malformed input (length_error, bad_alloc)
  }
  return read ? "" : "truncated, a vertex index out of range, a number that is not one, or not a mesh";
}

} // namespace tools
