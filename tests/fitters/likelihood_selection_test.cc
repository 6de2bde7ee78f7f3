// Tests of the model selection by the exact likelihood
// (fitters/likelihood_selection.h) and of the rate-ramp slope test
// (fitters/likelihood_fit.h, TestRateRamp).
#include "fitters/likelihood_selection.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "fitters/noise_fit.h"
#include "tests/fitters/test_support.h"

namespace sn {
namespace {

constexpr double kRate = 100.0;
constexpr double kN = 1e-3;
// A random walk whose Allan line crosses the white one at 1000 s
// (K^2 tau / 3 = N^2 / tau): over 3 h its K stands ~2.9 standard errors out.
const double kK1000 = std::sqrt(3.0) * kN / 1000.0;

std::vector<double> Simulate(const NoiseModel& model, long long n, std::uint64_t seed) {
  std::vector<double> y = testing::Simulate(model, n, kRate, seed);
  EXPECT_EQ(static_cast<long long>(y.size()), n);
  return y;
}

NoiseModel White() {
  NoiseModel m;
  m.white = Parameter{kN};
  return m;
}

// The Allan selection, then the likelihood stage, as the pipeline runs them.
struct Selected {
  std::string allan;
  LikelihoodSelection likelihood;
};

Selected Select(const std::vector<double>& y) {
  auto curve = ComputeAllanCurve(y, kRate, AllanOptions{});
  EXPECT_TRUE(curve.has_value());
  auto fit = FitNoiseModel(*curve, nullptr, FitOptions{});
  EXPECT_TRUE(fit.has_value()) << fit.error().message;
  auto chosen = SelectByLikelihood(y, kRate, *curve, *fit, FitOptions{});
  EXPECT_TRUE(chosen.has_value()) << chosen.error().message;
  return {fit->spec.ToString(), *chosen};
}

TEST(RampTest, SlopeErrorIsTheLeastSquaresErrorOfWhiteBlockMeans) {
  // Independent closed form: for white noise the block means are iid with
  // variance N^2 / (m tau0) (two-sided density N^2), so GLS is ordinary least
  // squares on equally spaced points t_b = b m tau0:
  //   se(slope) = sigma_b sqrt(12 / (B (B^2 - 1))) / (m tau0).
  const long long n = 200000, m = 100;
  const std::vector<double> y = Simulate(White(), n, 7);
  auto test = TestRateRamp(y, kRate, White(), m);
  ASSERT_TRUE(test.has_value()) << test.error().message;
  const double blocks = static_cast<double>(n / m), block_s = static_cast<double>(m) / kRate;
  const double sigma_b = kN / std::sqrt(block_s);
  const double expected = sigma_b * std::sqrt(12.0 / (blocks * (blocks * blocks - 1.0))) / block_s;
  EXPECT_NEAR(test->stderr_ / expected, 1.0, 1e-9);
  EXPECT_NEAR(test->z, test->slope / test->stderr_, 1e-9 * std::abs(test->z) + 1e-12);
}

TEST(RampTest, ZIsStandardNormalWithoutARampAndFindsOne) {
  // 200 white records: mean z within 4 sd of 0 (sd 1/sqrt(200) = 0.071), sd of z
  // within 4 of its sd (about 1/sqrt(400) = 0.05) of 1.
  std::vector<double> z;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const std::vector<double> y = Simulate(White(), 20000, 1000 + seed);
    auto test = TestRateRamp(y, kRate, White(), 50);
    ASSERT_TRUE(test.has_value());
    z.push_back(test->z);
  }
  const double mean = std::accumulate(z.begin(), z.end(), 0.0) / static_cast<double>(z.size());
  double var = 0.0;
  for (double v : z) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / static_cast<double>(z.size() - 1));
  EXPECT_LT(std::abs(mean), 4.0 * 0.071);
  EXPECT_LT(std::abs(sd - 1.0), 4.0 * 0.05);

  // A ramp of 10 standard errors is found, its slope within 4 of them.
  std::vector<double> y = Simulate(White(), 20000, 5);
  auto flat = TestRateRamp(y, kRate, White(), 50);
  ASSERT_TRUE(flat.has_value());
  const double r = 10.0 * flat->stderr_;
  for (std::size_t k = 0; k < y.size(); ++k) y[k] += r * static_cast<double>(k) / kRate;
  auto ramp = TestRateRamp(y, kRate, White(), 50);
  ASSERT_TRUE(ramp.has_value());
  EXPECT_GT(ramp->z, 5.0);
  EXPECT_LT(std::abs(ramp->slope - r), 4.0 * ramp->stderr_);
}

TEST(RampTest, RefusesAModelOutsideTheFamilyAndTooFewBlocks) {
  NoiseModel q = White();
  q.quantization = Parameter{1e-4};
  const std::vector<double> y = Simulate(White(), 1000, 1);
  EXPECT_FALSE(TestRateRamp(y, kRate, q, 10).has_value());
  EXPECT_FALSE(TestRateRamp(y, kRate, White(), 100).has_value());  // 10 blocks
}

TEST(LikelihoodSelection, FindsTheWeakRandomWalkOfAThreeHourRecord) {
  // Kalibr's model over 3 h, its random walk ~2.9 standard errors out: a
  // one-sided test at 2.5 % finds it about 83 % of the time; the Monte Carlo of
  // bench/python/crb_study.py measured 33/40 (the Allan criterion alone 14/40).
  // Here 5 seeds: at 0.8 four or more are found with probability 0.74, three or
  // more with 0.94.
  NoiseModel d = White();
  d.random_walk = Parameter{kK1000};
  int found = 0;
  for (std::uint64_t seed = 101; seed <= 105; ++seed) {
    const Selected s = Select(Simulate(d, 1080000, seed));
    EXPECT_TRUE(s.likelihood.applied) << s.likelihood.reason;
    found += s.likelihood.spec.ToString() == "white+random_walk";
    EXPECT_NE(s.likelihood.reason.find("block means"), std::string::npos);
  }
  EXPECT_GE(found, 3);
}

TEST(LikelihoodSelection, InventsNoRandomWalkOrRampInWhiteNoise) {
  // 3 h of white noise: a random walk enters with probability ~2.5 %, a ramp
  // ~0.5 %; at most one of 6 records (probability of two or more: 1 %).
  int invented = 0;
  for (std::uint64_t seed = 201; seed <= 206; ++seed) {
    const Selected s = Select(Simulate(White(), 1080000, seed));
    ASSERT_TRUE(s.likelihood.applied) << s.likelihood.reason;
    invented += s.likelihood.spec.random_walk || s.likelihood.spec.rate_ramp;
    ASSERT_TRUE(s.likelihood.ramp.has_value());
  }
  EXPECT_LE(invented, 1);
}

TEST(LikelihoodSelection, KeepsAFlickerFloor) {
  // White + bias instability (no quantization), 3 h: the flicker term is held
  // as its GM-sum approximation. Measured 37/40 (the Allan criterion 39/40).
  NoiseModel f = White();
  f.bias_instability = Parameter{1.5e-4};
  int kept = 0;
  for (std::uint64_t seed = 301; seed <= 303; ++seed) {
    const Selected s = Select(Simulate(f, 1080000, seed));
    kept += s.likelihood.applied && s.likelihood.spec.ToString() == "white+bias_instability";
  }
  EXPECT_GE(kept, 2);
}

TEST(LikelihoodSelection, StandsAsideForAFrontEndTerm) {
  NoiseModel q = White();
  q.quantization = Parameter{1.8e-4};
  q.bias_instability = Parameter{1.5e-4};
  const Selected s = Select(Simulate(q, 1000000, 9));
  ASSERT_NE(s.allan.find("quantization"), std::string::npos) << s.allan;  // 40/40 in the Monte Carlo
  EXPECT_FALSE(s.likelihood.applied);
  EXPECT_NE(s.likelihood.reason.find("front-end"), std::string::npos) << s.likelihood.reason;
}

TEST(LikelihoodSelection, ValidatesItsOptions) {
  LikelihoodSelectionOptions o;
  EXPECT_TRUE(o.Validate());
  o.false_alarm = 0.0;
  EXPECT_FALSE(o.Validate());
  o = {};
  o.ramp_z = -1.0;
  EXPECT_FALSE(o.Validate());
  o = {};
  o.flicker_margin = NAN;
  EXPECT_FALSE(o.Validate());
}

}  // namespace
}  // namespace sn
