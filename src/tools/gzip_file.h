// SPDX-License-Identifier: GPL-3.0-or-later
// A gzip-compressed file's content in memory (zlib), for the readers: meshes are read from
// `elephant.off.gz` as from `elephant.off`, at about the memory of the file uncompressed.

#ifndef CGAL_EXT_TOOLS_GZIP_FILE_H
#define CGAL_EXT_TOOLS_GZIP_FILE_H

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace tools {

/// Whether `path` ends in ".gz" (in any case).
bool is_gzip_path(const std::string& path);

/// Whether `bytes` start with the gzip magic number (1f 8b).
bool has_gzip_magic(std::string_view bytes);

/// Bytes in one block of memory that grows in place (`realloc`, which remaps large blocks rather
/// than copy them): no second copy at any time, as a `std::string` that doubles would make.
class Byte_buffer
{
public:
  Byte_buffer() = default;
  Byte_buffer(const Byte_buffer&) = delete;
  Byte_buffer& operator=(const Byte_buffer&) = delete;
  Byte_buffer(Byte_buffer&& other) noexcept;
  ~Byte_buffer();
  std::string_view view() const { return {m_data, m_size}; }
  std::size_t size() const { return m_size; }
  /// Room for `capacity` bytes in all; throws std::bad_alloc.
  void reserve(std::size_t capacity);
  /// `n` more bytes, past the end, to be filled by the caller; `commit` counts them in.
  char* room(std::size_t n);
  void commit(std::size_t n) { m_size += n; }

private:
  char* m_data = nullptr;
  std::size_t m_size = 0, m_capacity = 0;
};

/// Files expand at most this many times when decompressed: mesh files compress 2 to 10 times,
/// and gzip cannot pass about 1032. A file that expands more is refused as a decompression bomb.
constexpr double max_gzip_expansion = 100;

/// `compressed` (one gzip member) decompressed; throws std::runtime_error ("not gzip data",
/// "truncated gzip data", "corrupt gzip data (...)", "decompresses to more than N bytes, the
/// memory limit", "expands more than 100 times (a decompression bomb?)").
std::string gunzip(std::string_view compressed, std::uintmax_t limit);

/// The decompressed content of the gzip file `path`, read in chunks and inflated into one
/// buffer. Throws std::runtime_error with a one-line reason when it cannot be opened, is not
/// gzip data, is corrupt or truncated, or would hold more than `limit` bytes: refused at once
/// when the size the file declares (its last four bytes) passes it, else as soon as the bytes
/// inflated do.
Byte_buffer read_gzip_file(const std::string& path, std::uintmax_t limit);

} // namespace tools

#endif // CGAL_EXT_TOOLS_GZIP_FILE_H
