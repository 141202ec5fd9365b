// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/mesh_readers.h>
#include <tools/ply_reader.h>
#include <tools/stl_reader.h>

#include <CGAL/IO/OFF.h>
#include <CGAL/IO/io.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string_view>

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

bool parse_number(std::string_view w, double& x)
{
  if(w.size() > 1 && w[0] == '+' && w[1] != '-') w.remove_prefix(1); // from_chars refuses a '+'
  const auto r = std::from_chars(w.data(), w.data() + w.size(), x);
  if(r.ec == std::errc::result_out_of_range) { // strtod's answer: +-inf or 0
    const std::string copy(w);
    x = std::strtod(copy.c_str(), nullptr);
    return true;
  }
  return r.ec == std::errc() && r.ptr == w.data() + w.size();
}

std::string ply_header_problem(std::istream& is, std::uintmax_t size)
{
  std::string line;
  if(!std::getline(is, line) || line.rfind("ply", 0) != 0) return "not a PLY file";
  bool element = false;
  int formats = 0;
  std::string element_name;
  // "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME" with PLY's type names.
  auto known_types = [](const std::string& property) {
    static const std::set<std::string> types = {"char",  "uchar",  "short", "ushort", "int",   "uint",
                                                "float", "double", "int8",  "uint8",  "int16", "uint16",
                                                "int32", "uint32", "float32", "float64"};
    std::istringstream words(property);
    std::string keyword, type, count_type, item_type;
    words >> keyword >> type;
    if(type != "list") return types.count(type) > 0;
    words >> count_type >> item_type;
    return types.count(count_type) > 0 && types.count(item_type) > 0;
  };
  std::uintmax_t announced = 0;
  int coordinates = 0; // of the vertex element: bit 0 x, 1 y, 2 z, each a float or double
  auto vertex_problem = [&]() -> std::string {
    if(element_name != "vertex" || coordinates == 7) return "";
    return std::string("the vertex element has no coordinate ") + ((coordinates & 1) == 0 ? "x" : (coordinates & 2) == 0 ? "y" : "z");
  };
  for(std::size_t n = 0; std::getline(is, line); ++n) {
    if(n > 10000) return "a PLY header of more than 10000 lines";
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if(keyword == "end_header") {
      if(const std::string problem = vertex_problem(); !problem.empty()) return problem;
      if(announced > size / 2)
        return "the header announces " + std::to_string(announced) + " elements, more than a file of " +
               std::to_string(size) + " bytes can hold (truncated?)";
      return "";
    }
    if(keyword == "element") {
      if(const std::string problem = vertex_problem(); !problem.empty()) return problem;
      element = true;
      element_name.clear();
      // The count as CGAL reads it would be the digits before any junk ("12abc": 12), and a
      // count we misread is one we cannot bound (found by the fuzzer: a hang on 4e14 rows).
      std::string count;
      if(!(words >> element_name >> count) || count.find_first_not_of("0123456789") != std::string::npos)
        return "a malformed PLY element line '" + line.substr(0, 40) + "'";
      announced += count.size() > 18 ? std::uintmax_t(1e18) : std::stoull(count);
      if(announced > std::uintmax_t(1e18)) announced = std::uintmax_t(1e18);
    } else if(keyword == "property" && !element)
      return "a PLY property before any element";
    else if(keyword == "format") {
      // One format, one of PLY's three: the data scan (ply_list_problem) must read the file as
      // CGAL does (found by the fuzzer: a second format line).
      std::string name;
      words >> name;
      if(formats++ > 0) return "a PLY header with two format lines";
      if(name != "ascii" && name != "binary_little_endian" && name != "binary_big_endian")
        return "an unknown PLY format '" + name.substr(0, 40) + "'";
    }
    else if(keyword == "property" && !known_types(line))
      return "a PLY property of an unknown type '" + line.substr(0, 40) + "'";
    else if(keyword == "property" && element_name == "vertex") {
      // CGAL 5.5 reads coordinates as float or double only: another type is a null dereference.
      // A list named like a coordinate is a null dereference too (found by the fuzzer), and so
      // would be a coordinate that is missing.
      std::string type, name;
      words >> type >> name;
      if(type == "list") {
        std::string item;
        words >> item >> name;
        if(name == "x" || name == "y" || name == "z") return "vertex coordinate " + name + " is a list";
      } else if(name == "x" || name == "y" || name == "z") {
        if(type != "float" && type != "double" && type != "float32" && type != "float64")
          return "vertex coordinate " + name + " of type " + type + " (CGAL reads float or double)";
        coordinates |= name == "x" ? 1 : name == "y" ? 2 : 4;
      }
    } else if(keyword != "format" && keyword != "comment" && keyword != "obj_info" && keyword != "property" &&
              !keyword.empty())
      return "an unknown PLY header line '" + line.substr(0, 40) + "'";
  }
  return "a PLY header without end_header";
}

namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Lines of a buffer with their comments removed, and the words of the current line: one pass,
// no copies, no streams.
class Line_scanner
{
public:
  Line_scanner(const char* begin, const char* end) : m_next(begin), m_end(end) {}

  /// Moves to the next line with a word; false at the end of the buffer.
  bool next_line()
  {
    while(m_next < m_end) {
      const char* newline = static_cast<const char*>(std::memchr(m_next, '\n', static_cast<std::size_t>(m_end - m_next)));
      const char* line_end = newline ? newline : m_end;
      ++m_line_number;
      const char* hash = static_cast<const char*>(std::memchr(m_next, '#', static_cast<std::size_t>(line_end - m_next)));
      m_line_begin = m_word = m_next;
      m_line_end = hash ? hash : line_end;
      m_next = newline ? newline + 1 : m_end;
      skip_blanks();
      if(m_word < m_line_end) return true;
    }
    return false;
  }

  /// The next word of the current line, or false at its end.
  bool word(std::string_view& w)
  {
    skip_blanks();
    if(m_word == m_line_end) return false;
    const char* begin = m_word;
    while(m_word < m_line_end && !is_blank(*m_word)) ++m_word;
    w = std::string_view(begin, static_cast<std::size_t>(m_word - begin));
    return true;
  }

  /// The words of the current line from its start (for messages).
  std::size_t words_on_line() const
  {
    std::size_t n = 0;
    for(const char* c = m_line_begin; c < m_line_end;) {
      while(c < m_line_end && is_blank(*c)) ++c;
      if(c == m_line_end) break;
      ++n;
      while(c < m_line_end && !is_blank(*c)) ++c;
    }
    return n;
  }

  std::size_t line_number() const { return m_line_number; }

private:
  void skip_blanks()
  {
    while(m_word < m_line_end && is_blank(*m_word)) ++m_word;
  }
  const char* m_next;
  const char* m_end;
  const char* m_line_begin = nullptr;
  const char* m_line_end = nullptr;
  const char* m_word = nullptr;
  std::size_t m_line_number = 0;
};


// A whole word of at most 18 decimal digits.
bool parse_count(std::string_view w, std::uintmax_t& n)
{
  if(w.empty() || w.size() > 18) return false;
  n = 0;
  for(char c : w) {
    if(c < '0' || c > '9') return false;
    n = 10 * n + static_cast<std::uintmax_t>(c - '0');
  }
  return true;
}

// The rest of `is`, at most `size` bytes, in one buffer: the size is known, so there is one
// read and no per-line allocation.
std::string whole_file(std::istream& is, std::uintmax_t size)
{
  std::string buffer(static_cast<std::size_t>(size), '\0');
  is.read(&buffer[0], static_cast<std::streamsize>(buffer.size()));
  buffer.resize(static_cast<std::size_t>(is.gcount()));
  return buffer;
}

std::string quoted_start(std::string_view w) { return std::string(w.substr(0, 20)); }

} // namespace

std::string read_ascii_off(std::istream& is, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons, std::uintmax_t size)
{
  return read_ascii_off(whole_file(is, size), points, polygons);
}

std::string read_ascii_off(std::string_view buffer, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons)
{
  const std::uintmax_t size = buffer.size();
  Line_scanner lines(buffer.data(), buffer.data() + buffer.size());
  auto at_line = [&] { return "line " + std::to_string(lines.line_number()); };

  std::string_view w;
  if(!lines.next_line()) return "the file is empty";
  lines.word(w);
  const std::string keyword(w);
  const std::size_t off = keyword.rfind("OFF");
  if(off == std::string::npos || off + 3 != keyword.size() ||
     keyword.substr(0, off).find_first_not_of("STCN4") != std::string::npos)
    return "not an OFF file (no OFF keyword)";
  const bool homogeneous = keyword.substr(0, off).find('4') != std::string::npos;
  bool more = lines.word(w);
  if(more && w == "BINARY") return "binary";
  if(!more) {
    if(!lines.next_line()) return "truncated: no vertex and face counts";
    lines.word(w);
  }
  std::uintmax_t nv = 0, nf = 0;
  std::string_view second;
  if(!parse_count(w, nv) || !lines.word(second) || !parse_count(second, nf))
    return at_line() + ": not the vertex and face counts";
  if(nv + nf > size / 2)
    return "the header announces " + std::to_string(nv + nf) + " elements, more than a file of " +
           std::to_string(size) + " bytes can hold (truncated?)";
  points.clear();
  polygons.clear();
  points.reserve(static_cast<std::size_t>(nv));
  polygons.reserve(static_cast<std::size_t>(nf));
  const std::size_t needed = homogeneous ? 4 : 3;
  for(std::uintmax_t v = 0; v < nv; ++v) {
    if(!lines.next_line()) return "truncated: " + std::to_string(v) + " of " + std::to_string(nv) + " vertices";
    double c[4] = {0, 0, 0, 1};
    for(std::size_t i = 0; i < needed; ++i) {
      if(!lines.word(w)) return at_line() + ": a vertex needs " + std::to_string(needed) + " coordinates";
      if(!parse_number(w, c[i])) {
        if(lines.words_on_line() < needed) return at_line() + ": a vertex needs " + std::to_string(needed) + " coordinates";
        return at_line() + ": '" + quoted_start(w) + "' is not a number";
      }
    }
    points.emplace_back(c[0] / c[3], c[1] / c[3], c[2] / c[3]);
  }
  for(std::uintmax_t f = 0; f < nf; ++f) {
    if(!lines.next_line()) return "truncated: " + std::to_string(f) + " of " + std::to_string(nf) + " faces";
    std::string_view count_word;
    lines.word(count_word);
    std::uintmax_t n = 0;
    auto announces = [&] {
      return "face " + std::to_string(f) + " announces " + quoted_start(count_word) + " vertices (" + at_line() + ")";
    };
    if(!parse_count(count_word, n)) return announces();
    // A line short of the n indices is reported as such before any index on it (checked only
    // on the error paths: a second scan of every line would cost a third of the time).
    std::vector<std::size_t> face;
    face.reserve(static_cast<std::size_t>((std::min)(n, std::uintmax_t(64))));
    for(std::uintmax_t i = 0; i < n; ++i) {
      if(!lines.word(w)) return announces();
      std::uintmax_t id = 0;
      const bool index = parse_count(w, id);
      if((!index || id >= nv) && lines.words_on_line() < n + 1) return announces();
      if(!index) return at_line() + ": '" + quoted_start(w) + "' is not a vertex index";
      if(id >= nv)
        return "face " + std::to_string(f) + " refers to vertex " + std::to_string(id) + " of " + std::to_string(nv);
      face.push_back(static_cast<std::size_t>(id));
    }
    polygons.push_back(std::move(face));
  }
  return "";
}

std::string read_ascii_obj(std::istream& is, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons, std::uintmax_t size)
{
  return read_ascii_obj(whole_file(is, size), points, polygons);
}

std::string read_ascii_obj(std::string_view buffer, std::vector<Point>& points,
                           std::vector<std::vector<std::size_t>>& polygons)
{
  Line_scanner lines(buffer.data(), buffer.data() + buffer.size());
  auto at_line = [&] { return "line " + std::to_string(lines.line_number()); };
  points.clear();
  polygons.clear();
  std::string_view w;
  while(lines.next_line()) {
    lines.word(w);
    if(w == "v") {
      double c[3];
      for(double& x : c) {
        if(!lines.word(w)) return at_line() + ": a vertex needs 3 coordinates";
        if(!parse_number(w, x)) return at_line() + ": '" + quoted_start(w) + "' is not a number";
      }
      points.emplace_back(c[0], c[1], c[2]); // a fourth (w) or colours after them are not read, as CGAL does
    } else if(w == "f") {
      std::vector<std::size_t> face;
      while(lines.word(w)) {
        // v, v/vt, v//vn or v/vt/vn: the vertex is the integer before the first slash.
        const std::string_view vertex = w.substr(0, w.find('/'));
        const bool negative = !vertex.empty() && vertex[0] == '-';
        std::uintmax_t i = 0;
        if(!parse_count(negative ? vertex.substr(1) : vertex, i))
          return at_line() + ": '" + quoted_start(w) + "' is not a vertex index";
        const std::string face_number = "face " + std::to_string(polygons.size());
        if(i == 0) return face_number + " refers to vertex 0 (" + at_line() + "; OBJ counts from 1)";
        // A negative index counts back from the last vertex read so far.
        if(negative && i > points.size())
          return face_number + " refers to vertex -" + std::to_string(i) + ", before the first (" + at_line() + ")";
        face.push_back(negative ? static_cast<std::size_t>(points.size() - i) : static_cast<std::size_t>(i - 1));
      }
      polygons.push_back(std::move(face));
    }
    // Every other statement (vt, vn, g, o, s, usemtl, mtllib, l, ...) carries nothing we use.
  }
  return "";
}

std::string read_polygon_soup(std::istream& is, const std::string& format, std::uintmax_t size,
                              std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  return read_polygon_soup(whole_file(is, size), format, points, polygons);
}

namespace {

// `data` as a read-only, seekable stream, without a copy (std::istringstream copies its string).
class Buffer_view : public std::streambuf
{
public:
  explicit Buffer_view(std::string_view data)
  {
    char* begin = const_cast<char*>(data.data()); // never written: no put area, no putback
    setg(begin, begin, begin + data.size());
  }

protected:
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override
  {
    char* target = (dir == std::ios_base::beg ? eback() : dir == std::ios_base::cur ? gptr() : egptr()) + off;
    if(target < eback() || target > egptr()) return pos_type(off_type(-1));
    setg(eback(), target, egptr());
    return pos_type(target - eback());
  }
  pos_type seekpos(pos_type pos, std::ios_base::openmode which) override
  {
    return seekoff(off_type(pos), std::ios_base::beg, which);
  }
};

} // namespace

std::string read_polygon_soup(std::string_view data, const std::string& format, std::vector<Point>& points,
                              std::vector<std::vector<std::size_t>>& polygons)
{
  if(format == "ply") {
    Buffer_view view(data);
    std::istream header(&view);
    if(const std::string problem = ply_header_problem(header, data.size()); !problem.empty()) return problem;
    return read_ply(data, points, polygons);
  }
  if(format == "stl") return read_stl(data, points, polygons);
  if(format == "obj") return read_ascii_obj(data, points, polygons);
  if(format == "off") {
    const std::string problem = read_ascii_off(data, points, polygons);
    if(problem != "binary") return problem;
  }
  bool read = false;
  try {
    // CGAL's readers report on std::cerr; the tool's one-line reason is enough.
    Silenced_cerr quiet;
    const auto np = CGAL::parameters::verbose(false);
    Buffer_view view(data);
    std::istream is(&view);
    CGAL::IO::set_mode(is, CGAL::IO::BINARY);
    read = CGAL::IO::read_OFF(is, points, polygons, np); // OFF BINARY
  } catch(const std::exception&) {
    read = false; // CGAL's readers throw on some malformed input (length_error, bad_alloc)
  }
  return read ? "" : "truncated, a vertex index out of range, a number that is not one, or not a mesh";
}

} // namespace tools
