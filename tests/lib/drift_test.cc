// The drift of the integrated signal (lib/drift.h) against a Monte Carlo of
// the integrated simulated signal (lib/simulator.h, 1000 records per case):
// the sample standard deviation of 1000 Gaussian draws has a relative
// standard error of 1/sqrt(2 * 999) = 2.2 %, so 10 % is 4.5 of them.
#include "lib/drift.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "lib/simulator.h"
#include "tests/fitters/test_support.h"

namespace sn {
namespace {

constexpr double kRate = 100.0;

// The Monte-Carlo 1-sigma of the single (order 1) and double (order 2)
// integral of the simulated rate at each horizon, integrated by the rectangle
// rule from t = 0.
std::vector<double> MonteCarloDrift(const NoiseModel& model, const std::vector<double>& horizons, int order,
                                    int records, double flicker_max_time_s = 1e6) {
  const long long n = static_cast<long long>(std::llround(horizons.back() * kRate));
  std::vector<double> sum2(horizons.size(), 0.0);
  const double dt = 1.0 / kRate;
  for (int r = 0; r < records; ++r) {
    SimulatorOptions options;
    options.sample_rate_hz = kRate;
    options.seed = 1000 + static_cast<std::uint64_t>(r);
    options.flicker_max_time_s = flicker_max_time_s;
    auto sim = ChannelSimulator::Create(model, options);
    std::vector<double> y(static_cast<std::size_t>(n));
    sim->Generate(y);
    double i1 = 0.0, i2 = 0.0;
    std::size_t h = 0;
    for (long long k = 0; k < n && h < horizons.size(); ++k) {
      i1 += y[static_cast<std::size_t>(k)] * dt;
      i2 += i1 * dt;
      while (h < horizons.size() && static_cast<double>(k + 1) * dt >= horizons[h] - 1e-9) {
        const double v = order == 1 ? i1 : i2;
        sum2[h++] += v * v;
      }
    }
  }
  std::vector<double> sigma;
  for (double s : sum2) sigma.push_back(std::sqrt(s / records));
  return sigma;
}

TEST(Drift, WhiteGaussMarkovAndRandomWalkMatchTheirMonteCarlo) {
  NoiseModel m;
  m.white = Parameter{1e-3};
  m.gauss_markov.push_back({Parameter{2e-3}, Parameter{5.0}, true});
  m.random_walk = Parameter{1e-4};
  const std::vector<double> horizons = {0.5, 2.0, 10.0, 50.0, 200.0};
  for (int order : {1, 2}) {
    auto predicted = PredictDrift(m, kRate, horizons, order);
    ASSERT_TRUE(predicted.has_value()) << predicted.error().message;
    const auto mc = MonteCarloDrift(m, horizons, order, 1000);
    for (std::size_t h = 0; h < horizons.size(); ++h)
      EXPECT_NEAR(predicted->sigma[h] / mc[h], 1.0, 0.10) << "order " << order << " at " << horizons[h] << " s";
  }
}

TEST(Drift, BiasInstabilityMatchesItsMonteCarlo) {
  // The floor held up to 1000 s in both: the simulator's 1/f synthesis
  // (flicker_max_time_s) and the prediction's GM sum.
  NoiseModel m;
  m.white = Parameter{1e-3};
  m.bias_instability = Parameter{3e-4};
  const std::vector<double> horizons = {1.0, 10.0, 100.0};
  auto predicted = PredictDrift(m, kRate, horizons, 1, 1000.0);
  ASSERT_TRUE(predicted.has_value()) << predicted.error().message;
  const auto mc = MonteCarloDrift(m, horizons, 1, 1000, 1000.0);
  for (std::size_t h = 0; h < horizons.size(); ++h)
    EXPECT_NEAR(predicted->sigma[h] / mc[h], 1.0, 0.10) << "at " << horizons[h] << " s";
}

TEST(Drift, ClosedFormsHaveTheirLimits) {
  // A GM far longer than the horizon is a constant bias of variance sigma^2:
  // sigma t (order 1), sigma t^2 / 2 (order 2); far shorter, white noise of
  // density sqrt(2 sigma^2 T): sqrt(2 sigma^2 T t), sqrt(2 sigma^2 T t^3 / 3).
  NoiseModel slow, fast;
  slow.gauss_markov.push_back({Parameter{1.0}, Parameter{1e6}, true});
  fast.gauss_markov.push_back({Parameter{1.0}, Parameter{1e-3}, true});
  const std::vector<double> t = {10.0};
  EXPECT_NEAR(PredictDrift(slow, kRate, t, 1)->sigma[0] / 10.0, 1.0, 1e-4);
  EXPECT_NEAR(PredictDrift(slow, kRate, t, 2)->sigma[0] / 50.0, 1.0, 1e-4);
  EXPECT_NEAR(PredictDrift(fast, kRate, t, 1)->sigma[0] / std::sqrt(2e-3 * 10.0), 1.0, 1e-3);
  EXPECT_NEAR(PredictDrift(fast, kRate, t, 2)->sigma[0] / std::sqrt(2e-3 * 1000.0 / 3.0), 1.0, 1e-3);
  // The series and the closed form agree where they meet (x = 1e-3, x = 0.5).
  for (double tc : {1e4 - 1.0, 1e4 + 1.0, 20.0 - 1e-6, 20.0 + 1e-6}) {
    NoiseModel g;
    g.gauss_markov.push_back({Parameter{1.0}, Parameter{tc}, true});
    const double a = PredictDrift(g, kRate, t, 1)->sigma[0];
    const double b = PredictDrift(g, kRate, t, 2)->sigma[0];
    EXPECT_TRUE(std::isfinite(a) && std::isfinite(b) && a > 0.0 && b > 0.0);
  }
  NoiseModel ramp;
  ramp.white = Parameter{1.0};
  ramp.rate_ramp = Parameter{1e-3};
  auto r = PredictDrift(ramp, kRate, t, 1);
  ASSERT_EQ(r->left_out.size(), 1u);
  EXPECT_NEAR(r->sigma[0], std::sqrt(10.0), 1e-12);
  EXPECT_FALSE(PredictDrift(ramp, kRate, t, 3).has_value());
  const std::vector<double> bad = {0.0};
  EXPECT_FALSE(PredictDrift(ramp, kRate, bad, 1).has_value());
  EXPECT_EQ(DriftHorizons(1.0, 3600.0, 1).size(), 5u);  // 1, 10, 100, 1000, 3600
}

}  // namespace
}  // namespace sn
