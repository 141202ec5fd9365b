// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/gzip_file.h>

#include <zlib.h>

#include <cctype>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace tools {

bool is_gzip_path(const std::string& path)
{
  if(path.size() < 3) return false;
  std::string tail = path.substr(path.size() - 3);
  for(char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == ".gz";
}

bool has_gzip_magic(const std::string& bytes)
{
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
}

std::string gunzip(const std::string& compressed, std::uintmax_t limit)
{
  if(!has_gzip_magic(compressed)) throw std::runtime_error("not gzip data");
  z_stream z{};
  if(inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw std::runtime_error("cannot start zlib");
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(compressed.data()));
  z.avail_in = static_cast<uInt>(compressed.size()); // callers' files are far below 4 GiB compressed
  std::string out;
  char chunk[1 << 16];
  int status = Z_OK;
  while(status != Z_STREAM_END) {
    z.next_out = reinterpret_cast<Bytef*>(chunk);
    z.avail_out = sizeof chunk;
    status = inflate(&z, Z_NO_FLUSH);
    if(status != Z_OK && status != Z_STREAM_END) {
      const std::string reason = status == Z_BUF_ERROR ? "truncated gzip data"
                                                       : std::string("corrupt gzip data (") + (z.msg ? z.msg : "zlib") + ")";
      inflateEnd(&z);
      throw std::runtime_error(reason);
    }
    const std::size_t produced = sizeof chunk - z.avail_out;
    if(out.size() + produced > limit) {
      inflateEnd(&z);
      throw std::runtime_error("decompresses to more than " + std::to_string(limit) + " bytes");
    }
    out.append(chunk, produced);
    if(status == Z_OK && z.avail_in == 0 && produced == 0) { // input used up before the stream's end
      inflateEnd(&z);
      throw std::runtime_error("truncated gzip data");
    }
  }
  inflateEnd(&z);
  if(out.empty()) throw std::runtime_error("the file is empty (once decompressed)");
  return out;
}

std::string read_gzip_file(const std::string& path, std::uintmax_t limit)
{
  std::ifstream in(path, std::ios::binary);
  if(!in) throw std::runtime_error(path + ": cannot open it");
  const std::string compressed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(compressed.empty()) throw std::runtime_error(path + ": the file is empty");
  if(!has_gzip_magic(compressed)) throw std::runtime_error(path + ": not gzip data (a .gz name)");
  try {
    return gunzip(compressed, limit);
  } catch(const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

} // namespace tools
