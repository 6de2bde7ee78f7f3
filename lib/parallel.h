// A minimal parallel-for over independent work items (channels), with at most
// `jobs` threads: items are taken from a shared counter, so uneven items
// balance; the caller's thread works too. And contiguous ranges of one long
// pass (blocks of a record) split over threads. An exception thrown by any item
// (std::bad_alloc when a memory limit is reached) stops the remaining items and
// is rethrown on the caller's thread after every thread has joined: a worker
// never ends the process through std::terminate. The threads stop with the
// caller's InterruptScope (lib/interrupt.h).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

#include "lib/interrupt.h"

namespace sn {

/// Hardware threads, at least 1.
inline int DefaultJobs() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

/// The first exception of a group of threads, kept for the caller.
class FirstException {
 public:
  template <typename Fn>
  void Run(Fn&& fn) noexcept {
    try {
      fn();
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
  [[nodiscard]] bool failed() const { return failed_.load(std::memory_order_relaxed); }
  void Rethrow() const {
    if (error_) std::rethrow_exception(error_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr error_;
  std::atomic<bool> failed_{false};
};

template <typename Fn>
void ParallelFor(std::size_t count, int jobs, Fn&& fn) {
  const std::size_t threads = std::min<std::size_t>(count, static_cast<std::size_t>(std::max(1, jobs)));
  if (threads <= 1) {
    for (std::size_t i = 0; i < count; ++i) fn(i);
    return;
  }
  std::atomic<std::size_t> next{0};
  FirstException error;
  InterruptScope* const scope = InterruptScope::Current();
  auto worker = [&] {
    const InterruptScope::Adopt adopt(scope);
    error.Run([&] {
      for (std::size_t i = next++; i < count && !error.failed(); i = next++) fn(i);
    });
  };
  {
    std::vector<std::jthread> pool;
    error.Run([&] { pool.reserve(threads - 1); });
    // A thread the system refuses (EAGAIN: the process's thread limit) is not
    // an error: the workers share the items, so fewer of them do all of it.
    for (std::size_t t = 1; t < threads && !error.failed(); ++t) {
      try {
        pool.emplace_back(worker);
      } catch (const std::system_error&) {
        break;
      }
    }
    worker();
  }  // joins
  error.Rethrow();
}

/// Splits [0, count) into `parts` contiguous ranges (at least 1, at most count)
/// and runs fn(part, first, last) for each on its own thread, the caller's
/// thread taking part 0. Range p is [count p / P, count (p + 1) / P): callers
/// that keep per-part results can combine them in part order.
template <typename Fn>
void ParallelRanges(std::size_t count, int parts, Fn&& fn) {
  const std::size_t p =
      std::clamp<std::size_t>(static_cast<std::size_t>(std::max(1, parts)), 1, std::max<std::size_t>(1, count));
  FirstException error;
  InterruptScope* const scope = InterruptScope::Current();
  {
    std::vector<std::jthread> pool;
    error.Run([&] {
      pool.reserve(p - 1);
      for (std::size_t t = 1; t < p; ++t)
        pool.emplace_back([&, t] {
          const InterruptScope::Adopt adopt(scope);
          error.Run([&] { fn(t, count * t / p, count * (t + 1) / p); });
        });
    });
    error.Run([&] { fn(std::size_t{0}, std::size_t{0}, count / p); });
  }  // joins
  error.Rethrow();
}

}  // namespace sn
