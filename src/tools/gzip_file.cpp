// SPDX-License-Identifier: GPL-3.0-or-later

#include <tools/gzip_file.h>

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <new>
#include <stdexcept>
#include <utility>
#include <vector>

namespace tools {

bool is_gzip_path(const std::string& path)
{
  if(path.size() < 3) return false;
  std::string tail = path.substr(path.size() - 3);
  for(char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return tail == ".gz";
}

bool has_gzip_magic(std::string_view bytes)
{
  return bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0x1f && static_cast<unsigned char>(bytes[1]) == 0x8b;
}

Byte_buffer::Byte_buffer(Byte_buffer&& other) noexcept
    : m_data(std::exchange(other.m_data, nullptr)), m_size(std::exchange(other.m_size, 0)),
      m_capacity(std::exchange(other.m_capacity, 0))
{}

Byte_buffer::~Byte_buffer() { std::free(m_data); }

void Byte_buffer::reserve(std::size_t capacity)
{
  if(capacity <= m_capacity) return;
  char* grown = static_cast<char*>(std::realloc(m_data, capacity));
  if(grown == nullptr) throw std::bad_alloc();
  m_data = grown;
  m_capacity = capacity;
}

char* Byte_buffer::room(std::size_t n)
{
  if(m_size + n > m_capacity) reserve((std::max)(m_size + n, m_capacity + m_capacity / 2));
  return m_data + m_size;
}

namespace {

// Inflates one gzip member read by `next_input` (which fills a chunk and returns its size, 0 at
// the end) into `out`, at most `limit` bytes.
void inflate_member(const std::function<std::size_t(char*, std::size_t)>& next_input, std::uintmax_t limit,
                    Byte_buffer& out)
{
  z_stream z{};
  if(inflateInit2(&z, 16 + MAX_WBITS) != Z_OK) throw std::runtime_error("cannot start zlib");
  struct End { z_stream& z; ~End() { inflateEnd(&z); } } end{z};
  std::vector<char> input(1 << 20);
  std::uintmax_t consumed = 0;
  constexpr std::size_t chunk = 1 << 20;
  for(int status = Z_OK; status != Z_STREAM_END;) {
    if(z.avail_in == 0) {
      z.avail_in = static_cast<uInt>(next_input(input.data(), input.size()));
      z.next_in = reinterpret_cast<Bytef*>(input.data());
      consumed += z.avail_in;
      if(z.avail_in == 0) throw std::runtime_error("truncated gzip data");
    }
    // One byte past the limit at most, to tell a file of exactly `limit` bytes from a larger one.
    const std::uintmax_t left = limit - out.size();
    const std::size_t room = left >= chunk ? chunk : static_cast<std::size_t>(left) + 1;
    z.next_out = reinterpret_cast<Bytef*>(out.room(room));
    z.avail_out = static_cast<uInt>(room);
    status = inflate(&z, Z_NO_FLUSH);
    if(status != Z_OK && status != Z_STREAM_END && status != Z_BUF_ERROR)
      throw std::runtime_error(std::string("corrupt gzip data (") + (z.msg ? z.msg : "zlib") + ")");
    out.commit(room - z.avail_out);
    if(out.size() > limit)
      throw std::runtime_error("decompresses to more than " + std::to_string(limit) + " bytes, the memory limit");
    // Past a few MB, a file that grows more than any mesh file does is not read to its end.
    if(out.size() > (std::uintmax_t(64) << 20) && out.size() > max_gzip_expansion * static_cast<double>(consumed))
      throw std::runtime_error("expands more than " + std::to_string(static_cast<int>(max_gzip_expansion)) +
                               " times its compressed size, which no mesh file does (a decompression bomb?)");
  }
  if(out.size() == 0) throw std::runtime_error("the file is empty (once decompressed)");
}

} // namespace

std::string gunzip(std::string_view compressed, std::uintmax_t limit)
{
  if(!has_gzip_magic(compressed)) throw std::runtime_error("not gzip data");
  Byte_buffer out;
  std::size_t given = 0;
  inflate_member(
      [&](char* chunk, std::size_t size) {
        const std::size_t n = (std::min)(size, compressed.size() - given);
        std::copy_n(compressed.data() + given, n, chunk);
        given += n;
        return n;
      },
      limit, out);
  return std::string(out.view());
}

Byte_buffer read_gzip_file(const std::string& path, std::uintmax_t limit)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if(!in) throw std::runtime_error(path + ": cannot open it");
  const std::uintmax_t compressed = static_cast<std::uintmax_t>(in.tellg());
  if(compressed == 0) throw std::runtime_error(path + ": the file is empty");
  char magic[2] = {0, 0};
  in.seekg(0);
  in.read(magic, 2);
  if(!has_gzip_magic(std::string_view(magic, static_cast<std::size_t>(in.gcount()))))
    throw std::runtime_error(path + ": not gzip data (a .gz name)");
  // The size the file declares, modulo 2^32 (its last four bytes, little-endian): refused now
  // when it passes the limit; otherwise it sizes the buffer once (it may lie: the limit holds).
  std::uintmax_t declared = 0;
  if(compressed >= 18) {
    unsigned char tail[4];
    in.seekg(static_cast<std::streamoff>(compressed - 4));
    in.read(reinterpret_cast<char*>(tail), 4);
    declared = tail[0] | (tail[1] << 8) | (tail[2] << 16) | (std::uintmax_t(tail[3]) << 24);
  }
  if(declared > limit)
    throw std::runtime_error(path + ": decompresses to " + std::to_string(declared) + " bytes, more than the memory limit (" +
                             std::to_string(limit) + " bytes)");
  in.clear();
  in.seekg(0);
  Byte_buffer out;
  try {
    out.reserve(static_cast<std::size_t>(
        (std::min)(static_cast<double>(declared), max_gzip_expansion * static_cast<double>(compressed))) + 1);
    inflate_member(
        [&](char* chunk, std::size_t size) {
          in.read(chunk, static_cast<std::streamsize>(size));
          return static_cast<std::size_t>(in.gcount());
        },
        limit, out);
  } catch(const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  return out;
}

} // namespace tools
