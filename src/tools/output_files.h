// SPDX-License-Identifier: GPL-3.0-or-later
// Output files written as one transaction: all of them, complete, or none.

#ifndef CGAL_EXT_TOOLS_OUTPUT_FILES_H
#define CGAL_EXT_TOOLS_OUTPUT_FILES_H

#include <functional>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

namespace tools {

/// Output files written as one transaction: each is written to a temporary name beside its
/// path by `stage()`, and `commit()` renames them all once every one is complete. Until then
/// nothing exists under the final names, and a failure (or an exception that destroys the
/// object) removes the temporary files: no partial output is ever left behind.
class Output_files
{
public:
  Output_files() = default;
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;
  ~Output_files();

  /// Writes `path`'s content through `write` into its temporary file; throws
  /// std::runtime_error with the reason when it cannot.
  void stage(const std::string& path, const std::function<void(std::ostream&)>& write);

  /// `path` is removed by `commit()` (a stale file that the new outputs replace).
  void remove_on_commit(const std::string& path) { m_stale.push_back(path); }

  /// Renames every staged file to its path, then removes the stale ones.
  void commit();

private:
  std::vector<std::pair<std::string, std::string>> m_staged; // path, temporary name
  std::vector<std::string> m_stale;
};

/// Writes one file through `write` atomically (see `Output_files`).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

} // namespace tools

#endif // CGAL_EXT_TOOLS_OUTPUT_FILES_H
