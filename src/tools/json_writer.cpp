// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/json_writer.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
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

bool json_string_field(const std::string& line, const std::string& key, std::string& value)
{
  // Inside a string every quote is escaped, so `"key": "` is found only where a field begins.
  const std::string opening = json_string(key) + ": \"";
  const std::size_t at = line.find(opening);
  if(at == std::string::npos) return false;
  value.clear();
  for(std::size_t i = at + opening.size(); i < line.size(); ++i) {
    const char c = line[i];
    if(c == '"') return true;
    if(c != '\\') {
      value += c;
      continue;
    }
    if(++i == line.size()) return false;
    if(line[i] == 'u') { // \u00XX, a control character
      if(i + 4 >= line.size()) return false;
      value += static_cast<char>(std::strtol(line.substr(i + 1, 4).c_str(), nullptr, 16));
      i += 4;
    } else
      value += line[i] == 'n' ? '\n' : line[i] == 't' ? '\t' : line[i];
  }
  return false;
}

bool is_complete_json_object(const std::string& line)
{
  int depth = 0;
  bool in_string = false;
  for(std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if(in_string) {
      if(c == '\\') ++i;
      else if(c == '"') in_string = false;
    } else if(c == '"')
      in_string = true;
    else if(c == '{' || c == '[')
      ++depth;
    else if((c == '}' || c == ']') && --depth == 0)
      return c == '}' && i + 1 == line.size() && line[0] == '{';
  }
  return false;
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
