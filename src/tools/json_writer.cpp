// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/json_writer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tools {

std::string one_line(const nlohmann::ordered_json& value)
{
  const auto scalar = [](const auto& v) { return v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); };
  std::string s;
  if(value.is_object()) {
    for(const auto& item : value.items())
      s += (s.empty() ? "" : ", ") + scalar(nlohmann::json(item.key())) + ": " + one_line(item.value());
    return "{" + s + "}";
  }
  if(value.is_array()) {
    for(const auto& item : value) s += (s.empty() ? "" : ", ") + one_line(item);
    return "[" + s + "]";
  }
  if(value.is_number_float()) {
    // The fewest digits that read back as the same double (nlohmann-json's Grisu2 is not always
    // shortest: 0.841613 came out as 0.8416130000000001).
    const double v = value.get<double>();
    if(!std::isfinite(v)) return "null";
    char digits[32];
    for(int precision = 1; precision <= 17; ++precision) {
      std::snprintf(digits, sizeof digits, "%.*g", precision, v);
      if(std::strtod(digits, nullptr) == v) break;
    }
    return digits;
  }
  return scalar(value);
}

std::optional<nlohmann::json> parse_json_object(const std::string& line)
{
  nlohmann::json value = nlohmann::json::parse(line, nullptr, false);
  if(value.is_discarded() || !value.is_object()) return std::nullopt;
  return value;
}

Json_object& Json_object::add(const std::string& key, const std::string& value)
{
  m_json[key] = value;
  return *this;
}

Json_object& Json_object::add(const std::string& key, bool value)
{
  m_json[key] = value;
  return *this;
}

Json_object& Json_object::add(const std::string& key, double value)
{
  if(!std::isfinite(value)) {
    m_json[key] = nullptr;
    return *this;
  }
  // The nearest double of `precision` digits, which nlohmann-json writes in as few digits.
  char digits[32];
  std::snprintf(digits, sizeof digits, "%.*g", m_precision, value);
  const double rounded = std::strtod(digits, nullptr);
  // A whole number as such (0, not 0.0), as the reports have always written it.
  if(rounded == std::nearbyint(rounded) && std::abs(rounded) < 9e15) m_json[key] = static_cast<long long>(rounded);
  else m_json[key] = rounded;
  return *this;
}

Json_object& Json_object::add(const std::string& key, const Json_object& value)
{
  m_json[key] = value.m_json;
  return *this;
}

Json_object& Json_object::add(const std::string& key, const std::vector<int>& values)
{
  m_json[key] = values;
  return *this;
}

} // namespace tools
