// SPDX-License-Identifier: GPL-3.0-or-later
// The tools' one JSON writer: objects of named values, written on one line as
// {"key": value, ...}, numbers at a chosen precision, non-finite numbers as null.

#ifndef CGAL_EXT_TOOLS_JSON_WRITER_H
#define CGAL_EXT_TOOLS_JSON_WRITER_H

#include <string>
#include <type_traits>
#include <vector>

namespace tools {

/// `s` as a JSON string literal, quoted and escaped.
std::string json_string(const std::string& s);

/// The string value of the first field named `key` in a line this writer wrote, unescaped; false
/// if there is none (reads back a --summary line for --resume).
bool json_string_field(const std::string& line, const std::string& key, std::string& value);

/// Whether `line` is one whole object as this writer writes it: from '{' to its matching '}',
/// every string closed (a line cut short by a crash is not).
bool is_complete_json_object(const std::string& line);

/// A JSON object built field by field, in order.
class Json_object
{
public:
  /// Numbers are written with `precision` significant digits.
  explicit Json_object(int precision = 6) : m_precision(precision) {}

  Json_object& add(const std::string& key, const std::string& value);
  Json_object& add(const std::string& key, const char* value) { return add(key, std::string(value)); }
  Json_object& add(const std::string& key, bool value);
  Json_object& add(const std::string& key, double value);
  Json_object& add(const std::string& key, const Json_object& value);
  Json_object& add(const std::string& key, const std::vector<int>& values);
  template <typename Integer, typename = std::enable_if_t<std::is_integral<Integer>::value>>
  Json_object& add(const std::string& key, Integer value)
  {
    return add_raw(key, std::to_string(value));
  }

  /// The object as one line.
  std::string str() const { return "{" + m_fields + "}"; }

private:
  Json_object& add_raw(const std::string& key, const std::string& value);
  std::string number(double value) const;

  int m_precision;
  std::string m_fields;
};

} // namespace tools

#endif // CGAL_EXT_TOOLS_JSON_WRITER_H
