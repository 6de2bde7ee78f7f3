// Cooperative interruption (lib/interrupt.h): without a scope a check is a
// no-op (the command line); with one, the poll is consulted on the installing
// thread only, at most every kInterruptPollInterval, and once it says stop
// every thread of the call, those lib/parallel.h starts included, throws
// Interruption at its next check, which reaches the caller.
#include "lib/interrupt.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "lib/parallel.h"

namespace sn {
namespace {

using namespace std::chrono_literals;

TEST(Interrupt, WithoutAScopeNothingIsEverInterrupted) {
  EXPECT_EQ(InterruptScope::Current(), nullptr);
  EXPECT_FALSE(InterruptRequested());
  EXPECT_NO_THROW(ThrowIfInterrupted());
}

TEST(Interrupt, ThePollIsConsultedOnTheOwnerAtMostEveryInterval) {
  std::atomic<int> polls{0};
  const InterruptScope scope([&] {
    ++polls;
    return false;
  });
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < 5 * kInterruptPollInterval) ThrowIfInterrupted();
  // 5 intervals: 4 or 5 polls (fewer on a loaded machine), never one per check.
  EXPECT_GE(polls.load(), 2);
  EXPECT_LE(polls.load(), 5);
  // Another thread adopting the scope only reads the flag.
  const int before = polls.load();
  InterruptScope* const current = InterruptScope::Current();
  ASSERT_EQ(current, &scope);
  std::thread other([&] {
    const InterruptScope::Adopt adopt(current);
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::steady_clock::now() - t0 < 2 * kInterruptPollInterval) ThrowIfInterrupted();
  });
  other.join();
  EXPECT_EQ(polls.load(), before);
}

TEST(Interrupt, AStopReachesEveryWorkerAndTheCaller) {
  const InterruptScope scope([] { return true; });
  std::atomic<int> stopped_items{0};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THROW(ParallelFor(4, 4,
                           [&](std::size_t) {
                             try {
                               // Each item would run 60 s unless stopped.
                               while (std::chrono::steady_clock::now() - start < 60s) ThrowIfInterrupted();
                             } catch (const Interruption&) {
                               ++stopped_items;
                               throw;
                             }
                           }),
               Interruption);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 10s);
  EXPECT_GE(stopped_items.load(), 1);
  EXPECT_TRUE(scope.stopped());
  EXPECT_THROW(ParallelRanges(1000, 3, [](std::size_t, std::size_t, std::size_t) { ThrowIfInterrupted(); }),
               Interruption);
}

TEST(Interrupt, TheScopeEndsWithItsLifetime) {
  {
    const InterruptScope scope([] { return true; });
    EXPECT_EQ(InterruptScope::Current(), &scope);
  }
  EXPECT_EQ(InterruptScope::Current(), nullptr);
  EXPECT_NO_THROW(ThrowIfInterrupted());
}

}  // namespace
}  // namespace sn
