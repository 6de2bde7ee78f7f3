// A minimal parallel-for over independent work items (channels), with at most
// `jobs` threads: items are taken from a shared counter, so uneven items
// balance; the caller's thread works too. And contiguous ranges of one long
// pass (blocks of a record) split over threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace sn {

/// Hardware threads, at least 1.
inline int DefaultJobs() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

template <typename Fn>
void ParallelFor(std::size_t count, int jobs, Fn&& fn) {
  const std::size_t threads = std::min<std::size_t>(count, static_cast<std::size_t>(std::max(1, jobs)));
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t i = next++; i < count; i = next++) fn(i);
  };
  std::vector<std::jthread> pool;
  pool.reserve(threads - 1);
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
}

/// Splits [0, count) into `parts` contiguous ranges (at least 1, at most count)
/// and runs fn(part, first, last) for each on its own thread, the caller's
/// thread taking part 0. Range p is [count p / P, count (p + 1) / P): callers
/// that keep per-part results can combine them in part order.
template <typename Fn>
void ParallelRanges(std::size_t count, int parts, Fn&& fn) {
  const std::size_t p = std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, parts)), 1,
                                                std::max<std::size_t>(1, count));
  std::vector<std::jthread> pool;
  pool.reserve(p - 1);
  for (std::size_t t = 1; t < p; ++t) pool.emplace_back([&, t] { fn(t, count * t / p, count * (t + 1) / p); });
  fn(std::size_t{0}, std::size_t{0}, count / p);
}

}  // namespace sn
