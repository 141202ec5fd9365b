// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/ply_reader.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace tools {
namespace {

enum class Number_kind { signed_integer, unsigned_integer, real };

struct Number_type
{
  int size = 0;
  Number_kind kind = Number_kind::real;
};

bool number_type(std::string_view name, Number_type& t)
{
  using K = Number_kind;
  struct Entry
  {
    const char* name;
    int size;
    K kind;
  };
  static const Entry types[] = {{"char", 1, K::signed_integer},   {"int8", 1, K::signed_integer},
                                {"uchar", 1, K::unsigned_integer}, {"uint8", 1, K::unsigned_integer},
                                {"short", 2, K::signed_integer},  {"int16", 2, K::signed_integer},
                                {"ushort", 2, K::unsigned_integer}, {"uint16", 2, K::unsigned_integer},
                                {"int", 4, K::signed_integer},    {"int32", 4, K::signed_integer},
                                {"uint", 4, K::unsigned_integer}, {"uint32", 4, K::unsigned_integer},
                                {"float", 4, K::real},            {"float32", 4, K::real},
                                {"double", 8, K::real},           {"float64", 8, K::real}};
  for(const Entry& e : types)
    if(name == e.name) {
      t = {e.size, e.kind};
      return true;
    }
  return false;
}

struct Property
{
  std::string name;
  bool list = false;
  Number_type count, item; // count: of a list only; item: the scalar, or a list's items
};

struct Element
{
  std::string name;
  std::uintmax_t rows = 0;
  std::vector<Property> properties;
};

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }

// The words of one line.
std::vector<std::string_view> words_of(std::string_view line)
{
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while(i < line.size()) {
    while(i < line.size() && is_space(line[i])) ++i;
    const std::size_t begin = i;
    while(i < line.size() && !is_space(line[i])) ++i;
    if(i > begin) words.push_back(line.substr(begin, i - begin));
  }
  return words;
}

// A number of the file, as a double (coordinates) and as an integer (counts, indices).
struct Value
{
  double real = 0;
  long long integer = 0;
  bool is_integer = false;
};

// The data of the elements: binary of either byte order, or ASCII tokens.
class Data_reader
{
public:
  Data_reader(std::string_view data, bool ascii, bool big_endian)
    : m_data(data), m_ascii(ascii), m_swap(big_endian != host_is_big_endian())
  {}

  bool at_end() const { return m_at >= m_data.size(); }
  std::size_t remaining() const { return m_data.size() - std::min(m_at, m_data.size()); }

  /// Reads one number of type `t`; false at the end of the data or, in ASCII, on a token that
  /// is not a number of that kind (then `bad_token` holds it).
  bool read(const Number_type& t, Value& v)
  {
    return m_ascii ? read_token(t, v) : read_bytes(t, v);
  }

  std::string_view bad_token;

private:
  static bool host_is_big_endian()
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
  }

  bool read_bytes(const Number_type& t, Value& v)
  {
    const std::size_t size = static_cast<std::size_t>(t.size);
    if(m_data.size() - std::min(m_at, m_data.size()) < size) return false;
    unsigned char b[8];
    std::memcpy(b, m_data.data() + m_at, size);
    m_at += size;
    if(m_swap) std::reverse(b, b + size);
    v.is_integer = t.kind != Number_kind::real;
    switch(t.kind) {
    case Number_kind::real:
      if(size == 4) {
        float f;
        std::memcpy(&f, b, 4);
        v.real = f;
      } else {
        std::memcpy(&v.real, b, 8);
      }
      return true;
    case Number_kind::signed_integer: {
      std::int64_t x = 0;
      if(size == 1) x = static_cast<std::int8_t>(b[0]);
      else if(size == 2) { std::int16_t y; std::memcpy(&y, b, 2); x = y; }
      else { std::int32_t y; std::memcpy(&y, b, 4); x = y; }
      v.integer = x;
      break;
    }
    case Number_kind::unsigned_integer: {
      std::uint64_t x = 0;
      if(size == 1) x = b[0];
      else if(size == 2) { std::uint16_t y; std::memcpy(&y, b, 2); x = y; }
      else { std::uint32_t y; std::memcpy(&y, b, 4); x = y; }
      v.integer = static_cast<long long>(x);
      break;
    }
    }
    v.real = static_cast<double>(v.integer);
    return true;
  }

  bool read_token(const Number_type& t, Value& v)
  {
    while(m_at < m_data.size() && is_space(m_data[m_at])) ++m_at;
    if(m_at >= m_data.size()) return false;
    const std::size_t begin = m_at;
    while(m_at < m_data.size() && !is_space(m_data[m_at])) ++m_at;
    std::string_view w = m_data.substr(begin, m_at - begin);
    bad_token = w;
    if(w.size() > 1 && w[0] == '+' && w[1] != '-') w.remove_prefix(1); // from_chars refuses a '+'
    const char* end = w.data() + w.size();
    v.is_integer = t.kind != Number_kind::real;
    if(t.kind == Number_kind::real) {
      // A float property is a float, as CGAL reads it: rounded to float, then widened.
      std::from_chars_result r;
      if(t.size == 4) {
        float f = 0;
        r = std::from_chars(w.data(), end, f);
        v.real = f;
      } else {
        r = std::from_chars(w.data(), end, v.real);
      }
      if(r.ec == std::errc::result_out_of_range && r.ptr == end) {
        // from_chars leaves the value as it was; strtod's answer is +-inf (or 0 below the range),
        // which the repairs refuse as a non-finite coordinate.
        const std::string copy(w);
        v.real = t.size == 4 ? double(std::strtof(copy.c_str(), nullptr)) : std::strtod(copy.c_str(), nullptr);
        return true;
      }
      return r.ptr == end && r.ec == std::errc();
    }
    const auto r = std::from_chars(w.data(), end, v.integer);
    v.real = static_cast<double>(v.integer);
    return r.ec == std::errc() && r.ptr == end;
  }

  std::string_view m_data;
  std::size_t m_at = 0;
  bool m_ascii, m_swap;
};

} // namespace

std::string read_ply(std::string_view data, std::vector<Point>& points, std::vector<std::vector<std::size_t>>& polygons)
{
  // The header, line by line up to end_header (its checks are ply_header_problem's).
  std::vector<Element> elements;
  std::string format;
  std::size_t at = 0;
  bool ended = false;
  while(at < data.size() && !ended) {
    const std::size_t newline = data.find('\n', at);
    const std::size_t line_end = newline == std::string_view::npos ? data.size() : newline;
    const std::vector<std::string_view> w = words_of(data.substr(at, line_end - at));
    at = newline == std::string_view::npos ? data.size() : newline + 1;
    if(w.empty()) continue;
    if(w[0] == "end_header") ended = true;
    else if(w[0] == "format" && w.size() > 1) format = std::string(w[1]);
    else if(w[0] == "element" && w.size() > 2) {
      Element e;
      e.name = std::string(w[1]);
      if(std::from_chars(w[2].data(), w[2].data() + w[2].size(), e.rows).ec != std::errc())
        return "a malformed PLY element line";
      elements.push_back(std::move(e));
    } else if(w[0] == "property" && !elements.empty()) {
      Property p;
      if(w.size() > 4 && w[1] == "list") {
        p.list = true;
        if(!number_type(w[2], p.count) || !number_type(w[3], p.item) || p.count.kind == Number_kind::real)
          return "a PLY list of an unknown type";
        p.name = std::string(w[4]);
      } else if(w.size() > 2 && number_type(w[1], p.item)) {
        p.name = std::string(w[2]);
      } else {
        return "a PLY property of an unknown type";
      }
      elements.back().properties.push_back(std::move(p));
    }
  }
  if(!ended) return "a PLY header without end_header";
  if(format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
    return "an unknown PLY format";
  const bool ascii = format == "ascii";
  Data_reader reader(data.substr(at), ascii, format == "binary_big_endian");

  points.clear();
  polygons.clear();
  const std::string too_long = "a PLY list longer than the rest of the file (truncated or corrupt)";
  for(const Element& e : elements) {
    const bool vertices = e.name == "vertex" || e.name == "vertices";
    const bool faces = e.name == "face" || e.name == "faces";
    // The properties we keep: coordinates of vertices, the index list of faces (CGAL's names,
    // vertex_indices first).
    int coordinate[3] = {-1, -1, -1};
    int index_list = -1;
    for(std::size_t k = 0; k < e.properties.size(); ++k) {
      const Property& p = e.properties[k];
      if(vertices && !p.list && (p.name == "x" || p.name == "y" || p.name == "z")) coordinate[p.name[0] - 'x'] = int(k);
      if(faces && p.list && p.item.kind != Number_kind::real) {
        if(p.name == "vertex_indices") index_list = int(k);
        else if(p.name == "vertex_index" && (index_list < 0 || e.properties[std::size_t(index_list)].name != "vertex_indices"))
          index_list = int(k);
      }
    }
    if(faces && index_list < 0) return "the face element has no vertex_indices list";
    // A row takes at least this many bytes: reserve no more rows than the rest of the file holds.
    std::size_t row_bytes = 0;
    for(const Property& p : e.properties) row_bytes += ascii ? 2 : static_cast<std::size_t>(p.list ? p.count.size : p.item.size);
    const std::size_t most_rows = reader.remaining() / std::max<std::size_t>(1, row_bytes);
    if(vertices) points.reserve(static_cast<std::size_t>(std::min<std::uintmax_t>(e.rows, most_rows)));
    if(faces) polygons.reserve(static_cast<std::size_t>(std::min<std::uintmax_t>(e.rows, most_rows)));

    auto cut_short = [&](std::uintmax_t row) {
      return "truncated: " + std::to_string(row) + " of " + std::to_string(e.rows) + " rows of element " +
             e.name.substr(0, 40);
    };
    auto not_a_number = [&](std::uintmax_t row) {
      return "'" + std::string(reader.bad_token.substr(0, 20)) + "' is not a number (row " + std::to_string(row) +
             " of element " + e.name.substr(0, 40) + ")";
    };
    Value v;
    for(std::uintmax_t row = 0; row < e.rows; ++row) {
      double xyz[3] = {0, 0, 0};
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if(!p.list) {
          if(!reader.read(p.item, v)) return reader.at_end() ? cut_short(row) : not_a_number(row);
          for(int a = 0; a < 3; ++a)
            if(coordinate[a] == int(k)) xyz[a] = v.real;
          continue;
        }
        if(!reader.read(p.count, v)) return reader.at_end() ? cut_short(row) : not_a_number(row);
        if(v.integer < 0) return "a PLY list of " + std::to_string(v.integer) + " items";
        const std::uintmax_t count = static_cast<std::uintmax_t>(v.integer);
        const std::size_t item_bytes = ascii ? 2 : static_cast<std::size_t>(p.item.size);
        if(count > reader.remaining() / item_bytes + (ascii ? 1 : 0)) return too_long;
        const bool kept = int(k) == index_list;
        std::vector<std::size_t> face;
        if(kept) face.reserve(static_cast<std::size_t>(count));
        for(std::uintmax_t i = 0; i < count; ++i) {
          if(!reader.read(p.item, v)) return reader.at_end() ? cut_short(row) : not_a_number(row);
          if(!kept) continue;
          if(v.integer < 0)
            return "face " + std::to_string(polygons.size()) + " refers to vertex " + std::to_string(v.integer);
          face.push_back(static_cast<std::size_t>(v.integer));
        }
        if(kept) polygons.push_back(std::move(face));
      }
      if(vertices) points.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  }
  return "";
}

} // namespace tools
