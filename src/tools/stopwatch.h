// SPDX-License-Identifier: GPL-3.0-or-later
// Wall-clock time of what the tools do, as a user waits for it.

#ifndef CGAL_EXT_TOOLS_STOPWATCH_H
#define CGAL_EXT_TOOLS_STOPWATCH_H

#include <chrono>

namespace tools {

class Stopwatch
{
public:
  Stopwatch() : m_start(std::chrono::steady_clock::now()) {}
  /// Seconds since construction or the last `restart()`.
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count(); }
  void restart() { m_start = std::chrono::steady_clock::now(); }

private:
  std::chrono::steady_clock::time_point m_start;
};

} // namespace tools

#endif // CGAL_EXT_TOOLS_STOPWATCH_H
