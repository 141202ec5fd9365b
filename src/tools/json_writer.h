// SPDX-License-Identifier: GPL-3.0-or-later
// The tools' JSON, on nlohmann-json: objects of named values written on one line as
// {"key": value, ...} (the separators the reports and summaries have always had, which scripts
// grep), numbers at a chosen precision, non-finite numbers as null; and a line read back.

#ifndef CGAL_EXT_TOOLS_JSON_WRITER_H
#define CGAL_EXT_TOOLS_JSON_WRITER_H

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace tools {

/// `value` on one line: {"key": value, ...}, [a, b]; bytes that are not UTF-8 replaced.
std::string one_line(const nlohmann::ordered_json& value);

/// The JSON object on `line`; none when the line is not one whole object (a summary line cut
/// short by a crash is not).
std::optional<nlohmann::json> parse_json_object(const std::string& line);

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
    m_json[key] = value;
    return *this;
  }

  /// The object as one line.
  std::string str() const { return one_line(m_json); }

private:
  int m_precision;
  nlohmann::ordered_json m_json = nlohmann::ordered_json::object();
};

} // namespace tools

#endif // CGAL_EXT_TOOLS_JSON_WRITER_H
