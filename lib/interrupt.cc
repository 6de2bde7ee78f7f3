#include "lib/interrupt.h"

#include <utility>

namespace sn {
namespace {

thread_local InterruptScope* t_current = nullptr;

}  // namespace

InterruptScope::InterruptScope(std::function<bool()> poll)
    : poll_(std::move(poll)),
      owner_(std::this_thread::get_id()),
      next_poll_(std::chrono::steady_clock::now() + kInterruptPollInterval),
      previous_(std::exchange(t_current, this)) {}

InterruptScope::~InterruptScope() { t_current = previous_; }

InterruptScope* InterruptScope::Current() { return t_current; }

InterruptScope::Adopt::Adopt(InterruptScope* scope) : previous_(std::exchange(t_current, scope)) {}

InterruptScope::Adopt::~Adopt() { t_current = previous_; }

bool InterruptScope::Check() {
  if (stop_.load(std::memory_order_relaxed)) return true;
  if (std::this_thread::get_id() != owner_ || !poll_) return false;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_poll_) return false;
  next_poll_ = now + kInterruptPollInterval;
  if (poll_()) stop_.store(true, std::memory_order_relaxed);
  return stopped();
}

bool InterruptRequested() {
  InterruptScope* scope = t_current;
  return scope != nullptr && scope->Check();
}

void ThrowIfInterrupted() {
  if (InterruptRequested()) throw Interruption{};
}

}  // namespace sn
