// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/json_writer.h>

#include <cmath>
#include <cstdio>
#include <sstream>

namespace tools {

std::string json_string(const std::string& s)
{
  std::string r = "\"";
  for(char c : s) {
    if(c == '"' || c == '\\') r += '\\';
    if(static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      r += buf;
    } else
      r += c;
  }
  return r + "\"";
}

Json_object& Json_object::add_raw(const std::string& key, const std::string& value)
{
  if(!m_fields.empty()) m_fields += ", ";
  m_fields += json_string(key) + ": " + value;
  return *this;
}

std::string Json_object::number(double value) const
{
  if(!std::isfinite(value)) return "null";
  std::ostringstream s;
  s.precision(m_precision);
  s << value;
  return s.str();
}

Json_object& Json_object::add(const std::string& key, const std::string& value) { return add_raw(key, json_string(value)); }

Json_object& Json_object::add(const std::string& key, bool value) { return add_raw(key, value ? "true" : "false"); }

Json_object& Json_object::add(const std::string& key, double value) { return add_raw(key, number(value)); }

Json_object& Json_object::add(const std::string& key, const Json_object& value) { return add_raw(key, value.str()); }

Json_object& Json_object::add(const std::string& key, const std::vector<int>& values)
{
  std::string list;
  for(int v : values) list += (list.empty() ? "" : ", ") + std::to_string(v);
  return add_raw(key, "[" + list + "]");
}

} // namespace tools
