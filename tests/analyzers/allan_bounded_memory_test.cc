// The overlapping Allan deviation without a phase buffer
// (AllanOptions::bounded_memory, analyzers/blocked_phase.h) against the
// buffered computation: the same curve to rounding (1e-12 relative; the two
// differ only in how the phase values are summed), the same noise types and
// EDF, on every tau grid, with threads, and the phase values themselves
// against a long-double cumulative sum.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/allan_kernels.h"
#include "analyzers/blocked_phase.h"

namespace sn {
namespace {

std::vector<double> Record(std::size_t n, unsigned seed) {
  // White noise, a random walk and a large offset: every identification path
  // (white FM at short tau, random walk at long tau) and the mean removal.
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> y(n);
  double walk = 0.0;
  for (double& v : y) {
    walk += 0.01 * g(rng);
    v = 1e4 + g(rng) + walk;
  }
  return y;
}

void ExpectSameCurve(const std::vector<double>& y, AllanOptions options) {
  const auto buffered = ComputeAllanCurve(y, 100.0, options);
  options.bounded_memory = true;
  const auto bounded = ComputeAllanCurve(y, 100.0, options);
  ASSERT_TRUE(buffered.has_value()) << buffered.error().message;
  ASSERT_TRUE(bounded.has_value()) << bounded.error().message;
  ASSERT_EQ(bounded->m, buffered->m);
  for (std::size_t k = 0; k < buffered->size(); ++k) {
    EXPECT_NEAR(bounded->deviation[k] / buffered->deviation[k], 1.0, 1e-12) << "m = " << buffered->m[k];
    EXPECT_EQ(bounded->alpha[k], buffered->alpha[k]) << "m = " << buffered->m[k];
    EXPECT_NEAR(bounded->edf[k] / buffered->edf[k], 1.0, 1e-12) << "m = " << buffered->m[k];
    EXPECT_EQ(bounded->term_count[k], buffered->term_count[k]);
  }
}

TEST(AllanBoundedMemory, OctaveGridEqualsTheBufferedCurve) {
  for (std::size_t n : {1000u, 65536u, 100003u, 2000000u}) ExpectSameCurve(Record(n, 1), AllanOptions{});
}

TEST(AllanBoundedMemory, DecadeAllAndExplicitFactorsEqualTheBufferedCurve) {
  const std::vector<double> y = Record(300001, 2);
  AllanOptions decade;
  decade.grid = TauGridKind::kDecade;
  ExpectSameCurve(y, decade);
  AllanOptions per_decade;
  per_decade.grid = TauGridKind::kPerDecade;
  per_decade.taus_per_decade = 10;
  ExpectSameCurve(y, per_decade);
  AllanOptions explicit_factors;
  explicit_factors.averaging_factors = {1, 3, 7, 1000, 8191, 8192, 8193, 16385, 50000, 75000};
  ExpectSameCurve(y, explicit_factors);
  AllanOptions all;
  all.grid = TauGridKind::kAll;
  ExpectSameCurve(Record(3000, 3), all);
}

TEST(AllanBoundedMemory, PhaseNoiseTakesTheModifiedRatioPath) {
  // Rate samples that are differences of white noise (white PM): the last
  // taus, with fewer than 30 averages, are told apart by R(n) = MVAR/OAVAR,
  // which the bounded computation answers from windows too.
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> w(4097), y(4096);
  for (double& v : w) v = g(rng);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = w[i + 1] - w[i];
  AllanOptions o;
  ExpectSameCurve(y, o);
  const auto curve = ComputeAllanCurve(y, 100.0, o);
  ASSERT_TRUE(curve.has_value());
  EXPECT_EQ(curve->alpha.back(), 2);  // white PM where B1 and R(n) decide
}

TEST(AllanBoundedMemory, ModifiedVarianceAtOneFactorEqualsTheBufferedOne) {
  const std::vector<double> y = Record(100000, 8);
  const BlockedPhase phase(y);
  std::vector<double> x(static_cast<std::size_t>(phase.points()));
  phase.Values(0, x);
  for (long long m : {1LL, 7LL, 1000LL, 16385LL, 33333LL}) {
    const long long ms[1] = {m};
    double buffered[1];
    AllanVariances(AllanStatistic::kModified, x, ms, buffered);
    // Both round x (|x| reaches ~3e5 on this random walk: 3e-11 of a unit second
    // difference) and sum differently; R(n) only decides a noise type, and 1e-9
    // is 1e6 times finer than any of its boundaries.
    EXPECT_NEAR(ModifiedAllanVariance(phase, m) / buffered[0], 1.0, 1e-9) << m;
  }
  EXPECT_TRUE(std::isnan(ModifiedAllanVariance(phase, 40000)));  // 3m > N: no term
}

TEST(AllanBoundedMemory, ThreadsGiveTheSameBits) {
  const std::vector<double> y = Record(1000000, 4);
  AllanOptions one;
  one.bounded_memory = true;
  AllanOptions two = one;
  two.threads = 2;
  const auto a = ComputeAllanCurve(y, 100.0, one);
  const auto b = ComputeAllanCurve(y, 100.0, two);
  ASSERT_TRUE(a.has_value() && b.has_value());
  for (std::size_t k = 0; k < a->size(); ++k) EXPECT_EQ(a->deviation[k], b->deviation[k]) << k;
}

TEST(AllanBoundedMemory, PhaseValuesEqualALongDoubleCumulativeSum) {
  const std::vector<double> y = Record(20000, 5);
  const BlockedPhase phase(y);
  long double acc = 0.0L;
  std::vector<long double> exact(y.size() + 1, 0.0L);
  for (std::size_t i = 0; i < y.size(); ++i) exact[i + 1] = acc += static_cast<long double>(y[i]) - phase.mean();
  // Windows at every alignment to the checkpoints, including the last point x[n].
  for (long long first : {0LL, 1LL, 63LL, 64LL, 65LL, 12345LL, 19900LL}) {
    std::vector<double> x(static_cast<std::size_t>(phase.points() - first));
    phase.Values(first, x);
    for (std::size_t j = 0; j < x.size(); ++j) {
      // The local double sums of up to 20000 terms of |y - mean| ~ 1: a few
      // eps * sqrt(20000) * 20000^0.5 in absolute terms, i.e. < 1e-10 here.
      ASSERT_NEAR(x[j], static_cast<double>(exact[first + j]), 1e-10) << first << " " << j;
    }
  }
  const std::vector<double> sums = phase.Sums(100, 199);
  for (std::size_t k = 0; k < sums.size(); ++k)
    EXPECT_NEAR(sums[k], static_cast<double>(exact[(k + 1) * 100] - exact[k * 100]), 1e-11) << k;
}

TEST(AllanBoundedMemory, OtherStatisticsAndPhaseInputAreUsageErrors) {
  const std::vector<double> y = Record(1000, 6);
  AllanOptions o;
  o.bounded_memory = true;
  o.statistic = AllanStatistic::kModified;
  EXPECT_EQ(ComputeAllanCurve(y, 100.0, o).error().code, ErrorCode::kUsage);
  o.statistic = AllanStatistic::kOverlapping;
  o.phase_input = true;
  EXPECT_EQ(ComputeAllanCurve(y, 100.0, o).error().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace sn
