// Cooperative interruption of long computations. The command line ends on
// SIGINT through its handler (lib/cleanup_registry.h); a host that must
// survive the signal (the Python module, where Ctrl-C is a KeyboardInterrupt
// and the interpreter goes on) installs an InterruptScope around a long call
// instead, and the long loops call ThrowIfInterrupted() between blocks of
// work: the host's poll is consulted at most every kInterruptPollInterval,
// and once it says stop, every thread of the call throws Interruption at its
// next check. The call unwinds (the library frees what it holds, as for
// std::bad_alloc) and the host turns Interruption into its own error; no
// partial result is ever returned.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>

namespace sn {

/// Thrown by ThrowIfInterrupted. Not a std::exception, so that no handler of
/// library errors takes it for one.
struct Interruption {};

inline constexpr std::chrono::milliseconds kInterruptPollInterval{50};

class InterruptScope {
 public:
  /// `poll` is called on the installing thread only (where a host can check
  /// its signals: Python handles them on its main thread) and returns true
  /// to stop the call.
  explicit InterruptScope(std::function<bool()> poll);
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

  /// Whether the call was stopped.
  [[nodiscard]] bool stopped() const { return stop_.load(std::memory_order_relaxed); }

  /// The scope of the calling thread, or nullptr.
  static InterruptScope* Current();

  /// Makes `scope` the current one of a worker thread for its lifetime, so
  /// that the threads a call starts (lib/parallel.h) stop with it.
  class Adopt {
   public:
    explicit Adopt(InterruptScope* scope);
    ~Adopt();
    Adopt(const Adopt&) = delete;
    Adopt& operator=(const Adopt&) = delete;

   private:
    InterruptScope* previous_;
  };

 private:
  friend bool InterruptRequested();
  bool Check();

  std::function<bool()> poll_;
  std::thread::id owner_;
  std::chrono::steady_clock::time_point next_poll_;
  std::atomic<bool> stop_{false};
  InterruptScope* previous_;
};

/// Whether the calling thread's scope was stopped (false without a scope: the
/// command line), for code that cannot throw (a Ceres iteration callback).
bool InterruptRequested();

/// Throws Interruption when InterruptRequested().
void ThrowIfInterrupted();

}  // namespace sn
