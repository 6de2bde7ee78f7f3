// Chi-square quantiles and the regularised incomplete gamma function against
// closed forms and published tables (independent of the code under test).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "lib/chi_square.h"

namespace sn {
namespace {

// Closed-form chi-square CDF for even dof: 1 - e^{-x/2} sum_{k < dof/2} (x/2)^k / k!.
long double EvenDofCdf(long double x, int dof) {
  long double term = 1.0L;
  long double sum = 1.0L;
  for (int k = 1; k < dof / 2; ++k) {
    term *= (x / 2.0L) / k;
    sum += term;
  }
  return 1.0L - std::exp(-x / 2.0L) * sum;
}

TEST(ChiSquareQuantile, MatchesPublishedTables) {
  // NIST/SEMATECH e-Handbook of Statistical Methods, table 1.3.6.7.4 (6 digits there, so 1e-6).
  struct Row {
    double dof, p, quantile;
  };
  const Row rows[] = {
      {1, 0.95, 3.841459},     {1, 0.975, 5.023886},     {1, 0.025, 0.000982069}, {5, 0.95, 11.070498},
      {10, 0.025, 3.246973},   {10, 0.975, 20.483177},   {30, 0.05, 18.492661},   {30, 0.95, 43.772972},
      {100, 0.025, 74.221927}, {100, 0.975, 129.561197}, {100, 0.001, 61.917939},
  };
  for (const Row& r : rows) {
    auto q = ChiSquareQuantile(r.p, r.dof);
    ASSERT_TRUE(q.has_value());
    EXPECT_NEAR(*q / r.quantile, 1.0, 1e-6) << "dof " << r.dof << " p " << r.p;
  }
}

TEST(ChiSquareQuantile, InvertsTheClosedFormCdfs) {
  for (double p : {1e-8, 1e-3, 0.1587, 0.5, 0.8413, 0.999, 1.0 - 1e-9}) {
    // dof = 2: exponential, x = -2 ln(1 - p) exactly.
    auto q2 = ChiSquareQuantile(p, 2.0);
    ASSERT_TRUE(q2.has_value());
    EXPECT_NEAR(*q2 / (-2.0 * std::log1p(-p)), 1.0, 1e-12) << p;
    // dof = 1: CDF = erf(sqrt(x/2)).
    auto q1 = ChiSquareQuantile(p, 1.0);
    ASSERT_TRUE(q1.has_value());
    if (p < 0.999) {
      EXPECT_NEAR(std::erf(std::sqrt(*q1 / 2.0)) / p, 1.0, 1e-11) << p;
    } else {
      EXPECT_NEAR(std::erfc(std::sqrt(*q1 / 2.0)) / (1.0 - p), 1.0, 1e-8) << p;
    }
    for (int dof : {4, 10, 50}) {
      auto q = ChiSquareQuantile(p, dof);
      ASSERT_TRUE(q.has_value());
      if (p <= 0.5) {
        EXPECT_NEAR(static_cast<double>(EvenDofCdf(*q, dof)) / p, 1.0, 1e-9) << dof << " " << p;
      } else if (p < 0.999) {
        EXPECT_NEAR(static_cast<double>(EvenDofCdf(*q, dof)), p, 1e-12) << dof << " " << p;
      }
    }
  }
}

TEST(ChiSquareQuantile, AgreesWithWilsonHilfertyAtLargeDof) {
  // Wilson-Hilferty x = nu (1 - 2/(9nu) + z sqrt(2/(9nu)))^3 has relative error
  // O(1/nu^1.5): < 1e-6 at nu = 1e4, far smaller beyond.
  for (double nu : {1e4, 1e6, 1e8, 1e10}) {
    for (double p : {0.1585, 0.5, 0.8415}) {
      const double zp = NormalQuantile(p);
      const double h = 2.0 / (9.0 * nu);
      const double c = 1.0 - h + zp * std::sqrt(h);
      auto q = ChiSquareQuantile(p, nu);
      ASSERT_TRUE(q.has_value());
      EXPECT_NEAR(*q / (nu * c * c * c), 1.0, 1e-6) << nu << " " << p;
    }
  }
}

TEST(NormalQuantile, MatchesErfc) {
  EXPECT_NEAR(NormalQuantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(NormalQuantile(0.5 * std::erfc(-1.0 / std::numbers::sqrt2)), 1.0, 1e-14);
  for (double p : {1e-300, 1e-20, 1e-5, 0.3, 0.7, 1.0 - 1e-12}) {
    const double z = NormalQuantile(p);
    EXPECT_NEAR(0.5 * std::erfc(-z / std::numbers::sqrt2) / p, 1.0, 1e-12) << p;
  }
}

TEST(RegularizedGamma, MatchesSpecialCases) {
  for (double x : {1e-6, 0.1, 1.0, 5.0, 40.0}) {
    EXPECT_NEAR(RegularizedGammaP(1.0, x), -std::expm1(-x), 1e-15);  // exponential
    EXPECT_NEAR(RegularizedGammaQ(1.0, x) / std::exp(-x), 1.0, 1e-13);
    EXPECT_NEAR(RegularizedGammaP(0.5, x), std::erf(std::sqrt(x)), 1e-15);
    EXPECT_NEAR(RegularizedGammaQ(0.5, x) / std::erfc(std::sqrt(x)), 1.0, 1e-12);
  }
  // Large a: the median of Gamma(a) is about a - 1/3 + 1/(200 a)... so P(a, a) -> 1/2 + 1/(3 sqrt(2 pi a)).
  const double a = 1e8;
  EXPECT_NEAR(RegularizedGammaP(a, a), 0.5 + 1.0 / (3.0 * std::sqrt(2.0 * std::numbers::pi * a)), 1e-9);
}

TEST(ChiSquareDeviationInterval, ReproducesTheNoiseModelsExample) {
  // docs/theory.md, EDF and confidence intervals: nu = 10, 95 %: ADEV in [0.699, 1.755] x ADEV_hat (3 digits).
  auto ci = ChiSquareDeviationInterval(1.0, 10.0, 0.95);
  ASSERT_TRUE(ci.has_value());
  EXPECT_NEAR(ci->low, 0.699, 5e-4);
  EXPECT_NEAR(ci->high, 1.755, 5e-4);
}

TEST(ChiSquareQuantile, RejectsInvalidArguments) {
  EXPECT_FALSE(ChiSquareQuantile(0.0, 3.0).has_value());
  EXPECT_FALSE(ChiSquareQuantile(1.0, 3.0).has_value());
  EXPECT_FALSE(ChiSquareQuantile(0.5, 0.0).has_value());
  EXPECT_FALSE(ChiSquareQuantile(0.5, std::nan("")).has_value());
  EXPECT_FALSE(ChiSquareDeviationInterval(1.0, 5.0, 1.5).has_value());
  // Reached from data (an EDF of a short record), so input errors, never usage ones.
  EXPECT_EQ(ChiSquareQuantile(0.0, 3.0).error().code, ErrorCode::kInput);
  EXPECT_EQ(ChiSquareQuantile(0.5, 0.0).error().code, ErrorCode::kInput);
  EXPECT_EQ(ChiSquareDeviationInterval(1.0, 5.0, 1.5).error().code, ErrorCode::kInput);
}

TEST(ChiSquareDeviationInterval, ANonFiniteDeviationIsAnInputErrorWithAShortNumber) {
  const auto r = ChiSquareDeviationInterval(std::numeric_limits<double>::infinity(), 5.0, 0.683);
  ASSERT_FALSE(r.has_value());
  EXPECT_EQ(r.error().code, ErrorCode::kInput);
  const auto q = ChiSquareQuantile(0.5, -1e308);
  ASSERT_FALSE(q.has_value());
  EXPECT_NE(q.error().message.find("-1e+308"), std::string::npos) << q.error().message;
  EXPECT_LT(q.error().message.size(), 120u) << q.error().message;
}

}  // namespace
}  // namespace sn
