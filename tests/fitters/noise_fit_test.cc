// Tests of FitNoiseModel (fitters/noise_fit.h): model selection on composite
// simulated records, identifiability flags, the IEEE-952 read-off figures, the
// PSD fit and its agreement, the bootstrap, failure reporting.
#include "fitters/noise_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/welch_psd.h"
#include "lib/noise_theory.h"
#include "lib/simulator.h"
#include "lib/units.h"

namespace sn {
namespace {

constexpr double kRate = 100.0;

std::vector<double> Simulate(const NoiseModel& model, long long n, std::uint64_t seed) {
  SimulatorOptions options;
  options.sample_rate_hz = kRate;
  options.seed = seed;
  options.flicker_max_time_s = 10.0 * static_cast<double>(n) / kRate;
  auto sim = ChannelSimulator::Create(model, options);
  EXPECT_TRUE(sim.has_value());
  std::vector<double> y(static_cast<std::size_t>(n));
  if (sim) sim->Generate(y);
  return y;
}

AllanCurve Curve(std::span<const double> y) {
  auto curve = ComputeAllanCurve(y, kRate, AllanOptions{});
  EXPECT_TRUE(curve.has_value()) << (curve ? "" : curve.error().message);
  return *curve;
}

// Composite cases, each term dominating its own tau range.
struct CompositeCase {
  std::string spec;
  NoiseModel model;
  long long samples;
};

std::vector<CompositeCase> CompositeCases() {
  std::vector<CompositeCase> cases;
  NoiseModel a;  // white to ~5 s, GM hump at ~20 s, random walk from ~300 s
  a.white = Parameter{1e-3};
  a.gauss_markov.push_back({Parameter{5e-4}, Parameter{10.0}, true});
  a.random_walk = Parameter{2e-5};
  cases.push_back({"white+gm+random_walk", a, 2500000});
  NoiseModel b;  // two GMs two decades apart
  b.white = Parameter{1e-3};
  b.gauss_markov.push_back({Parameter{2e-3}, Parameter{1.0}, true});
  b.gauss_markov.push_back({Parameter{1e-3}, Parameter{100.0}, true});
  cases.push_back({"white+gm+gm", b, 3000000});
  NoiseModel c;  // quantization below 0.1 s, white, flicker floor from ~100 s
  c.quantization = Parameter{1.8e-4};
  c.white = Parameter{1e-3};
  c.bias_instability = Parameter{1.5e-4};
  cases.push_back({"quantization+white+bias_instability", c, 1000000});
  return cases;
}

TEST(ModelSelection, PicksTheTrueTermsOfCompositeRecords) {
  // The target is >= 9 of 10 seeds (bench/fit_bench.cc measures 10); ctest runs 3 seeds per case
  // (>= 2 of 3: under a 90 % rate that fails with probability 3 %), the
  // benchmark runs the full study (10/10, 10/10, 9/10 measured).
  for (const CompositeCase& c : CompositeCases()) {
    SCOPED_TRACE(c.spec);
    int right = 0;
    for (std::uint64_t seed = 101; seed <= 103; ++seed) {
      const auto y = Simulate(c.model, c.samples, seed);
      auto fit = FitNoiseModel(Curve(y), nullptr, FitOptions{});
      ASSERT_TRUE(fit.has_value()) << fit.error().message;
      EXPECT_TRUE(fit->usable) << fit->message;
      right += fit->spec.ToString() == c.spec;
      // The candidates are listed with their criterion, and the winner says why it won.
      EXPECT_GE(fit->candidates.size(), 6u);
      EXPECT_NE(fit->selection_reason.find(fit->spec.ToString()), std::string::npos);
      int selected = 0;
      for (const Candidate& k : fit->candidates) selected += k.note == "selected";
      EXPECT_GE(selected, 1);
    }
    EXPECT_GE(right, 2);
  }
}

TEST(ModelSelection, TrueParametersFallInsideTheBootstrapIntervals) {
  // One composite record, the fitted spec given, B = 40: every true parameter
  // inside its 95 % bootstrap interval (chance of one miss among 5 ~ 20 %, so
  // the interval is widened by the spread of its own end points, ~1/sqrt(B)).
  const CompositeCase c = CompositeCases()[0];
  const auto y = Simulate(c.model, 1000000, 7);
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec(c.spec);
  options.bootstrap = 40;
  auto fit = FitNoiseModel(Curve(y), nullptr, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  ASSERT_EQ(fit->bootstrap.size(), 4u);
  const double truth[] = {1e-3, 5e-4, 10.0, 2e-5};  // layout order: N, sigma, T, K
  for (std::size_t i = 0; i < 4; ++i) {
    const BootstrapInterval& b = fit->bootstrap[i];
    SCOPED_TRACE(b.name);
    EXPECT_GE(b.replicates, 36);
    const double slack = 0.3 * (b.high - b.low);
    EXPECT_GE(truth[i], b.low - slack);
    EXPECT_LE(truth[i], b.high + slack);
    EXPECT_GT(b.stddev, 0.0);
  }
}

TEST(Identifiability, FlagsAGaussMarkovLongerThanAThirdOfTheRecord) {
  // docs/theory.md, "Likelihood refinement and achievable accuracy": at L = 4T sigma and T are not separable, K_eq =
  // sigma sqrt(2/T) is (AV-WLS q95 3.8 %; 10 % here for one seed and a shorter record).
  NoiseModel model;
  model.white = Parameter{1e-2};
  model.gauss_markov.push_back({Parameter{0.1}, Parameter{100.0}, true});
  const auto y = Simulate(model, 40000, 3);  // 400 s = 4 T
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  auto fit = FitNoiseModel(Curve(y), nullptr, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  ASSERT_EQ(fit->model.gauss_markov.size(), 1u);
  const double t = fit->model.gauss_markov[0].correlation_time_s.value;
  if (t > 400.0 / 3.0) {
    EXPECT_FALSE(fit->model.gauss_markov[0].identifiable);
    EXPECT_TRUE(fit->gauss_markov[0].random_walk_like);
    EXPECT_NE(fit->message.find("not identifiable"), std::string::npos);
  }
  const double k_eq = 0.1 * std::sqrt(2.0 / 100.0);
  EXPECT_NEAR(fit->gauss_markov[0].random_walk_equivalent.value / k_eq, 1.0, 0.10);
  EXPECT_TRUE(fit->gauss_markov[0].random_walk_equivalent.has_stderr());
}

TEST(Identifiability, FlagsAGaussMarkovOfAFewSamplesAsWhiteLike) {
  NoiseModel model;
  model.white = Parameter{1e-3};
  model.gauss_markov.push_back({Parameter{2e-2}, Parameter{0.03}, true});  // 3 samples
  const auto y = Simulate(model, 200000, 4);
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  auto fit = FitNoiseModel(Curve(y), nullptr, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  EXPECT_TRUE(fit->gauss_markov[0].white_like);
  EXPECT_FALSE(fit->model.gauss_markov[0].identifiable);
  // White equivalent N_eq^2 = 2 sigma^2 T (docs/theory.md, Conventions) plus the white term: the total
  // white level N^2 + N_eq^2 is what the curve determines.
  const double total = std::hypot(fit->model.white->value, fit->gauss_markov[0].white_equivalent.value);
  EXPECT_NEAR(total / std::hypot(1e-3, 2e-2 * std::sqrt(0.06)), 1.0, 0.03);
}

TEST(ClassicalFigures, ReadTheIeeeLinesOffATheoreticalCurve) {
  // White N = 1e-3, flicker B = 1e-4 (floor from ~230 s to ~13000 s), random walk
  // K = 1e-6 beyond: the -1/2 line at small tau gives N, the +1/2 line at large tau
  // gives K, the minimum / 0.664 gives B, a little high by design (the read-off
  // attributes the sum of the terms at the minimum to bias instability alone).
  NoiseModel model;
  model.white = Parameter{1e-3};
  model.random_walk = Parameter{1e-6};
  model.bias_instability = Parameter{1e-4};
  AllanCurve curve;
  curve.sample_period_s = 0.01;
  curve.samples = 1LL << 30;
  for (long long m = 1; m <= curve.samples / 4; m *= 2) {
    curve.m.push_back(m);
    curve.tau_s.push_back(m * 0.01);
    curve.deviation.push_back(std::sqrt(theory::ModelAllanVariance(model, m, 0.01)));
  }
  const ClassicalFigures f = ReadClassicalFigures(curve);
  ASSERT_TRUE(f.white_density && f.random_walk && f.bias_instability);
  EXPECT_NEAR(*f.white_density / 1e-3, 1.0, 0.01);  // white's share at tau <= 1 s is > 99.9 %
  EXPECT_NEAR(*f.random_walk / 1e-6, 1.0, 0.05);    // RW's share at the last octaves is > 95 %
  // At the minimum (~1700 s) white and RW add ~25 % to the floor's AV: B high by ~12 %.
  EXPECT_GT(*f.bias_instability / 1e-4, 1.0);
  EXPECT_LT(*f.bias_instability / 1e-4, 1.25);
  EXPECT_GT(f.bias_instability_tau_s, 230.0);
  EXPECT_LT(f.bias_instability_tau_s, 13000.0);
  // Conventional units: ARW [deg/sqrt(h)] = 60 x N [deg/sqrt(s)] (docs/theory.md, Conventions).
  const auto conv = ToConventionalUnits(f.white_density, f.bias_instability, f.random_walk, SensorKind::kGyro);
  ASSERT_EQ(conv.size(), 3u);
  EXPECT_EQ(conv[0].unit, "deg/sqrt(h)");
  EXPECT_NEAR(conv[0].value, *f.white_density * 180.0 / M_PI * 60.0, 1e-12);
  const auto acc = ToConventionalUnits(1e-3, 1e-4, std::nullopt, SensorKind::kAccelerometer);
  EXPECT_NEAR(acc[1].value, 1e-3 / 9.80665e-6, 1e-9);  // ug/sqrt(Hz), g = 9.80665
  EXPECT_EQ(acc[2].unit, "ug");
}

TEST(ClassicalFigures, AreAbsentRatherThanNanWhenNoLineFits) {
  AllanCurve curve;
  curve.tau_s = {1.0, 2.0};
  curve.deviation = {1.0, 1.0};  // flat: no -1/2 or +1/2 segment, no interior minimum
  const ClassicalFigures f = ReadClassicalFigures(curve);
  EXPECT_FALSE(f.white_density.has_value());
  EXPECT_FALSE(f.random_walk.has_value());
  EXPECT_FALSE(f.bias_instability.has_value());
}

TEST(PsdFit, AgreesWithTheAllanFitWhenTheModelIsRight) {
  NoiseModel model;
  model.white = Parameter{1e-3};
  model.gauss_markov.push_back({Parameter{5e-4}, Parameter{10.0}, true});
  const auto y = Simulate(model, 1000000, 8);
  auto psd = ComputeWelchPsd(y, kRate, WelchOptions{});
  ASSERT_TRUE(psd.has_value()) << psd.error().message;
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  auto fit = FitNoiseModel(Curve(y), &*psd, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  ASSERT_TRUE(fit->psd.performed) << fit->psd.summary;
  EXPECT_TRUE(fit->psd.usable) << fit->psd.termination;
  EXPECT_TRUE(fit->psd.agree) << fit->psd.summary;
  ASSERT_EQ(fit->psd.parameters.size(), 3u);
  EXPECT_NEAR(fit->psd.model.white->value / 1e-3, 1.0, 0.01);
}

TEST(PsdFit, SaysSoWhenTheFitsDisagree) {
  // White + strong random walk fitted as white only: the Allan fit's N is pulled up by
  // the random walk at long taus, the PSD fit's N is set by the many high-frequency bins.
  NoiseModel model;
  model.white = Parameter{1e-3};
  model.random_walk = Parameter{1e-4};
  const auto y = Simulate(model, 500000, 9);
  auto psd = ComputeWelchPsd(y, kRate, WelchOptions{});
  ASSERT_TRUE(psd.has_value());
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white");
  // The plain EDF weighting: with the model discrepancy the Allan fit of the
  // wrong model is no longer pulled up by the long taus.
  options.model_discrepancy = false;
  auto fit = FitNoiseModel(Curve(y), &*psd, options);
  ASSERT_TRUE(fit.has_value());
  ASSERT_TRUE(fit->psd.performed);
  EXPECT_FALSE(fit->psd.agree);
  EXPECT_NE(fit->psd.summary.find("disagree"), std::string::npos);
  EXPECT_NE(fit->message.find("disagree"), std::string::npos);
}

TEST(NoiseFit, AnUnsupportedTermMakesTheFitUnusableWithoutNan) {
  NoiseModel model;
  model.white = Parameter{1e-3};
  const auto y = Simulate(model, 200000, 10);
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+rate_ramp");
  auto fit = FitNoiseModel(Curve(y), nullptr, options);
  ASSERT_TRUE(fit.has_value());
  EXPECT_FALSE(fit->usable);
  EXPECT_NE(fit->message.find("rate_ramp.r ended at its lower bound"), std::string::npos);
  EXPECT_TRUE(std::isfinite(fit->model.rate_ramp->value));
  EXPECT_TRUE(std::isfinite(fit->model.white->value));
}

TEST(NoiseFit, ValidatesItsOptions) {
  FitOptions options;
  options.auto_select = false;
  EXPECT_EQ(FitNoiseModel(AllanCurve{}, nullptr, options).error().code, ErrorCode::kUsage);
  options.auto_select = true;
  options.max_gauss_markov = 4;
  auto r = FitNoiseModel(AllanCurve{}, nullptr, options);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("max_gauss_markov = 4"), std::string::npos);
  options.max_gauss_markov = 3;
  EXPECT_EQ(FitNoiseModel(AllanCurve{}, nullptr, options).error().code, ErrorCode::kInput);
}

}  // namespace
}  // namespace sn

namespace sn {
namespace {

// The seed paper's sensor over 20 T at the default Welch segment (2^16 samples,
// 655 s): the GM's corner 1/(2 pi T) = 1.6e-5 Hz lies two decades below the
// lowest PSD frequency (1.5e-3 Hz), so the PSD sees only its random-walk part.
// sigma and T are then reported as not identifiable from the PSD and K_eq is
// compared: no false disagreement.
TEST(PsdFit, AGmBelowTheLowestPsdFrequencyIsComparedByItsRandomWalkEquivalent) {
  NoiseModel model;
  model.white = Parameter{0.01};
  model.gauss_markov.push_back({Parameter{0.1}, Parameter{1.0e4}, true});
  const auto y = Simulate(model, 2000000, 21);
  auto psd = ComputeWelchPsd(y, kRate, WelchOptions{});
  ASSERT_TRUE(psd.has_value());
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  auto fit = FitNoiseModel(Curve(y), &*psd, options);
  ASSERT_TRUE(fit.has_value()) << fit.error().message;
  ASSERT_TRUE(fit->psd.performed);
  EXPECT_TRUE(fit->psd.agree) << fit->psd.summary;
  EXPECT_NE(fit->psd.summary.find("not identifiable from the PSD"), std::string::npos) << fit->psd.summary;
  bool keq = false;
  for (const ParameterAgreement& a : fit->psd.parameters) {
    if (a.name == "gauss_markov[0].sigma" || a.name == "gauss_markov[0].tau_c_s") {
      EXPECT_FALSE(a.identifiable);
    }
    if (a.name == "gauss_markov[0].random_walk_equivalent") {
      keq = true;
      // K_eq = sigma sqrt(2/T) = 0.1 * sqrt(2e-4) = 1.414e-3; the Allan fit's within its spread.
      EXPECT_NEAR(a.allan / 1.414e-3, 1.0, 0.3);
    }
  }
  EXPECT_TRUE(keq);
}

}  // namespace
}  // namespace sn
