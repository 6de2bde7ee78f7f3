// The streamed analysers (docs/streaming.md) against the in-memory ones and
// against theory:
//  * OverlappingAllanStream at exact factors, and with stride 1 everywhere,
//    equals ComputeAllanCurve (deviation, EDF, alpha, bounds) within 1e-12,
//    whatever the block size;
//  * at a stride d > 1 the estimator is unbiased and its spread is the one
//    Greenhall-Riley's EDF with the stride factor S = m/d predicts (Monte Carlo
//    of white and random-walk rate noise, where AVAR is known in closed form),
//    and the 68.3 % intervals cover the true AVAR as often as they claim;
//  * WelchStream equals ComputeWelchPsd, WarmupDriftStream TestWarmupDrift,
//    LaggedSumsStream the in-memory NIS and whiteness.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/edf.h"
#include "analyzers/sample_screening.h"
#include "analyzers/streaming_allan.h"
#include "analyzers/tau_grid.h"
#include "analyzers/welch_psd.h"
#include "lib/chi_square.h"
#include "lib/kalman/consistency.h"

namespace sn {
namespace {

std::vector<double> Record(std::size_t n, unsigned seed, double offset = 9.81) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> y(n);
  double walk = 0.0;
  for (double& v : y) {
    walk += 0.01 * g(rng);
    v = offset + g(rng) + walk;
  }
  return y;
}

OverlappingAllanStream Stream(const std::vector<double>& y, std::vector<long long> m, long long exact_limit,
                              long long stride, std::size_t piece, long long block = 3000) {
  OverlappingAllanStream s(static_cast<long long>(y.size()), std::move(m), exact_limit, stride, block);
  for (std::size_t at = 0; at < y.size(); at += piece)
    s.Add(std::span<const double>(y).subspan(at, std::min(piece, y.size() - at)));
  return s;
}

std::vector<long long> Octaves(long long n) {
  auto grid = MakeTauGrid(TauGridKind::kOctave, 10, AllanStatistic::kOverlapping, n);
  return grid->m;
}

void ExpectCurvesEqual(const AllanCurve& a, const AllanCurve& b, double tol) {
  ASSERT_EQ(a.m, b.m);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a.deviation[k], b.deviation[k], tol * a.deviation[k]) << "m = " << a.m[k];
    EXPECT_NEAR(a.edf[k], b.edf[k], tol * a.edf[k]) << "m = " << a.m[k];
    EXPECT_NEAR(a.deviation_low[k], b.deviation_low[k], tol * a.deviation[k]) << "m = " << a.m[k];
    EXPECT_NEAR(a.deviation_high[k], b.deviation_high[k], tol * a.deviation[k]) << "m = " << a.m[k];
    EXPECT_EQ(a.alpha[k], b.alpha[k]) << "m = " << a.m[k];
    EXPECT_EQ(a.term_count[k], b.term_count[k]) << "m = " << a.m[k];
  }
}

TEST(StreamingAllan, ExactFactorsEqualTheInMemoryCurve) {
  const std::vector<double> y = Record(200003, 7);
  const auto memory = ComputeAllanCurve(y, 100.0, AllanOptions{});
  ASSERT_TRUE(memory.has_value());
  const std::vector<long long> m = Octaves(static_cast<long long>(y.size()));
  for (std::size_t piece : {1000u, 4096u, 77777u, 300000u}) {
    const auto stream = Stream(y, m, m.back(), 1, piece);
    const auto curve = AllanCurveFromStream(stream, 100.0, AllanOptions{});
    ASSERT_TRUE(curve.has_value()) << curve.error().message;
    ExpectCurvesEqual(*memory, *curve, 1e-12);
  }
}

TEST(StreamingAllan, StrideOneAboveTheLimitIsTheFullEstimator) {
  // Every factor above 64 goes through the strided phase, with stride 1: the
  // same estimator, so the same curve (and the identification sums and R(n)
  // taken from the strided phase are the exact ones).
  const std::vector<double> y = Record(100000, 8);
  const auto memory = ComputeAllanCurve(y, 100.0, AllanOptions{});
  ASSERT_TRUE(memory.has_value());
  const auto stream = Stream(y, Octaves(static_cast<long long>(y.size())), 64, 1, 5000);
  const auto curve = AllanCurveFromStream(stream, 100.0, AllanOptions{});
  ASSERT_TRUE(curve.has_value()) << curve.error().message;
  ExpectCurvesEqual(*memory, *curve, 1e-12);
}

TEST(StreamingAllan, RefusesACurveBeforeEverySampleArrived) {
  const std::vector<double> y = Record(10000, 9);
  OverlappingAllanStream s(20000, Octaves(20000), 1024, 1, 4096);
  s.Add(y);
  const auto curve = AllanCurveFromStream(s, 100.0, AllanOptions{});
  ASSERT_FALSE(curve.has_value());
  EXPECT_EQ(curve.error().code, ErrorCode::kInput);
}

TEST(StridedEdf, StrideOneAndStrideMAreTheOverlappingAndNonOverlappingEdf) {
  for (int alpha : {2, 0, -1, -2})
    for (long long m : {1LL, 8LL, 64LL, 1024LL}) {
      const long long n = 100000;
      EXPECT_DOUBLE_EQ(*GreenhallEdfWithStride(alpha, 2, m, n, 1, false), *GreenhallEdf(alpha, 2, m, n, true, false));
      EXPECT_DOUBLE_EQ(*GreenhallEdfWithStride(alpha, 2, m, n, m, false), *GreenhallEdf(alpha, 2, m, n, false, false));
    }
  EXPECT_FALSE(GreenhallEdfWithStride(0, 2, 96, 10000, 64, false).has_value());  // 64 does not divide 96
}

// Monte Carlo of the strided estimator: R records of n samples, factor m,
// stride d. The estimates' relative variance is 2/EDF for a chi-square
// estimate; its sampling error with R records is about sqrt(2/R) (plus the
// chi-square's own kurtosis, 12/EDF per record), so 4.5 of those bound it.
struct StridedStudy {
  double edf_theory = 0.0;
  double edf_full = 0.0;  ///< the full overlapping estimator's
  double edf_empirical = 0.0;
  double mean_ratio = 0.0;        ///< mean estimate / true AVAR
  double mean_ratio_sigma = 0.0;  ///< its standard error
  double coverage = 0.0;          ///< of the 68.3 % interval
};

StridedStudy RunStudy(int alpha, long long n, long long m, long long d, int records) {
  std::mt19937_64 rng(12345 + static_cast<unsigned>(alpha + 10) * 977);
  std::normal_distribution<double> g(0.0, 1.0);
  const double truth = alpha == 0 ? 1.0 / static_cast<double>(m) : (2.0 * m * m + 1.0) / (6.0 * static_cast<double>(m));
  StridedStudy out;
  out.edf_theory = *GreenhallEdfWithStride(alpha, 2, m, n + 1, d, false);
  out.edf_full = *GreenhallEdf(alpha, 2, m, n + 1, true, false);
  const auto interval = ChiSquareDeviationInterval(1.0, out.edf_theory, 0.683);
  std::vector<double> estimates;
  int covered = 0;
  std::vector<double> y(static_cast<std::size_t>(n));
  for (int r = 0; r < records; ++r) {
    double walk = 0.0;
    for (double& v : y) {
      if (alpha == 0) {
        v = g(rng);
      } else {
        walk += g(rng);
        v = walk;
      }
    }
    OverlappingAllanStream s(n, {m}, 0, d, 4096);
    s.Add(y);
    const double avar = s.Variances()[0];
    estimates.push_back(avar / truth);
    // [low, high] of the deviation for a unit estimate, scaled: the interval
    // of sqrt(avar) holds sqrt(truth) with the stated probability.
    const double dev = std::sqrt(avar);
    covered += (dev * interval->low <= std::sqrt(truth) && std::sqrt(truth) <= dev * interval->high) ? 1 : 0;
  }
  double mean = 0.0;
  for (double e : estimates) mean += e;
  mean /= records;
  double var = 0.0;
  for (double e : estimates) var += (e - mean) * (e - mean);
  var /= records - 1;
  out.mean_ratio = mean;
  out.mean_ratio_sigma = std::sqrt(var / records);
  out.edf_empirical = 2.0 * mean * mean / var;
  out.coverage = static_cast<double>(covered) / records;
  return out;
}

void CheckStudy(const StridedStudy& s, int records) {
  std::printf(
      "strided OADEV: EDF theory %.2f, Monte Carlo %.2f, full overlapping %.2f; mean/truth %.4f; "
      "68.3 %% coverage %.3f\n",
      s.edf_theory, s.edf_empirical, s.edf_full, s.mean_ratio, s.coverage);
  // Unbiased.
  EXPECT_NEAR(s.mean_ratio, 1.0, 4.5 * s.mean_ratio_sigma);
  // The spread Greenhall-Riley's stride factor predicts.
  const double rel_se = std::sqrt((2.0 + 12.0 / s.edf_theory) / records);
  EXPECT_NEAR(s.edf_empirical / s.edf_theory, 1.0, 4.5 * rel_se)
      << "EDF theory " << s.edf_theory << ", empirical " << s.edf_empirical << ", full estimator " << s.edf_full;
  // Calibrated intervals.
  EXPECT_NEAR(s.coverage, 0.683, 4.5 * std::sqrt(0.683 * 0.317 / records));
}

TEST(StridedEdf, MonteCarloWhiteRateNoise) {
  const int records = 3000;
  // S = m/d = 2: the stride costs EDF, which the strided formula must follow.
  const StridedStudy s = RunStudy(0, 8192, 128, 64, records);
  EXPECT_LT(s.edf_theory, 0.93 * s.edf_full);  // the study tells the two apart
  CheckStudy(s, records);
}

TEST(StridedEdf, MonteCarloRandomWalkRateNoise) {
  const int records = 3000;
  const StridedStudy s = RunStudy(-2, 8192, 256, 64, records);
  CheckStudy(s, records);
}

TEST(WelchStream, EqualsTheInMemoryPsdAcrossBlocks) {
  const std::vector<double> y = Record(300001, 10);
  WelchOptions options;
  const auto memory = ComputeWelchPsd(y, 200.0, options);
  ASSERT_TRUE(memory.has_value());
  for (std::size_t piece : {999u, 65536u, 400000u}) {
    auto stream = WelchStream::Create(static_cast<long long>(y.size()), 200.0, options);
    ASSERT_TRUE(stream.has_value()) << stream.error().message;
    for (std::size_t at = 0; at < y.size(); at += piece)
      stream->Add(std::span<const double>(y).subspan(at, std::min(piece, y.size() - at)));
    const auto psd = stream->Finish();
    ASSERT_TRUE(psd.has_value()) << psd.error().message;
    ASSERT_EQ(psd->segments_averaged, memory->segments_averaged);
    ASSERT_EQ(psd->density.size(), memory->density.size());
    for (std::size_t k = 0; k < psd->density.size(); ++k)
      EXPECT_NEAR(psd->density[k], memory->density[k], 1e-12 * memory->density[k]) << k;
    ASSERT_EQ(psd->binned_edf, memory->binned_edf);
  }
}

TEST(WelchStream, RefusesWhatTheInMemoryPsdRefuses) {
  WelchOptions options;
  options.segment_samples = 1000;
  const auto stream = WelchStream::Create(500, 100.0, options);
  ASSERT_FALSE(stream.has_value());
  EXPECT_EQ(stream.error().code, ErrorCode::kInput);
}

TEST(WarmupDriftStream, EqualsTheInMemoryTest) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> y(400000);
  for (double& v : y) v = 9.81 + g(rng);
  for (std::size_t i = 0; i < 40000; ++i) y[i] += 0.5 * (1.0 - static_cast<double>(i) / 40000.0);  // warm-up
  const WarmupDrift memory = TestWarmupDrift(y, 100.0);
  WarmupDriftStream stream(static_cast<long long>(y.size()), 100.0);
  for (std::size_t at = 0; at < y.size(); at += 12345)
    stream.Add(std::span<const double>(y).subspan(at, std::min<std::size_t>(12345, y.size() - at)));
  const WarmupDrift streamed = stream.Finish();
  EXPECT_TRUE(memory.significant);
  EXPECT_EQ(streamed.significant, memory.significant);
  EXPECT_DOUBLE_EQ(streamed.change, memory.change);
  EXPECT_DOUBLE_EQ(streamed.change_sigma, memory.change_sigma);
}

TEST(LaggedSumsStream, GivesTheInMemoryNisAndWhiteness) {
  std::mt19937_64 rng(12);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> nu(250000);
  double prev = 0.0;
  for (double& v : nu) {
    v = g(rng) + 0.05 * prev;
    prev = v;
  }
  const WhitenessOptions options;
  LaggedSumsStream stream(VerdictLags(options));
  for (std::size_t at = 0; at < nu.size(); at += 777)
    stream.Add(std::span<const double>(nu).subspan(at, std::min<std::size_t>(777, nu.size() - at)));
  const LaggedSums sums = stream.Finish();
  const auto nis_memory = ComputeNis(nu);
  const auto nis = NisFromSums(sums);
  ASSERT_TRUE(nis.has_value());
  EXPECT_NEAR(nis->mean, nis_memory->mean, 1e-12 * nis_memory->mean);
  const auto white_memory = ComputeWhiteness(nu, options);
  const auto white = WhitenessFromSums(sums, options);
  ASSERT_TRUE(white.has_value()) << white.error().message;
  for (std::size_t k = 0; k < white->autocorrelation.size(); ++k)
    EXPECT_NEAR(white->autocorrelation[k], white_memory->autocorrelation[k], 1e-12) << white->lags[k];
  EXPECT_NEAR(white->ljung_box, white_memory->ljung_box, 1e-9 * white_memory->ljung_box);
  EXPECT_GT(white->autocorrelation[0], 0.04);  // the correlation is seen
}

TEST(OutlierRule, InTwoStepsEqualsTheScan) {
  std::vector<double> y = Record(50000, 13);
  for (std::size_t i = 100; i < 50000; i += 997) y[i] += 40.0;
  const OutlierScan scan = ScanOutliers(y);
  const OutlierScan rule = OutlierRule(y, 0.0, static_cast<long long>(y.size()));
  OutlierScan total = rule;
  for (std::size_t at = 0; at < y.size(); at += 8192)
    MergeOutlierScan(
        total, ApplyOutlierRule(std::span<const double>(y).subspan(at, std::min<std::size_t>(8192, y.size() - at)),
                                rule, static_cast<long long>(at)));
  EXPECT_EQ(total.count, scan.count);
  EXPECT_EQ(total.first_positions, scan.first_positions);
  EXPECT_DOUBLE_EQ(total.largest_sigma, scan.largest_sigma);
  EXPECT_GE(scan.count, 50);
}

}  // namespace
}  // namespace sn
