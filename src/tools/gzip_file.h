// SPDX-License-Identifier: GPL-3.0-or-later
// A gzip-compressed file's content in memory (zlib), for the readers: meshes are read from
// `elephant.off.gz` as from `elephant.off`.

#ifndef CGAL_EXT_TOOLS_GZIP_FILE_H
#define CGAL_EXT_TOOLS_GZIP_FILE_H

#include <cstdint>
#include <string>

namespace tools {

/// Whether `path` ends in ".gz" (in any case).
bool is_gzip_path(const std::string& path);

/// Whether `bytes` start with the gzip magic number (1f 8b).
bool has_gzip_magic(const std::string& bytes);

/// `compressed` (one gzip member) decompressed; throws std::runtime_error ("not gzip data",
/// "truncated gzip data", "corrupt gzip data (...)", "decompresses to more than N bytes").
std::string gunzip(const std::string& compressed, std::uintmax_t limit);

/// The decompressed content of the gzip file `path`. Throws std::runtime_error with a one-line
/// reason when it cannot be opened, is not gzip data, is corrupt or truncated, or would
/// decompress to more than `limit` bytes (a guard against a small file that expands without end).
std::string read_gzip_file(const std::string& path, std::uintmax_t limit);

} // namespace tools

#endif // CGAL_EXT_TOOLS_GZIP_FILE_H
