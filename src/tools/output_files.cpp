// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/output_files.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace tools {

Output_files::~Output_files()
{
  for(const auto& f : m_staged) std::remove(f.second.c_str());
}

void Output_files::stage(const std::string& path, const std::function<void(std::ostream&)>& write)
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

void Output_files::commit()
{
  for(std::size_t i = 0; i < m_staged.size(); ++i)
    if(std::rename(m_staged[i].second.c_str(), m_staged[i].first.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      for(std::size_t j = 0; j < i; ++j) std::remove(m_staged[j].first.c_str());
      throw std::runtime_error(m_staged[i].first + ": cannot write here (" + reason + ")");
    }
  m_staged.clear();
  for(const std::string& f : m_stale) std::remove(f.c_str());
  m_stale.clear();
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write)
{
  Output_files files;
  files.stage(path, write);
  files.commit();
}


} // namespace tools
