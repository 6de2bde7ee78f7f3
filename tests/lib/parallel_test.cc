// lib/parallel.h: an exception on any thread (std::bad_alloc under a memory
// limit) reaches the caller after all threads joined; it never terminates.
#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <stdexcept>

#include "lib/parallel.h"

namespace sn {
namespace {

TEST(ParallelFor, AnExceptionOnAWorkerThreadReachesTheCaller) {
  std::atomic<int> done{0};
  EXPECT_THROW(ParallelFor(64, 4,
                           [&](std::size_t i) {
                             if (i == 5) throw std::bad_alloc();
                             ++done;
                           }),
               std::bad_alloc);
  EXPECT_LT(done.load(), 64);  // the remaining items were not started
}

TEST(ParallelFor, RunsEveryItemWithoutErrors) {
  std::atomic<int> sum{0};
  ParallelFor(100, 3, [&](std::size_t i) { sum += static_cast<int>(i); });
  EXPECT_EQ(sum.load(), 4950);
}

TEST(ParallelRanges, AnExceptionOfAnyPartReachesTheCaller) {
  for (std::size_t failing = 0; failing < 3; ++failing) {
    EXPECT_THROW(ParallelRanges(300, 3,
                                [&](std::size_t part, std::size_t, std::size_t) {
                                  if (part == failing) throw std::runtime_error("part");
                                }),
                 std::runtime_error);
  }
}

}  // namespace
}  // namespace sn
