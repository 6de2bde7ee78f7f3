// Statistical tests of the simulator against the closed forms of
// docs/theory.md, with bounds from each estimator's own sampling distribution.
#include "lib/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

namespace sn {
namespace {

constexpr double kFs = 100.0;
constexpr double kDt = 1.0 / kFs;
constexpr double kZ = 5.0;  // 5-sigma bounds: a correct simulator fails < 1e-6 of the time per check

std::vector<double> Simulate(const NoiseModel& model, std::size_t n, std::uint64_t seed,
                             std::vector<double>* truth = nullptr, double flicker_max_time_s = 1e6) {
  SimulatorOptions options;
  options.sample_rate_hz = kFs;
  options.seed = seed;
  options.flicker_max_time_s = flicker_max_time_s;
  auto sim = ChannelSimulator::Create(model, options);
  EXPECT_TRUE(sim.has_value());
  std::vector<double> out(n);
  if (truth != nullptr) truth->assign(n, 0.0);
  sim->Generate(out, truth != nullptr ? std::span<double>(*truth) : std::span<double>());
  return out;
}

double Mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}
double Variance(const std::vector<double>& v) {
  const double m = Mean(v);
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return s / static_cast<double>(v.size() - 1);
}
double Autocorrelation(const std::vector<double>& v, std::size_t lag) {
  const double m = Mean(v);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    den += (v[i] - m) * (v[i] - m);
    if (i + lag < v.size()) num += (v[i] - m) * (v[i + lag] - m);
  }
  return num / den;
}
// Overlapping Allan variance straight from its definition (NIST SP 1065 eq. (11)),
// written independently of the analysers.
double DirectOverlappingAvar(const std::vector<double>& y, std::size_t m) {
  std::vector<double> phase(y.size() + 1, 0.0);
  for (std::size_t i = 0; i < y.size(); ++i) phase[i + 1] = phase[i] + y[i];
  double sum = 0.0;
  const std::size_t terms = phase.size() - 2 * m;
  for (std::size_t i = 0; i < terms; ++i) {
    const double d = phase[i + 2 * m] - 2.0 * phase[i + m] + phase[i];
    sum += d * d;
  }
  const double md = static_cast<double>(m);
  return sum / (2.0 * md * md * static_cast<double>(terms));
}

TEST(Simulator, WhiteNoiseHasVarianceNSquaredTimesRate) {
  NoiseModel model;
  model.white = Parameter{0.01};
  const std::size_t n = 1'000'000;
  const auto y = Simulate(model, n, 11);
  const double expected = 0.01 * 0.01 * kFs;  // N^2 fs (docs/theory.md, Conventions, white)
  // Relative std of a Gaussian sample variance: sqrt(2/(n-1)).
  EXPECT_NEAR(Variance(y) / expected, 1.0, kZ * std::sqrt(2.0 / n));
  EXPECT_NEAR(Mean(y), 0.0, kZ * std::sqrt(expected / n));
  EXPECT_NEAR(Autocorrelation(y, 1), 0.0, kZ / std::sqrt(n));
}

TEST(Simulator, NormalsHaveGaussianKurtosis) {
  NoiseModel model;
  model.white = Parameter{1.0 / std::sqrt(kFs)};  // unit variance samples
  const std::size_t n = 2'000'000;
  const auto y = Simulate(model, n, 12);
  double m4 = 0.0, m2 = 0.0;
  for (double x : y) {
    m2 += x * x;
    m4 += x * x * x * x;
  }
  const double kurtosis = (m4 / n) / ((m2 / n) * (m2 / n));
  // Var of the sample kurtosis of a normal: 24/n.
  EXPECT_NEAR(kurtosis, 3.0, kZ * std::sqrt(24.0 / n));
}

TEST(Simulator, GaussMarkovHasStationaryVarianceAndExponentialAutocorrelation) {
  NoiseModel model;
  GaussMarkovTerm gm;
  gm.sigma = Parameter{0.5};
  gm.correlation_time_s = Parameter{0.1};  // 10 samples
  model.gauss_markov.push_back(gm);
  const std::size_t n = 2'000'000;
  std::vector<double> truth;
  const auto y = Simulate(model, n, 13, &truth);
  const double phi = std::exp(-kDt / 0.1);
  // Sample variance of an AR(1): relative variance (2/n)(1+phi^2)/(1-phi^2).
  const double rel_sd = std::sqrt(2.0 / n * (1 + phi * phi) / (1 - phi * phi));
  EXPECT_NEAR(Variance(y) / 0.25, 1.0, kZ * rel_sd);
  for (std::size_t lag : {1u, 5u, 10u, 30u}) {
    const double rho = std::pow(phi, static_cast<double>(lag));  // exp(-k dt / T)
    // Bartlett's variance of r_k for an AR(1).
    const double p2k = std::pow(phi, 2.0 * lag);
    const double var = ((1 + phi * phi) * (1 - p2k) / (1 - phi * phi) - 2.0 * lag * p2k) / n;
    EXPECT_NEAR(Autocorrelation(y, lag), rho, kZ * std::sqrt(var)) << "lag " << lag;
  }
  // Without white noise and bias, the truth is the signal itself.
  for (std::size_t i = 0; i < n; i += 99991) EXPECT_DOUBLE_EQ(truth[i], y[i]);
}

TEST(Simulator, RandomWalkIncrementsHaveVarianceKSquaredDt) {
  NoiseModel model;
  model.random_walk = Parameter{0.2};
  const std::size_t n = 1'000'000;
  const auto y = Simulate(model, n, 14);
  std::vector<double> increments(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) increments[i] = y[i + 1] - y[i];
  EXPECT_NEAR(Variance(increments) / (0.04 * kDt), 1.0, kZ * std::sqrt(2.0 / n));
  EXPECT_NEAR(Autocorrelation(increments, 1), 0.0, kZ / std::sqrt(n));
}

TEST(Simulator, QuantizationIsDifferencedWhiteAngleError) {
  NoiseModel model;
  const double q = 1e-3;  // Q [units s]
  model.quantization = Parameter{q};
  const std::size_t n = 1'000'000;
  const auto y = Simulate(model, n, 15);
  // y = (e_{k+1} - e_k)/dt with Var(e) = Q^2: Var(y) = 2 Q^2/dt^2, lag-1 correlation -1/2.
  // The triangular y has kurtosis 2.4: relative variance of the sample variance
  // about (2.4 - 1 + 2 * 2 * 0.25)/n = 2.4/n (MA(1) with rho_1 = -1/2).
  EXPECT_NEAR(Variance(y) / (2 * q * q / (kDt * kDt)), 1.0, kZ * std::sqrt(2.4 / n));
  EXPECT_NEAR(Autocorrelation(y, 1), -0.5, kZ * std::sqrt(1.0 / n));
  // Allan variance of white PM: 3 Q^2 / tau^2 (docs/theory.md, Conventions).
  for (std::size_t m : {1u, 10u, 100u}) {
    const double tau = m * kDt;
    EXPECT_NEAR(DirectOverlappingAvar(y, m) / (3 * q * q / (tau * tau)), 1.0, 0.02) << "m " << m;
  }
}

TEST(Simulator, FlickerHasAllanFloorOf0664B) {
  NoiseModel model;
  const double b = 2e-3;
  model.bias_instability = Parameter{b};
  const std::size_t n = 2'000'000;
  const auto y = Simulate(model, n, 16, nullptr, 1e6);
  const double floor = 2.0 * std::numbers::ln2 / std::numbers::pi * b * b;  // IEEE 952, plateau
  for (std::size_t m : {100u, 1000u}) {
    // Flicker-FM EDF about 1.25 n/m (docs/theory.md, EDF and confidence intervals): relative sd of
    // AV = sqrt(2/edf); plus 2 % synthesis ripple documented in simulator.cc.
    const double edf = 1.25 * static_cast<double>(n) / static_cast<double>(m);
    EXPECT_NEAR(DirectOverlappingAvar(y, m) / floor, 1.0, 0.02 + 4.0 * std::sqrt(2.0 / edf)) << "m " << m;
  }
}

TEST(Simulator, IsReproducibleAndIndependentOfChunking) {
  NoiseModel model;
  model.white = Parameter{0.01};
  model.quantization = Parameter{1e-4};
  model.random_walk = Parameter{1e-3};
  model.bias_instability = Parameter{1e-3};
  model.gauss_markov.push_back({Parameter{0.1}, Parameter{10.0}, true});
  model.bias = Parameter{0.5};
  model.rate_ramp = Parameter{1e-4};
  const auto whole = Simulate(model, 10000, 99);
  SimulatorOptions options;
  options.sample_rate_hz = kFs;
  options.seed = 99;
  auto sim = ChannelSimulator::Create(model, options);
  ASSERT_TRUE(sim.has_value());
  std::vector<double> pieces(10000);
  std::size_t done = 0;
  for (std::size_t chunk : {1u, 7u, 1000u, 4321u, 4671u}) {
    sim->Generate(std::span<double>(pieces.data() + done, chunk));
    done += chunk;
  }
  ASSERT_EQ(done, pieces.size());
  for (std::size_t i = 0; i < whole.size(); ++i) ASSERT_EQ(whole[i], pieces[i]) << i;
  const auto other_seed = Simulate(model, 10000, 100);
  EXPECT_NE(whole[5000], other_seed[5000]);
}

TEST(Simulator, RampAndBiasAreDeterministic) {
  NoiseModel model;
  model.bias = Parameter{2.0};
  model.rate_ramp = Parameter{0.5};
  const auto y = Simulate(model, 1000, 1);
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_DOUBLE_EQ(y[i], 2.0 + 0.5 * i * kDt);
}

TEST(Simulator, RejectsNonPositiveParameters) {
  NoiseModel model;
  model.white = Parameter{-1.0};
  EXPECT_FALSE(ChannelSimulator::Create(model, {}).has_value());
  NoiseModel gm;
  gm.gauss_markov.push_back({Parameter{0.1}, Parameter{0.0}, true});
  auto result = ChannelSimulator::Create(gm, {});
  ASSERT_FALSE(result.has_value());
  EXPECT_NE(result.error().message.find("tau_c_s"), std::string::npos);
}

}  // namespace
}  // namespace sn
