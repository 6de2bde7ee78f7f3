// EDF of the Allan-family estimators: the simple table and the exact Gaussian
// EDF against docs/theory.md, EDF and confidence intervals (independently computed there), and
// Greenhall's algorithm against the exact Gaussian EDF where both are exact.
// (Greenhall's EDF against Stable32 is in allan_stable32_test.cc.)
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analyzers/edf.h"

namespace sn {
namespace {

constexpr long long kN = 20000;  // rate samples of the docs/theory.md table

// The table prints 2-5 significant digits (rounded or truncated): one unit of the last digit.
void ExpectRounded(double value, double printed, double last_digit) {
  EXPECT_NEAR(value, printed, last_digit) << printed;
}

TEST(SimpleOverlappingAllanEdf, MatchesTheNoiseModelsTable) {
  const long long n_phase = kN + 1;
  auto edf = [&](int alpha, long long m) { return *SimpleOverlappingAllanEdf(alpha, m, n_phase); };
  ExpectRounded(edf(0, 1), 13332, 1);
  ExpectRounded(edf(0, 16), 1864, 1);
  ExpectRounded(edf(0, 256), 115, 1);
  ExpectRounded(edf(0, 2048), 12.6, 0.1);
  ExpectRounded(edf(-2, 1), 20000, 1);
  ExpectRounded(edf(-2, 16), 1247, 1);
  ExpectRounded(edf(-2, 256), 75.2, 0.1);
  ExpectRounded(edf(-2, 2048), 7.2, 0.1);
  ExpectRounded(edf(2, 1), 10000, 1);
  ExpectRounded(edf(2, 16), 9993, 1);
  ExpectRounded(edf(2, 256), 9871, 1);
  ExpectRounded(edf(2, 2048), 8860, 1);
  ExpectRounded(edf(-1, 1), 17390, 1);
  ExpectRounded(edf(-1, 16), 1559, 1);
  ExpectRounded(edf(-1, 256), 94, 1);
  ExpectRounded(edf(-1, 2048), 9.3, 0.1);
  EXPECT_FALSE(SimpleOverlappingAllanEdf(3, 1, n_phase).has_value());
}

TEST(ExactOverlappingAllanEdf, MatchesTheNoiseModelsTableForWhiteFm) {
  const std::vector<double> white = {1.0};  // gamma(0) = 1, zero elsewhere
  ExpectRounded(*ExactOverlappingAllanEdf(white, 1, kN), 13333, 1);
  ExpectRounded(*ExactOverlappingAllanEdf(white, 16, kN), 1864, 1);
  ExpectRounded(*ExactOverlappingAllanEdf(white, 256, kN), 115, 1);
  ExpectRounded(*ExactOverlappingAllanEdf(white, 2048, kN), 12.5, 0.1);
  // m = 1 in closed form: c(0) = 2, c(1) = -1, so EDF = 2 M^2 / (2 M + (M - 1)).
  const double big_m = kN - 1;
  EXPECT_NEAR(*ExactOverlappingAllanEdf(white, 1, kN), 2.0 * big_m * big_m / (3.0 * big_m - 1.0), 1e-6);
}

TEST(ExactOverlappingAllanEdf, MatchesTheNoiseModelsTableForGaussMarkovPlusWhite) {
  // docs/theory.md, EDF and confidence intervals, row "GM(T=200)+white", exact column 13506 / 1464 /
  // 77 / 10.2. The table does not print the mixture; GM variance = 4 x the white
  // per-sample variance, T = 200 samples, reproduces all four printed values
  // (the m = 1 value fixes the ratio; m = 16, 256, 2048 then follow).
  const double phi = std::exp(-1.0 / 200.0);
  std::vector<double> gamma(kN);
  for (std::size_t k = 0; k < gamma.size(); ++k) gamma[k] = 4.0 * std::pow(phi, static_cast<double>(k));
  gamma[0] += 1.0;  // white
  ExpectRounded(*ExactOverlappingAllanEdf(gamma, 1, kN), 13506, 1);
  ExpectRounded(*ExactOverlappingAllanEdf(gamma, 16, kN), 1464, 1);
  ExpectRounded(*ExactOverlappingAllanEdf(gamma, 256, kN), 77, 1);
  ExpectRounded(*ExactOverlappingAllanEdf(gamma, 2048, kN), 10.2, 0.1);
}

TEST(ExactOverlappingAllanEdf, ScalesOutTheVarianceAndRejectsBadInput) {
  const std::vector<double> a = {2.0, 0.5, 0.1};
  const std::vector<double> b = {8.0, 2.0, 0.4};  // 4 a: same correlation structure
  EXPECT_NEAR(*ExactOverlappingAllanEdf(a, 7, 5000) / *ExactOverlappingAllanEdf(b, 7, 5000), 1.0, 1e-12);
  EXPECT_FALSE(ExactOverlappingAllanEdf({}, 1, 100).has_value());
  EXPECT_FALSE(ExactOverlappingAllanEdf(a, 0, 100).has_value());
  EXPECT_FALSE(ExactOverlappingAllanEdf(a, 60, 100).has_value());  // M = 101 - 120 < 1
}

TEST(GreenhallEdf, EqualsTheExactGaussianEdfForWhitePm) {
  // White PM rate = first difference of white phase: gamma(0) = 2, gamma(1) = -1.
  // Greenhall's case 4 is exact for it, so the two independent computations agree
  // to rounding (1e-9).
  const std::vector<double> white_pm = {2.0, -1.0};
  for (long long m : {1LL, 2LL, 16LL, 256LL, 2048LL, 5000LL}) {
    const double exact = *ExactOverlappingAllanEdf(white_pm, m, kN);
    const double greenhall = *GreenhallEdf(2, 2, m, kN + 1, true, false);
    EXPECT_NEAR(greenhall / exact, 1.0, 1e-9) << m;
  }
}

TEST(GreenhallEdf, AgreesWithTheExactGaussianEdfForWhiteFmAtLargeM) {
  // For m(d+1) > J_max Greenhall uses the continuous-time limit (F = inf), exact
  // for sampled white FM up to O(1/m^2); at m >= 256 the two agree to 1e-4.
  const std::vector<double> white = {1.0};
  for (long long m : {256LL, 1024LL, 2048LL, 4000LL}) {
    EXPECT_NEAR(*GreenhallEdf(0, 2, m, kN + 1, true, false) / *ExactOverlappingAllanEdf(white, m, kN), 1.0, 1e-4) << m;
  }
}

TEST(GreenhallEdf, IsSmoothForFlickerPmAtHugeFactors) {
  // Non-overlapping ADEV, flicker PM: the t^2 ln|t| kernel at F = m = 10^7 would
  // lose ~eps F^2 = 1e-2 if evaluated naively. With N chosen so that m and m + 1
  // have the same number of terms M, the EDF depends on m only through ln(m)
  // terms of the kernel: between m and m + 1 it must change by < 1e-6.
  const long long n_phase = 1000500001LL;  // (N - 1 - 2m)/m = 998.5 and 98.05: M equal for m, m+1
  for (long long m : {1000000LL, 10000000LL}) {
    const double a = *GreenhallEdf(1, 2, m, n_phase, false, false);
    const double b = *GreenhallEdf(1, 2, m + 1, n_phase, false, false);
    EXPECT_NEAR(b / a, 1.0, 1e-6) << m;
    const double big_m = 1.0 + std::floor(static_cast<double>(n_phase - 1 - 2 * m) / m);
    EXPECT_GT(a, 0.3 * big_m);  // flicker PM: about M/2 independent differences
    EXPECT_LT(a, big_m);
  }
}

TEST(SampledRandomWalkOverlappingAllanEdf, IsExactAtMOneAndMeetsGreenhallAtLargeM) {
  // m = 1: the Allan differences of a discrete random walk are its white
  // increments, so EDF = M = n - 1 exactly (Greenhall's continuous RW FM gives 0.76 M).
  EXPECT_NEAR(*SampledRandomWalkOverlappingAllanEdf(1, kN), kN - 1.0, 1e-6);
  // Large m: the sampled and continuous models converge (O(1/m^2) in the AV).
  for (long long m : {128LL, 256LL}) {
    EXPECT_NEAR(*SampledRandomWalkOverlappingAllanEdf(m, kN) / *GreenhallEdf(-2, 2, m, kN + 1, true, false), 1.0, 1e-3)
        << m;
  }
  EXPECT_FALSE(SampledRandomWalkOverlappingAllanEdf(0, kN).has_value());
}

TEST(StatisticEdf, UsesTheSampledModelsOnlyForOadevByDefault) {
  const long long n_phase = kN + 1;
  const std::vector<double> white = {1.0};
  EXPECT_EQ(*StatisticEdf(AllanStatistic::kOverlapping, 0, 4, n_phase), *ExactOverlappingAllanEdf(white, 4, kN));
  EXPECT_EQ(*StatisticEdf(AllanStatistic::kOverlapping, 0, 4, n_phase, EdfMethod::kGreenhallRiley),
            *GreenhallEdf(0, 2, 4, n_phase, true, false));
  EXPECT_EQ(*StatisticEdf(AllanStatistic::kModified, 0, 4, n_phase), *GreenhallEdf(0, 2, 4, n_phase, true, true));
  EXPECT_EQ(*OverlappingAllanEdf(-2, 4, kN), *StatisticEdf(AllanStatistic::kOverlapping, -2, 4, n_phase));
  // alpha outside the Allan range is clamped (-3 -> -2), not an error.
  EXPECT_TRUE(StatisticEdf(AllanStatistic::kNonOverlapping, -3, 4, n_phase).has_value());
}

TEST(GreenhallEdf, RejectsUndefinedCombinations) {
  EXPECT_FALSE(GreenhallEdf(-3, 2, 4, 1000, true, false).has_value());  // alpha + 2d = 1
  EXPECT_TRUE(GreenhallEdf(-3, 3, 4, 1000, true, false).has_value());
  EXPECT_FALSE(GreenhallEdf(0, 4, 4, 1000, true, false).has_value());
  EXPECT_FALSE(GreenhallEdf(0, 2, 600, 1000, true, false).has_value());  // no term
}

TEST(GreenhallEdf, ARecordTooShortForTheTauIsAnInputError) {
  // m and N come from the record, never from a flag: exit 3, not 2.
  EXPECT_EQ(GreenhallEdf(0, 2, 600, 1000, true, false).error().code, ErrorCode::kInput);
  EXPECT_EQ(TotalVarianceEdf(-1, 1000, 10).error().code, ErrorCode::kInput);
  EXPECT_EQ(SampledRandomWalkOverlappingAllanEdf(600, 1000).error().code, ErrorCode::kInput);
  const double white[1] = {1.0};
  EXPECT_EQ(ExactOverlappingAllanEdf(white, 600, 1000).error().code, ErrorCode::kInput);
}

TEST(TotalVarianceEdf, UsesTheSp1065Table) {
  // SP 1065 Table 7: b N/m - c.
  EXPECT_NEAR(*TotalVarianceEdf(0, 10, 1001), 1.50 * 100.1, 1e-12);
  EXPECT_NEAR(*TotalVarianceEdf(-1, 10, 1001), 1.17 * 100.1 - 0.22, 1e-12);
  EXPECT_NEAR(*TotalVarianceEdf(-2, 10, 1001), 0.93 * 100.1 - 0.36, 1e-12);
  EXPECT_NEAR(*TotalVarianceEdf(2, 10, 1001), *SimpleOverlappingAllanEdf(2, 10, 1001), 1e-12);
}

}  // namespace
}  // namespace sn
