// Whiteness statistics of the normalised innovations (lib/kalman/consistency.h)
// against closed forms: the autocorrelation of an AR(1) sequence is phi^lag,
// the Ljung-Box statistic of white noise is chi-square with L degrees of freedom.
#include "lib/kalman/consistency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace sn {
namespace {

std::vector<double> Ar1(double phi, std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<double> v(n);
  double x = normal(rng) / std::sqrt(1.0 - phi * phi);
  for (double& e : v) e = x = phi * x + normal(rng);
  return v;
}

TEST(Whiteness, AutocorrelationOfAnAr1SequenceIsPhiToTheLag) {
  const std::size_t n = 400000;
  const double phi = 0.5;
  const auto v = Ar1(phi, n, 3);
  WhitenessOptions o;
  o.lags = {1, 2, 3, 5};
  auto w = ComputeWhiteness(v, o);
  ASSERT_TRUE(w.has_value()) << w.error().message;
  // Bartlett: Var(rho_hat_k) ~ (1 + phi^2)(1 - phi^2k)/(1 - phi^2) / n - 2k phi^2k / n < 1.7 / n here.
  const double sd = std::sqrt(1.7 / static_cast<double>(n));
  for (std::size_t i = 0; i < o.lags.size(); ++i)
    EXPECT_NEAR(w->autocorrelation[i], std::pow(phi, static_cast<double>(o.lags[i])), 5.0 * sd) << o.lags[i];
  EXPECT_LT(w->ljung_box_p_value, 1e-12);  // far from white
}

TEST(Whiteness, WhiteNoisePassesAndThreadsDoNotChangeTheBits) {
  const auto v = Ar1(0.0, 1000003, 4);  // not a multiple of the block: a partial last block
  WhitenessOptions o;
  auto one = ComputeWhiteness(v, o);
  ASSERT_TRUE(one.has_value());
  // Ljung-Box ~ chi2(20): P(p < 1e-4) = 1e-4 under the hypothesis.
  EXPECT_GT(one->ljung_box_p_value, 1e-4);
  EXPECT_LE(one->outside, 3);  // 11 lags at 95 %: P(> 3 outside) ~ 1.6e-3
  for (int threads : {2, 3}) {
    o.threads = threads;
    auto many = ComputeWhiteness(v, o);
    ASSERT_TRUE(many.has_value());
    EXPECT_EQ(many->autocorrelation, one->autocorrelation);
    EXPECT_EQ(many->ljung_box, one->ljung_box);
  }
  o.threads = 0;
  EXPECT_EQ(ComputeWhiteness(v, o).error().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace sn
