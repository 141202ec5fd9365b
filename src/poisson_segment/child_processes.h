// SPDX-License-Identifier: GPL-3.0-or-later
// Jobs run each in a child process of its own, so that one that dies (an assertion, a stack
// overflow, the out-of-memory killer, any signal) or hangs takes nothing else with it.

#ifndef CGAL_EXT_POISSON_SEGMENT_CHILD_PROCESSES_H
#define CGAL_EXT_POISSON_SEGMENT_CHILD_PROCESSES_H

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace poisson_segment {

/// How a job run in a child process ended.
struct Child_outcome
{
  enum class End
  {
    FINISHED,   ///< the job returned: `message` is what it returned
    CRASHED,    ///< the child died of `signal`, or exited with `exit_status`, before it returned
    TIMED_OUT,  ///< killed after the time limit
    INTERRUPTED ///< killed because this process was asked to stop (SIGINT, SIGTERM)
  };
  End end = End::FINISHED;
  std::string message;
  int signal = 0;
  int exit_status = 0;
  double seconds = 0;        ///< wall-clock, from the fork to the end
  double peak_memory_mb = 0; ///< the child's peak resident memory
};

/// A signal's name, e.g. "SIGSEGV".
std::string signal_name(int signal);

/// Runs `job(i)` for each `i` of `order`, each in a child process forked from this one, at most
/// `jobs` at once; `finished(i, outcome)` runs in this process as each ends, in the order they
/// end. A child still running after `timeout_seconds` (0: no limit) is killed. SIGINT or SIGTERM
/// received meanwhile stops the run: the children in flight are killed (INTERRUPTED) and no more
/// start. Returns that signal, or 0 when every job ran. Call it with no other thread running.
int run_in_child_processes(const std::vector<std::size_t>& order, int jobs, double timeout_seconds,
                           const std::function<std::string(std::size_t)>& job,
                           const std::function<void(std::size_t, const Child_outcome&)>& finished);

} // namespace poisson_segment

#endif // CGAL_EXT_POISSON_SEGMENT_CHILD_PROCESSES_H
