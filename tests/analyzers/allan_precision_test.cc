// Accumulation accuracy of the O(n) Allan kernels (allan_kernels.h): the mean
// is removed (long double over double partial sums), the phase is a long
// double cumulative sum rounded once per point, the variance sums add double
// SIMD partial sums of 4096 terms into long double.
//
// The test record has 10^7 samples of unit white noise on a bias of 10^6: the
// phase of the *raw* record would reach n * bias = 10^13, which is what a 10^9
// sample record with a bias of 10^4 noise sigmas (a MEMS gyro's turn-on bias
// against its per-sample noise) produces. The reference is a brute-force
// long double evaluation of the definition (sliding sums of y - y_0, exact
// differences of doubles), independent of the kernels.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/allan_kernels.h"

namespace sn {
namespace {

constexpr std::size_t kN = 10'000'000;
constexpr double kBias = 1.0e6;

std::vector<double> BiasedWhite() {
  std::mt19937_64 rng(20261214);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> y(kN);
  for (double& v : y) v = kBias + normal(rng);
  return y;
}

// OAVAR(m) = 1/(2M) sum_k (mean(y[k+m..k+2m-1]) - mean(y[k..k+m-1]))^2,
// M = n - 2m + 1, sliding sums in long double on y - y_0 (exact: both ~1e6).
long double BruteForceOverlappingAllanVariance(const std::vector<double>& y, long long m) {
  const long long n = static_cast<long long>(y.size());
  const long double y0 = y[0];
  auto v = [&](long long i) { return static_cast<long double>(y[i]) - y0; };
  long double s1 = 0.0L;
  long double s2 = 0.0L;
  for (long long i = 0; i < m; ++i) {
    s1 += v(i);
    s2 += v(i + m);
  }
  const long long big_m = n - 2 * m + 1;
  long double total = 0.0L;
  for (long long k = 0; k < big_m; ++k) {
    const long double d = (s2 - s1) / m;
    total += d * d;
    if (k + 1 < big_m) {
      s1 += v(k + m) - v(k);
      s2 += v(k + 2 * m) - v(k + m);
    }
  }
  return total / (2.0L * big_m);
}

// MVAR(m) = sum_j (sum_{i=j}^{j+m-1} (X[i+2m] - 2X[i+m] + X[i]))^2 / (2 m^4 (N - 3m + 1)),
// X the long double phase of y - y_0 (exact differences), sliding sums in long double.
long double BruteForceModifiedAllanVariance(const std::vector<double>& y, long long m) {
  std::vector<long double> x(y.size() + 1, 0.0L);
  const long double y0 = y[0];
  for (std::size_t i = 0; i < y.size(); ++i) x[i + 1] = x[i] + (static_cast<long double>(y[i]) - y0);
  const long long n_pts = static_cast<long long>(x.size());
  auto d = [&](long long i) { return x[i + 2 * m] - 2.0L * x[i + m] + x[i]; };
  const long long count = n_pts - 3 * m + 1;
  long double inner = 0.0L;
  for (long long i = 0; i < m; ++i) inner += d(i);
  long double total = 0.0L;
  for (long long j = 0; j < count; ++j) {
    total += inner * inner;
    if (j + 1 < count) inner += d(j + m) - d(j);
  }
  const long double mm = static_cast<long double>(m);
  return total / (2.0L * mm * mm * mm * mm * count);
}

// What a plain double implementation does: phase = running double sum of the raw
// rate (no mean removal), then the textbook second-difference sum in double.
double NaiveOverlappingAllanVariance(const std::vector<double>& y, long long m) {
  std::vector<double> x(y.size() + 1, 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) x[i + 1] = x[i] + y[i];
  const long long count = static_cast<long long>(x.size()) - 2 * m;
  double total = 0.0;
  for (long long i = 0; i < count; ++i) {
    const double d = x[i + 2 * m] - 2.0 * x[i + m] + x[i];
    total += d * d;
  }
  return total / (2.0 * m * m * count);
}

TEST(AllanAccumulation, StaysExactWithALargeBiasOverManySamples) {
  const std::vector<double> y = BiasedWhite();
  // The mean: long double sum of the doubles as reference.
  long double mean_ref = 0.0L;
  for (double v : y) mean_ref += v;
  mean_ref /= kN;
  // Double partial sums of 16384 terms: rounding grows like sqrt(16384) eps = 128 eps.
  EXPECT_NEAR(AccurateMean(y) / static_cast<double>(mean_ref), 1.0, 128 * 2.3e-16);

  AllanOptions options;
  options.averaging_factors = {1, 10, 1000, 100000, 2000000};
  options.compute_intervals = false;
  auto curve = ComputeAllanCurve(y, 1.0, options);
  ASSERT_TRUE(curve.has_value());
  ASSERT_EQ(curve->size(), options.averaging_factors.size());
  double worst_ours = 0.0;
  double worst_naive = 0.0;
  for (std::size_t k = 0; k < curve->size(); ++k) {
    const long long m = curve->m[k];
    const double ref = static_cast<double>(BruteForceOverlappingAllanVariance(y, m));
    const double ours = curve->deviation[k] * curve->deviation[k];
    const double err = std::abs(ours / ref - 1.0);
    worst_ours = std::max(worst_ours, err);
    if (m <= 1000) worst_naive = std::max(worst_naive, std::abs(NaiveOverlappingAllanVariance(y, m) / ref - 1.0));
    // Bound: the rounding of x (|x| <= ~4 sqrt(n) = 1.3e4 after mean removal)
    // is 1.3e4 * 1.1e-16 = 1.4e-12 per point against second differences of
    // ~sqrt(2m) >= 1.4: < 1e-12 relative per term; 1e-10 leaves a margin of 100.
    EXPECT_LT(err, 1e-10) << "m = " << m;
  }
  std::printf(
      "[ accuracy ] OAVAR relative error vs long-double brute force, n = 1e7, bias 1e6 sigma:"
      " ours %.2e, plain double cumsum without mean removal %.2e\n",
      worst_ours, worst_naive);
  ::testing::Test::RecordProperty("ours_relative_error", std::to_string(worst_ours));
  ::testing::Test::RecordProperty("naive_relative_error", std::to_string(worst_naive));
  // The naive phase reaches 1e13 (ulp 2e-3): errors of 1e-6 .. 1e-3, which is why
  // the mean removal and the long double sum are there.
  EXPECT_GT(worst_naive, 1e-6);
}

TEST(AllanAccumulation, ModifiedAllanRunningSumsStayExact) {
  // MDEV slides its inner sums in double (one rounding per step, error
  // ~eps sqrt(steps) relative: 3e-13 here, 3e-12 at 10^9 steps); checked against
  // long double throughout.
  const std::vector<double> y = BiasedWhite();
  AllanOptions options;
  options.statistic = AllanStatistic::kModified;
  options.averaging_factors = {1, 10, 1000, 100000};
  options.compute_intervals = false;
  auto curve = ComputeAllanCurve(y, 1.0, options);
  ASSERT_TRUE(curve.has_value());
  ASSERT_EQ(curve->size(), 4u);
  double worst = 0.0;
  for (std::size_t k = 0; k < curve->size(); ++k) {
    const double ref = static_cast<double>(BruteForceModifiedAllanVariance(y, curve->m[k]));
    const double ratio = curve->deviation[k] * curve->deviation[k] / ref;
    worst = std::max(worst, std::abs(ratio - 1.0));
    EXPECT_NEAR(ratio, 1.0, 1e-10) << "m = " << curve->m[k];
  }
  std::printf("[ accuracy ] MVAR relative error vs long double, n = 1e7, bias 1e6 sigma: %.2e\n", worst);
}

}  // namespace
}  // namespace sn

namespace sn {
namespace {

TEST(AllanKernels, FactorGroupsAgreeWithSingleFactorWalks) {
  // OADEV walks the record once, four factors at a time (shared loads), with the
  // factors' different term counts handled at the tail; each factor alone must
  // give the same sum up to rounding (1e-14).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> y(100003);
  for (double& v : y) v = normal(rng);
  std::vector<double> x(y.size() + 1);
  BuildPhaseFromRate(y, x);
  const std::vector<long long> ms = {21, 1, 3, 2, 5, 8, 13, 4000, 20000};  // unsorted on purpose
  std::vector<double> together(ms.size());
  AllanVariances(AllanStatistic::kOverlapping, x, ms, together);
  for (std::size_t k = 0; k < ms.size(); ++k) {
    const long long one[1] = {ms[k]};
    double alone[1];
    AllanVariances(AllanStatistic::kOverlapping, x, one, alone);
    EXPECT_NEAR(together[k] / alone[0], 1.0, 1e-14) << "m = " << ms[k];
  }
}

TEST(AllanKernels, ModifiedBlocksAgreeWithTheDefinitionAtEveryBoundary) {
  // MDEV runs in blocks of 16384 inner sums; records whose number of sums is
  // just below, at and just above a multiple of the block must all match the
  // long double evaluation of the definition (1e-12: the sums of ~4e4 squares).
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  const long long m = 5;
  for (long long sums : {32767LL, 32768LL, 32769LL, 16384LL, 100LL}) {
    std::vector<double> y(static_cast<std::size_t>(sums + 3 * m - 2));  // N - 3m + 1 = sums
    for (double& v : y) v = normal(rng);
    AllanOptions options;
    options.statistic = AllanStatistic::kModified;
    options.averaging_factors = {m};
    options.compute_intervals = false;
    auto curve = ComputeAllanCurve(y, 1.0, options);
    ASSERT_TRUE(curve.has_value());
    ASSERT_EQ(curve->term_count[0], sums);
    const double ref = static_cast<double>(BruteForceModifiedAllanVariance(y, m));
    EXPECT_NEAR(curve->deviation[0] * curve->deviation[0] / ref, 1.0, 1e-12) << sums;
  }
}

}  // namespace
}  // namespace sn

namespace sn {
namespace {

TEST(AllanThreads, TheWalkSplitOverThreadsGivesTheSameBits) {
  // Block sums are kept apart and added in block order: 1, 2 and 3 threads agree
  // exactly, for OADEV (groups of four factors) and OHDEV (single walks).
  std::mt19937_64 rng(11);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> y(300000);
  for (double& v : y) v = 5.0 + normal(rng);
  for (AllanStatistic statistic : {AllanStatistic::kOverlapping, AllanStatistic::kOverlappingHadamard}) {
    AllanOptions options;
    options.statistic = statistic;
    options.grid = TauGridKind::kPerDecade;
    auto one = ComputeAllanCurve(y, 100.0, options);
    ASSERT_TRUE(one.has_value());
    for (int threads : {2, 3}) {
      options.threads = threads;
      auto many = ComputeAllanCurve(y, 100.0, options);
      ASSERT_TRUE(many.has_value());
      ASSERT_EQ(many->size(), one->size());
      for (std::size_t j = 0; j < one->size(); ++j) EXPECT_EQ(many->deviation[j], one->deviation[j]) << j;
    }
  }
  AllanOptions bad;
  bad.threads = 0;
  EXPECT_EQ(ComputeAllanCurve(y, 100.0, bad).error().code, ErrorCode::kUsage);
}

TEST(AllanInPlace, PhaseOverTheSamplesGivesTheSameCurve) {
  // The samples in the workspace itself: the phase is built over them (one
  // buffer of n + 1 instead of two); the curve must be the out-of-place one
  // bit for bit (same arithmetic, same order).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal(0.0, 1.0);
  const std::size_t n = 100000;
  std::vector<double> y(n);
  double rw = 0.0;
  for (double& v : y) v = 3.0 + normal(rng) + (rw += 0.01 * normal(rng));
  AllanOptions options;
  auto reference = ComputeAllanCurve(y, 10.0, options);
  ASSERT_TRUE(reference.has_value());

  SampleBuffer buffer;
  buffer.Resize(n + 1);
  buffer.Resize(n);
  std::copy(y.begin(), y.end(), buffer.data());
  auto in_place = ComputeAllanCurve(buffer.span(), 10.0, options, nullptr, &buffer);
  ASSERT_TRUE(in_place.has_value()) << in_place.error().message;
  ASSERT_EQ(in_place->size(), reference->size());
  for (std::size_t j = 0; j < reference->size(); ++j) {
    EXPECT_EQ(in_place->deviation[j], reference->deviation[j]) << j;
    EXPECT_EQ(in_place->edf[j], reference->edf[j]) << j;
  }
  EXPECT_EQ(buffer[0], 0.0);  // the samples were replaced by the phase

  // Capacity exactly n (n doubles fill whole 4 KiB pages): refused, samples untouched.
  const std::size_t whole_pages = 102400;
  std::vector<double> z(y.begin(), y.begin() + 50000);
  z.resize(whole_pages, 1.0);
  SampleBuffer tight;
  tight.Resize(whole_pages);
  ASSERT_EQ(tight.capacity(), whole_pages);
  std::copy(z.begin(), z.end(), tight.data());
  auto refused = ComputeAllanCurve(tight.span(), 10.0, options, nullptr, &tight);
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error().code, ErrorCode::kUsage);
  EXPECT_EQ(tight[0], z[0]);
}

}  // namespace
}  // namespace sn
