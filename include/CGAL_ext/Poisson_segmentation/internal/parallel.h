// SPDX-License-Identifier: GPL-3.0-or-later
// Stages that split their work into independent ranges, one per thread (std::thread): each
// range's result is what one thread would compute, so labels do not depend on the count.

#ifndef CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PARALLEL_H
#define CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PARALLEL_H

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace CGAL_ext {
namespace internal {

/// The threads to use for `requested` (the `threads` named parameter): every core for 0.
inline unsigned thread_count(int requested)
{
  if(requested > 0) return static_cast<unsigned>(requested);
  return (std::max)(1u, std::thread::hardware_concurrency());
}

// At most `threads` ranges of [0, n), none shorter than `min_range`, at least one.
inline std::size_t range_count(std::size_t n, unsigned threads, std::size_t min_range)
{
  const std::size_t longest = n / (min_range > 0 ? min_range : 1);
  return (std::max)(std::size_t(1), (std::min)(static_cast<std::size_t>(threads), longest));
}

/// Calls `work(i)` for every i in [0, n) on at most `threads` threads (the calling thread
/// among them), each thread taking the next task as it finishes one, in the order of i: tasks of
/// unequal cost, listed costliest first, then keep every thread busy. Each task's result must
/// not depend on the thread that runs it. The first exception (by task) is rethrown here.
template <typename Work>
void for_each_task(std::size_t n, unsigned threads, const Work& work)
{
  const std::size_t workers = (std::min)(static_cast<std::size_t>((std::max)(1u, threads)), n);
  std::vector<std::exception_ptr> failure(n);
  std::atomic<std::size_t> next(0);
  auto run = [&]() {
    for(std::size_t i = next++; i < n; i = next++) {
      try {
        work(i);
      } catch(...) {
        failure[i] = std::current_exception();
      }
    }
  };
  std::vector<std::thread> helpers;
  if(workers > 1) helpers.reserve(workers - 1);
  for(std::size_t t = 1; t < workers; ++t) helpers.emplace_back(run);
  run();
  for(std::thread& t : helpers) t.join();
  for(const std::exception_ptr& e : failure)
    if(e) std::rethrow_exception(e);
}

/// Calls `work(begin, end, range)` on consecutive ranges of [0, n), at most `threads` of them
/// and none shorter than `min_range` (starting a thread costs tens of microseconds), one thread
/// per range, and returns when all are done. The first exception (by range) is rethrown here.
template <typename Work>
void for_each_range(std::size_t n, unsigned threads, std::size_t min_range, const Work& work)
{
  const std::size_t ranges = range_count(n, threads, min_range);
  for_each_task(ranges, static_cast<unsigned>(ranges),
                [&](std::size_t r) { work(n * r / ranges, n * (r + 1) / ranges, r); });
}

/// Results made range by range (`make(begin, end, out)` appends those of [begin, end) to out),
/// concatenated in the order of the ranges: the same sequence as one pass over [0, n).
template <typename T, typename Make>
std::vector<T> concatenate_ranges(std::size_t n, unsigned threads, std::size_t min_range, const Make& make)
{
  const std::size_t ranges = range_count(n, threads, min_range);
  std::vector<std::vector<T>> parts(ranges);
  for_each_range(n, static_cast<unsigned>(ranges), min_range,
                 [&](std::size_t begin, std::size_t end, std::size_t r) { make(begin, end, parts[r]); });
  if(ranges == 1) return std::move(parts[0]);
  std::size_t total = 0;
  for(const auto& p : parts) total += p.size();
  std::vector<T> all;
  all.reserve(total);
  for(auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

} // namespace internal
} // namespace CGAL_ext

#endif // CGAL_EXT_POISSON_SEGMENTATION_INTERNAL_PARALLEL_H
