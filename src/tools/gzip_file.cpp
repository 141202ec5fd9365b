// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/gzip_file.h>

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <stdexcept>

namespace tools {

bool is_gzip_path(const std::string& path)
{
  if(path.size() < 3) return false;
  std::string tail = path.substr(path.size() - 3);
  for(char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == ".gz";
}

std::string read_gzip_file(const std::string& path, std::uintmax_t limit)
{
  // zlib reads a file without the gzip magic as plain data: check the magic first, so that a
  // mislabelled file is reported as such.
  {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if(f == nullptr) throw std::runtime_error(path + ": cannot open it");
    unsigned char magic[2] = {0, 0};
    const std::size_t got = std::fread(magic, 1, 2, f);
    std::fclose(f);
    if(got == 0) throw std::runtime_error(path + ": the file is empty");
    if(got < 2 || magic[0] != 0x1f || magic[1] != 0x8b) throw std::runtime_error(path + ": not gzip data (a .gz name)");
  }
  gzFile in = gzopen(path.c_str(), "rb");
  if(in == nullptr) throw std::runtime_error(path + ": cannot open it");
  gzbuffer(in, 1 << 17);
  std::string content;
  char chunk[1 << 16];
  for(;;) {
    const int got = gzread(in, chunk, sizeof chunk);
    if(got < 0) {
      int code = 0;
      const std::string reason = gzerror(in, &code);
      gzclose(in);
      throw std::runtime_error(path + ": corrupt gzip data (" + reason + ")");
    }
    if(got == 0) break;
    if(content.size() + static_cast<std::size_t>(got) > limit) {
      gzclose(in);
      throw std::runtime_error(path + ": decompresses to more than " + std::to_string(limit) + " bytes");
    }
    content.append(chunk, static_cast<std::size_t>(got));
  }
  // A stream cut short ends without its trailer: zlib says so at the end.
  int code = Z_OK;
  const std::string reason = gzerror(in, &code);
  const int closed = gzclose(in);
  if(code != Z_OK || closed == Z_BUF_ERROR)
    throw std::runtime_error(path + ": truncated gzip data" + (reason.empty() ? std::string() : " (" + reason + ")"));
  if(content.empty()) throw std::runtime_error(path + ": the file is empty (once decompressed)");
  return content;
}

} // namespace tools
