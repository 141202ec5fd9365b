// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/stl_reader.h>

#include <array>
#include <cstdint>
#include <cstring>

namespace tools {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

// Each distinct point once, in order of first appearance (CGAL's std::map<Point, int> gives
// the same indices); equality is that of doubles, so -0 is 0. An open-addressing table of
// indices into the points, grown at half full: no allocation per point.
class Point_indices
{
public:
  explicit Point_indices(std::vector<Point>& points, std::size_t expected = 0) : m_points(points)
  {
    std::size_t capacity = 64;
    while(capacity < 2 * expected) capacity *= 2;
    m_slots.assign(capacity, empty);
  }

  std::size_t index(double x, double y, double z)
  {
    if(2 * (m_points.size() + 1) > m_slots.size()) grow();
    std::size_t slot = hash(x, y, z) & (m_slots.size() - 1);
    for(;; slot = (slot + 1) & (m_slots.size() - 1)) {
      const std::size_t i = m_slots[slot];
      if(i == empty) break;
      const Point& p = m_points[i];
      if(p.x() == x && p.y() == y && p.z() == z) return i;
    }
    m_slots[slot] = m_points.size();
    m_points.emplace_back(x, y, z);
    return m_points.size() - 1;
  }

private:
  static constexpr std::size_t empty = static_cast<std::size_t>(-1);

  static std::size_t hash(double x, double y, double z)
  {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for(double c : {x, y, z}) {
      if(c == 0) c = 0; // -0 hashes as 0
      std::uint64_t bits;
      std::memcpy(&bits, &c, 8);
      h = (h ^ bits) * 0xFF51AFD7ED558CCDull;
      h ^= h >> 33;
    }
    return static_cast<std::size_t>(h);
  }

  void grow()
  {
    std::vector<std::size_t> slots(2 * m_slots.size(), empty);
    for(std::size_t i = 0; i < m_points.size(); ++i) {
      const Point& p = m_points[i];
      std::size_t slot = hash(p.x(), p.y(), p.z()) & (slots.size() - 1);
      while(slots[slot] != empty) slot = (slot + 1) & (slots.size() - 1);
      slots[slot] = i;
    }
    m_slots.swap(slots);
  }

  std::vector<Point>& m_points;
  std::vector<std::size_t> m_slots;
};

std::string read_binary(std::string_view data, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  points.clear();
  polygons.clear();
  if(data.size() < 80) return ""; // CGAL: an empty file
  if(data.size() < 84) return "truncated: no triangle count";
  std::uint32_t n = 0;
  std::memcpy(&n, data.data() + 80, 4); // little-endian, as STL is (and this host)
  if((data.size() - 84) / 50 < n)
    return "truncated: " + std::to_string(n) + " triangles announced, room for " + std::to_string((data.size() - 84) / 50);
  Point_indices indices(points, n / 2); // a closed mesh has about half as many points as triangles
  points.reserve(n / 2 + 3);
  polygons.reserve(n);
  const char* at = data.data() + 84;
  for(std::uint32_t t = 0; t < n; ++t, at += 50) {
    std::vector<std::size_t> triangle(3);
    for(int v = 0; v < 3; ++v) {
      float c[3];
      std::memcpy(c, at + 12 + 12 * v, 12);
      triangle[static_cast<std::size_t>(v)] = indices.index(c[0], c[1], c[2]);
    }
    polygons.push_back(std::move(triangle));
  }
  return "";
}

std::string read_ascii(std::string_view data, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  points.clear();
  polygons.clear();
  std::size_t at = 0;
  auto word = [&](std::string_view& w) {
    while(at < data.size() && is_space(data[at])) ++at;
    const std::size_t begin = at;
    while(at < data.size() && !is_space(data[at])) ++at;
    w = data.substr(begin, at - begin);
    return !w.empty();
  };
  Point_indices indices(points);
  bool in_solid = false, solid_found = false;
  std::string_view w;
  while(word(w)) {
    if(w == "solid") {
      if(in_solid) return "a solid inside a solid";
      in_solid = true;
    } else if(w == "endsolid") {
      in_solid = false;
      solid_found = true;
    } else if(w == "facet") {
      std::vector<std::size_t> triangle;
      for(;;) {
        if(!word(w)) return "truncated: facet " + std::to_string(polygons.size()) + " has no endfacet";
        if(w == "endfacet") break;
        if(w != "vertex") continue; // normal, outer, loop, endloop and the normal's numbers
        double c[3];
        for(double& x : c)
          if(!word(w) || !parse_number(w, x))
            return "'" + std::string(w.substr(0, 20)) + "' is not a number (facet " + std::to_string(polygons.size()) + ")";
        triangle.push_back(indices.index(c[0], c[1], c[2]));
      }
      if(triangle.size() != 3)
        return "facet " + std::to_string(polygons.size()) + " has " + std::to_string(triangle.size()) + " vertices";
      polygons.push_back(std::move(triangle));
    }
    // Any other word (the solid's name, for one) is read past, as CGAL does.
  }
  if(in_solid) return "truncated: a solid without endsolid";
  if(!solid_found) return "no solid in the file";
  return "";
}

} // namespace

std::string read_stl(std::string_view data, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  std::size_t first = 0;
  while(first < data.size() && is_space(data[first])) ++first;
  if(data.size() - first < 6) { // CGAL: an empty file
    points.clear();
    polygons.clear();
    return "";
  }
  const char after = data[first + 5];
  const bool says_ascii = data.substr(first, 5) == "solid" && (after == '\n' || after == '\r' || after == ' ');
  const std::string first_try = says_ascii ? read_ascii(data, points, polygons) : read_binary(data, points, polygons);
  if(first_try.empty()) return "";
  // The other encoding, as CGAL tries it too; the first reason is the one given.
  if((says_ascii ? read_binary(data, points, polygons) : read_ascii(data, points, polygons)).empty()) return "";
  return first_try;
}

} // namespace tools
