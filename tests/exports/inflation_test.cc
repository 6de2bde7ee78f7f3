// The principled inflation (exports/inflation.h).
//  - BiasErrorVariance, the closed form of a fixed-gain bias filter's error
//    under a model, against a Monte Carlo: the simulator's record and its
//    truth bias (lib/simulator.h, an AR(1) sum for the flicker floor, built
//    independently of the closed form) run through the discrete filter
//    b_{k+1} = b_k + g (y_k - b_k), g = 1 - exp(-L dt). The tolerance is 4.5
//    standard errors of the Monte-Carlo mean, estimated from the spread over
//    independent records.
//  - InflationFor: the factor makes every bound it states hold, tight where it
//    says; a consumer that holds the fitted model exactly needs none.
#include "exports/inflation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "exports/filter_export.h"
#include "lib/drift.h"
#include "lib/simulator.h"

namespace sn {
namespace {

constexpr double kRate = 100.0;

struct MonteCarlo {
  double mean = 0.0;
  double standard_error = 0.0;
};

// The mean squared bias error of the fixed-gain filter after 10 filter time
// constants, per record; the mean over records and its standard error.
MonteCarlo FilterError(const NoiseModel& model, double gain, double duration_s, int records,
                       double flicker_max_time_s) {
  const std::size_t n = static_cast<std::size_t>(duration_s * kRate);
  const std::size_t burn = static_cast<std::size_t>(10.0 / gain * kRate);
  const double g = -std::expm1(-gain / kRate);
  std::vector<double> per_record;
  for (int r = 0; r < records; ++r) {
    SimulatorOptions options;
    options.sample_rate_hz = kRate;
    options.seed = 500 + static_cast<std::uint64_t>(r);
    options.flicker_max_time_s = flicker_max_time_s;
    auto sim = ChannelSimulator::Create(model, options);
    EXPECT_TRUE(sim.has_value());
    std::vector<double> y(n), bias(n);
    sim->Generate(y, bias);
    double estimate = y[0], sum = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (k >= burn) sum += (bias[k] - estimate) * (bias[k] - estimate);
      estimate += g * (y[k] - estimate);
    }
    per_record.push_back(sum / static_cast<double>(n - burn));
  }
  MonteCarlo out;
  out.mean = std::accumulate(per_record.begin(), per_record.end(), 0.0) / records;
  double ss = 0.0;
  for (double v : per_record) ss += (v - out.mean) * (v - out.mean);
  out.standard_error = std::sqrt(ss / (records - 1) / records);
  return out;
}

void ExpectMatches(const NoiseModel& model, double gain, double duration_s, int records) {
  auto predicted = BiasErrorVariance(model, gain, kRate, duration_s);
  ASSERT_TRUE(predicted.has_value()) << predicted.error().message;
  const MonteCarlo mc = FilterError(model, gain, duration_s, records, duration_s);
  EXPECT_NEAR(*predicted, mc.mean, 4.5 * mc.standard_error)
      << "predicted " << *predicted << ", Monte Carlo " << mc.mean << " +/- " << mc.standard_error;
  // And the standard error is small enough for the check to mean something.
  EXPECT_LT(mc.standard_error, 0.04 * mc.mean);
}

TEST(BiasErrorVariance, OfTheFiltersOwnModelIsItsSteadyStateCovariance) {
  // Continuous Riccati of a random walk K in white N: P = K N at L = K/N.
  NoiseModel m;
  m.white = Parameter{2e-3};
  m.random_walk = Parameter{5e-5};
  auto v = BiasErrorVariance(m, 5e-5 / 2e-3, kRate, 1000.0);
  ASSERT_TRUE(v.has_value());
  EXPECT_NEAR(*v, 5e-5 * 2e-3, 1e-12 * 5e-5 * 2e-3);
}

TEST(BiasErrorVariance, WhiteAndRandomWalkMatchTheMonteCarloOfTheFilter) {
  NoiseModel m;
  m.white = Parameter{2e-3};
  m.random_walk = Parameter{2e-4};
  ExpectMatches(m, 0.2, 600.0, 40);
}

TEST(BiasErrorVariance, AGaussMarkovTermMatchesTheMonteCarloOfTheFilter) {
  NoiseModel m;
  m.white = Parameter{1e-3};
  m.gauss_markov.push_back({Parameter{3e-3}, Parameter{4.0}, true});
  ExpectMatches(m, 0.5, 400.0, 40);
}

TEST(BiasErrorVariance, BiasInstabilityBoundsTheMonteCarloOfTheFilterByItsBand) {
  // The flicker share above the filter's bandwidth is most of the error here:
  // with the one-sided PSD B^2/(pi f) it is (B^2/(2 pi)) ln((w_hi^2 + L^2)/(w_lo^2 + L^2)).
  // The closed form takes the floor up to Nyquist (w_hi = pi fs); the
  // simulator's AR(1) sum holds it up to its fastest corner fs/(2 pi) (w = fs)
  // and rolls off above: the Monte Carlo must lie between the two.
  NoiseModel m;
  m.white = Parameter{1e-3};
  m.bias_instability = Parameter{2e-3};
  const double gain = 0.1, duration = 600.0, b = 2e-3, pi = 3.141592653589793;
  auto band = [&](double w_hi) {
    const double w_lo = 2.0 * pi / duration;
    return b * b / (2.0 * pi) * std::log((w_hi * w_hi + gain * gain) / (w_lo * w_lo + gain * gain)) + 1e-6 * gain / 2.0;
  };
  auto predicted = BiasErrorVariance(m, gain, kRate, duration);
  ASSERT_TRUE(predicted.has_value());
  EXPECT_NEAR(*predicted, band(pi * kRate), 1e-12 * *predicted);
  const MonteCarlo mc = FilterError(m, gain, duration, 40, duration);
  EXPECT_LT(mc.standard_error, 0.04 * mc.mean);
  EXPECT_GE(mc.mean + 4.5 * mc.standard_error, band(kRate)) << mc.mean;
  EXPECT_LE(mc.mean - 4.5 * mc.standard_error, band(pi * kRate)) << mc.mean;
}

TEST(BiasErrorVariance, AFrontEndIsMeasurementNoiseToTheFilter) {
  // A GM of 0.5 sample periods is white to the consumer (it is folded into
  // its noise density): it costs the filter N_eq^2 L / 2, N_eq^2 from the
  // sampled AR(1)'s zero-frequency level, not its whole variance sigma^2.
  NoiseModel front;
  front.gauss_markov.push_back({Parameter{6e-3}, Parameter{0.005}, false});
  const double gain = 1.0 / 30.0;
  auto v = BiasErrorVariance(front, gain, kRate, 600.0);
  ASSERT_TRUE(v.has_value());
  const double phi = std::exp(-0.01 / 0.005);
  const double n_eq2 = 0.01 * 36e-6 * (1.0 + phi) / (1.0 - phi);
  EXPECT_NEAR(*v, n_eq2 * gain / 2.0, 1e-12 * *v);
  EXPECT_LT(*v, 0.01 * 36e-6);
}

NoiseModel WhiteAndWalk(double n, double k) {
  NoiseModel m;
  m.white = Parameter{n};
  m.random_walk = Parameter{k};
  return m;
}

TEST(InflationFor, IsOneWhenTheConsumerHoldsTheFittedModelExactly) {
  const NoiseModel fitted = WhiteAndWalk(1e-3, 1e-5);  // no standard errors: taken at their values
  const std::vector<int> orders{1};
  const std::vector<std::string> names{"angle"};
  auto f = InflationFor(fitted, {}, fitted, kRate, orders, names, InflationOptions{});
  ASSERT_TRUE(f.has_value()) << f.error().message;
  EXPECT_DOUBLE_EQ(f->factor, 1.0);
  EXPECT_EQ(f->without_stderr.size(), 2u);
  EXPECT_NE(f->reasoning.find("no standard error"), std::string::npos);
}

TEST(InflationFor, MakesEveryBoundItStatesHoldAndIsTightWhereItSays) {
  NoiseModel fitted;
  fitted.white = Parameter{1e-3, 1e-5};
  fitted.bias_instability = Parameter{2e-4, 3e-5};
  fitted.gauss_markov.push_back({Parameter{3e-4, 5e-5}, Parameter{50.0, 15.0}, true});
  AlternativeModel alternative{"white+random_walk", 2.0, WhiteAndWalk(1e-3, 3e-5)};
  const NoiseModel consumer = WhiteAndWalk(1e-3, 2e-5);
  InflationOptions o;
  const std::vector<int> orders{1, 2};
  const std::vector<std::string> names{"velocity", "position"};
  auto f = InflationFor(fitted, std::span<const AlternativeModel>(&alternative, 1), consumer, kRate, orders, names, o);
  ASSERT_TRUE(f.has_value()) << f.error().message;
  EXPECT_GT(f->factor, 1.0);
  const std::vector<double> horizons = DriftHorizons(o.horizon_from_s, o.horizon_to_s, o.per_decade);
  double tightest = 0.0;
  for (int order : orders) {
    auto given = PredictDrift(consumer, kRate, horizons, order);
    auto upper = UpperDrift(fitted, kRate, horizons, order, o.confidence);
    auto alt = PredictDrift(alternative.model, kRate, horizons, order);
    ASSERT_TRUE(given && upper && alt);
    for (std::size_t j = 0; j < horizons.size(); ++j) {
      EXPECT_GE(f->factor * given->sigma[j] * (1 + 1e-12), (*upper)[j]) << horizons[j];
      EXPECT_GE(f->factor * given->sigma[j] * (1 + 1e-12), alt->sigma[j]) << horizons[j];
      tightest = std::max({tightest, (*upper)[j] / given->sigma[j], alt->sigma[j] / given->sigma[j]});
    }
  }
  // The bias criterion: a^2 K N bounds the filter's error under the upper model.
  const double gain = 2e-5 / 1e-3;
  auto at_value = BiasErrorVariance(fitted, gain, kRate, o.horizon_to_s);
  ASSERT_TRUE(at_value.has_value());
  EXPECT_GE(f->factor * f->factor * 2e-5 * 1e-3, *at_value);
  if (f->binding_quantity != "bias") {
    EXPECT_NEAR(f->factor, tightest, 1e-12 * tightest);
  } else {
    EXPECT_GE(f->factor, tightest);
    EXPECT_NEAR(f->binding_horizon_s, 1.0 / gain, 1e-9);
  }
}

TEST(UpperDrift, GrowsWithTheConfidenceAndIsTheValueAtOneHalf) {
  NoiseModel m;
  m.white = Parameter{1e-3, 1e-4};
  m.random_walk = Parameter{1e-5, 3e-6};
  const std::vector<double> horizons{1.0, 10.0, 100.0};
  auto value = PredictDrift(m, kRate, horizons, 1);
  auto half = UpperDrift(m, kRate, horizons, 1, 0.5);
  auto p95 = UpperDrift(m, kRate, horizons, 1, 0.95);
  auto p99 = UpperDrift(m, kRate, horizons, 1, 0.99);
  ASSERT_TRUE(value && half && p95 && p99);
  for (std::size_t j = 0; j < horizons.size(); ++j) {
    EXPECT_NEAR((*half)[j], value->sigma[j], 1e-12 * value->sigma[j]);
    EXPECT_GT((*p95)[j], value->sigma[j]);
    EXPECT_GT((*p99)[j], (*p95)[j]);
  }
  // At t = 1 s the white term dominates: Var ~ N^2 t, so the bound is close to
  // N's own: sigma_up/sigma ~ exp(z s) with s^2 = ln(1 + 0.1^2) (z = 2.326 at 0.99).
  const double white_share = 1e-6 / (1e-6 + 1e-10 / 3.0);
  EXPECT_NEAR((*p99)[0] / value->sigma[0], std::exp(2.3263478740 * std::sqrt(std::log1p(0.01)) * white_share), 1e-3);
}

TEST(ParseHorizon, TakesFromColonToAndRefusesTheRest) {
  InflationOptions o;
  ASSERT_TRUE(ParseHorizon("0.5:3600", o).has_value());
  EXPECT_DOUBLE_EQ(o.horizon_from_s, 0.5);
  EXPECT_DOUBLE_EQ(o.horizon_to_s, 3600.0);
  for (const char* bad : {"", "600", "10:1", "0:10", "-1:10", "1:inf", "1:nan", "a:b", "1:10:100", "1:10 "})
    EXPECT_FALSE(ParseHorizon(bad, o).has_value()) << bad;
}

TEST(ParseInflation, TakesAutoNoneOrAPositiveFactor) {
  ExportOptions o;
  ASSERT_TRUE(ParseInflation("auto", o).has_value());
  EXPECT_EQ(o.inflation_mode, InflationMode::kAuto);
  ASSERT_TRUE(ParseInflation("2.5", o).has_value());
  EXPECT_EQ(o.inflation_mode, InflationMode::kFactor);
  EXPECT_DOUBLE_EQ(o.inflation_factor, 2.5);
  ASSERT_TRUE(ParseInflation("none", o).has_value());
  EXPECT_EQ(o.inflation_mode, InflationMode::kNone);
  for (const char* bad : {"", "0", "-2", "nan", "inf", "2x", "Auto", "1e7"})
    EXPECT_FALSE(ParseInflation(bad, o).has_value()) << bad;
}

}  // namespace
}  // namespace sn
