// Tests of the fixed-spec Allan fit (fitters/allan_fit.h, allan_cost.h,
// model_edf.h): derivatives, the EDF at the model, accuracy on simulated
// records with known truth, and failure reporting.
#include "fitters/allan_fit.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <cmath>
#include <memory>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/edf.h"
#include "fitters/allan_cost.h"
#include "fitters/model_edf.h"
#include "lib/noise_theory.h"
#include "lib/simulator.h"
#include "tests/fitters/test_support.h"

namespace sn {
namespace {

using testing::Simulate;

AllanFitData OctaveData(std::span<const double> y, double rate_hz) {
  auto curve = ComputeAllanCurve(y, rate_hz, AllanOptions{});
  EXPECT_TRUE(curve.has_value()) << (curve ? "" : curve.error().message);
  auto data = PrepareAllanFitData(*curve);
  EXPECT_TRUE(data.has_value());
  return *data;
}

// docs/theory.md, "Likelihood refinement and achievable accuracy" model: N = 8.727e-5 rad/s/sqrt(Hz), sigma = 8.727e-5
// rad/s, fs = 100 Hz.
constexpr double kN = 8.727e-5, kSigma = 8.727e-5, kRate = 100.0;

NoiseModel GmWhite(double t_c) {
  NoiseModel model;
  model.white = Parameter{kN};
  model.gauss_markov.push_back({Parameter{kSigma}, Parameter{t_c}, true});
  return model;
}

TEST(AllanCostFunctor, MatchesNumericDifferentiationForEveryTerm) {
  // Every term at once: quantization, white, bias instability, two GMs, random walk, ramp.
  ModelSpec spec{true, true, true, 2, true, true};
  const ParameterLayout layout = ParameterLayout::For(spec);
  NoiseModel truth;
  truth.quantization = Parameter{1e-5};
  truth.white = Parameter{1e-3};
  truth.bias_instability = Parameter{1e-4};
  truth.gauss_markov = {{Parameter{2e-4}, Parameter{0.05}, true}, {Parameter{3e-4}, Parameter{50.0}, true}};
  truth.random_walk = Parameter{1e-5};
  truth.rate_ramp = Parameter{1e-7};
  AllanFitData data;
  data.tau0_s = 0.01;
  data.samples = 1 << 22;
  for (long long m = 1; m <= data.samples / 4; m *= 2) {
    data.m.push_back(m);
    data.av.push_back(1.1 * theory::ModelAllanVariance(truth, m, data.tau0_s));
    data.density_weight.push_back(1.0);
  }
  const std::vector<double> p = layout.FromModel(truth);
  for (bool correlated : {true, false}) {
    auto make = [&] {
      auto f = std::make_unique<AllanCostFunctor>();
      f->layout = layout;
      f->tau0_s = data.tau0_s;
      f->m = data.m;
      f->av_hat = data.av;
      f->weighting = AllanWeighting(data, truth, correlated);
      return f;
    };
    ceres::DynamicAutoDiffCostFunction<AllanCostFunctor, 4> autodiff(make().release());
    ceres::DynamicNumericDiffCostFunction<AllanCostFunctor, ceres::CENTRAL> numeric(make().release());
    for (ceres::DynamicCostFunction* c : std::initializer_list<ceres::DynamicCostFunction*>{&autodiff, &numeric}) {
      c->AddParameterBlock(layout.size);
      c->SetNumResiduals(static_cast<int>(data.m.size()));
    }
    const std::size_t J = data.m.size(), P = static_cast<std::size_t>(layout.size);
    std::vector<double> ra(J), rn(J), ja(J * P), jn(J * P);
    const double* params[] = {p.data()};
    double* jac_a[] = {ja.data()};
    double* jac_n[] = {jn.data()};
    ASSERT_TRUE(autodiff.Evaluate(params, ra.data(), jac_a));
    ASSERT_TRUE(numeric.Evaluate(params, rn.data(), jac_n));
    double scale = 0.0;
    for (double v : ja) scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < J * P; ++i)
      // Central differences with step 1e-6 |log p| are accurate to ~1e-9 relative here;
      // 1e-6 of the Jacobian's scale leaves room for the series/expm1 switch of the GM form.
      EXPECT_NEAR(ja[i], jn[i], 1e-6 * scale) << "residual " << i / P << " parameter " << layout.Name(int(i % P));
  }
}

TEST(ModelEdf, FollowsTheExactGaussianEdfOfGaussMarkovPlusWhite) {
  // The exact Gaussian EDF (docs/theory.md, EDF and confidence intervals, analyzers/edf.h) of GM(T = 200 samples) +
  // white, n = 20000: the local-power-law approximation must be good enough for weights.
  const long long n = 20000;
  const double tau0 = 1.0, t_c = 200.0;
  for (double snr : {0.1, 1.0, 10.0}) {  // sigma^2 T / N^2 in samples, as docs/theory.md's SNR
    NoiseModel model;
    model.white = Parameter{1.0};
    model.gauss_markov.push_back({Parameter{std::sqrt(snr / t_c)}, Parameter{t_c}, true});
    const double s2 = snr / t_c, phi = std::exp(-1.0 / t_c);
    std::vector<double> gamma;
    for (int j = 0; j < 40 * t_c; ++j) gamma.push_back(s2 * std::pow(phi, j) + (j == 0 ? 1.0 : 0.0));
    for (long long m : {1LL, 16LL, 256LL, 2048LL}) {
      auto exact = ExactOverlappingAllanEdf(gamma, m, n);
      ASSERT_TRUE(exact.has_value()) << exact.error().message;
      const double approx = ModelAllanEdf(model, m, tau0, n);
      // 35 %: the EDF only sets weights; a 35 % weight error costs under 5 % efficiency,
      // and docs/theory.md's own Monte-Carlo EDFs scatter by +/-15 %.
      EXPECT_NEAR(approx / *exact, 1.0, 0.35) << "snr " << snr << " m " << m << " exact " << *exact;
    }
  }
}

TEST(ModelEdf, IsExactForPurePowerLaws) {
  NoiseModel white;
  white.white = Parameter{1.0};
  NoiseModel rw;
  rw.random_walk = Parameter{1.0};
  for (long long m : {1LL, 8LL, 512LL}) {
    EXPECT_DOUBLE_EQ(ModelAllanEdf(white, m, 0.01, 100000), WhiteFmEdf(100000, m));
    EXPECT_DOUBLE_EQ(ModelAllanEdf(rw, m, 0.01, 100000), RandomWalkFmEdf(100000, m));
  }
}

// Accuracy on simulated GM + white records: per seed, the
// docs/theory.md, "Likelihood refinement and achievable accuracy" recommended tolerances (~1.3 x the Monte-Carlo q95 of
// a weighted Allan fit): N 1 %, sigma 2 sqrt(T/L), T 4 sqrt(T/L). The many-seed q95 study is bench/fit_bench.cc. T =
// 100 s gives the note's SNR sigma^2 T / N^2 = 100.
void ExpectGmWhiteRecovered(double t_c, double ratio, std::uint64_t first_seed, int seeds) {
  const long long n = static_cast<long long>(ratio * t_c * kRate);
  const double root = std::sqrt(1.0 / ratio);
  for (std::uint64_t seed = first_seed; seed < first_seed + seeds; ++seed) {
    SCOPED_TRACE(seed);
    const auto y = Simulate(GmWhite(t_c), n, kRate, seed);
    const AllanFitData data = OctaveData(y, kRate);
    const ModelSpec spec{.white = true, .gauss_markov_count = 1};
    auto fit = FitAllanSpec(data, spec, DefaultStarts(data, spec));
    ASSERT_TRUE(fit.has_value()) << fit.error().message;
    EXPECT_TRUE(fit->converged) << fit->termination;
    const GaussMarkovTerm& gm = fit->model.gauss_markov[0];
    EXPECT_NEAR(fit->model.white->value / kN, 1.0, 0.01);
    EXPECT_NEAR(gm.sigma.value / kSigma, 1.0, 2.0 * root) << "T " << gm.correlation_time_s.value;
    EXPECT_NEAR(gm.correlation_time_s.value / t_c, 1.0, 4.0 * root);
    EXPECT_TRUE(fit->model.white->has_stderr() && gm.sigma.has_stderr() && gm.correlation_time_s.has_stderr());
  }
}

TEST(AllanFit, RecoversGaussMarkovPlusWhiteAt100CorrelationTimes) { ExpectGmWhiteRecovered(100.0, 100.0, 1, 4); }

TEST(AllanFit, RecoversGaussMarkovPlusWhiteAt300CorrelationTimes) { ExpectGmWhiteRecovered(100.0, 300.0, 11, 3); }

TEST(AllanFit, ReportsATermTheDataDoNotSupportAtItsLowerBound) {
  NoiseModel white;
  white.white = Parameter{kN};
  const auto y = Simulate(white, 200000, kRate, 5);
  const AllanFitData data = OctaveData(y, kRate);
  const ModelSpec spec{.white = true, .random_walk = true};
  auto fit = FitAllanSpec(data, spec, DefaultStarts(data, spec));
  ASSERT_TRUE(fit.has_value());
  // No random walk in the data: K runs to the floor of its bound, and says so.
  ASSERT_EQ(fit->at_lower_bound.size(), 1u);
  EXPECT_EQ(fit->at_lower_bound[0], "random_walk.density");
  EXPECT_TRUE(std::isfinite(fit->model.random_walk->value));
  EXPECT_NEAR(fit->model.white->value / kN, 1.0, 0.01);
}

TEST(AllanFit, ReportsNonConvergence) {
  const auto y = Simulate(GmWhite(20.0), 200000, kRate, 6);
  const AllanFitData data = OctaveData(y, kRate);
  AllanFitOptions options;
  options.max_iterations = 1;
  options.reweight_passes = 1;
  options.start_passes = 1;
  const ModelSpec spec{.white = true, .gauss_markov_count = 1};
  auto fit = FitAllanSpec(data, spec, DefaultStarts(data, spec, 1), options);
  ASSERT_TRUE(fit.has_value());
  EXPECT_FALSE(fit->converged);
  EXPECT_EQ(fit->termination, "NO_CONVERGENCE");
  for (double v : fit->log_params) EXPECT_TRUE(std::isfinite(v));
}

TEST(AllanFit, RejectsAnUnusableCurve) {
  AllanCurve curve;
  curve.sample_period_s = 0.01;
  curve.samples = 1000;
  curve.m = {1, 2};
  curve.tau_s = {0.01, 0.02};
  curve.deviation = {1.0, 0.7};
  auto data = PrepareAllanFitData(curve);
  ASSERT_FALSE(data.has_value());
  EXPECT_EQ(data.error().code, ErrorCode::kInput);
  curve.sample_period_s = 0.0;
  EXPECT_NE(PrepareAllanFitData(curve).error().message.find("sample_period_s"), std::string::npos);
}

}  // namespace
}  // namespace sn
