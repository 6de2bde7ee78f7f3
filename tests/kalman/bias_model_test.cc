#include "lib/kalman/bias_model.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "lib/kalman/bias_filter.h"
#include "lib/flicker_fit.h"
#include "lib/noise_theory.h"
#include "tests/kalman/test_support.h"

namespace sn {
namespace {

using testing::WhiteGm;

// Table 1 of the seed paper (docs/formats.md --preset table1): T = 1e4 s, GM
// variances 0.01 / 0.015 / 0.02 (rad/s)^2, white variance 0.01 (rad/s)^2 per
// 100 Hz sample, i.e. N = 0.1 * sqrt(0.01) = 0.01 rad/s/sqrt(Hz).
NoiseModel Table1Axis(double gm_variance) { return WhiteGm(0.01, std::sqrt(gm_variance), 1.0e4); }

KalmanModelOptions Options(double rate_hz, bool constant = true) {
  KalmanModelOptions o;
  o.sample_rate_hz = rate_hz;
  o.constant_bias_state = constant;
  return o;
}

TEST(KalmanBiasModel, DiscretisesGaussMarkovExactly) {
  const NoiseModel m = WhiteGm(0.02, 0.3, 7.0);
  auto km = BuildKalmanBiasModel(m, Options(50.0, false));
  ASSERT_TRUE(km) << km.error().message;
  ASSERT_EQ(km->size(), 1);
  const double dt = 0.02;
  // seed eq. (1): phi = e^{-dt/T}, Qd = sigma^2 (1 - phi^2); R = N^2/dt.
  EXPECT_DOUBLE_EQ(km->Phi(0, 0), std::exp(-dt / 7.0));
  EXPECT_NEAR(km->Qd(0, 0), 0.09 * (1.0 - std::exp(-2.0 * dt / 7.0)), 1e-15);
  EXPECT_DOUBLE_EQ(km->r, 0.02 * 0.02 / dt);
  EXPECT_DOUBLE_EQ(km->F(0, 0), -1.0 / 7.0);
  EXPECT_DOUBLE_EQ(km->Q(0, 0), 2.0 * 0.09 / 7.0);  // seed eq. (3): 2 beta sigma^2
  EXPECT_DOUBLE_EQ(km->P0(0, 0), 0.09);             // stationary prior
}

TEST(KalmanBiasModel, DiscreteCovarianceMatchesVanLoanIntegral) {
  // Qd = integral_0^dt e^{F s} G Q G^T e^{F^T s} ds, by the trapezoid rule on
  // 2e5 steps (error ~ (dt/T)^2 / n^2, negligible), for GM + random walk + ramp.
  NoiseModel m = WhiteGm(0.01, 0.2, 0.5);
  m.random_walk = Parameter{0.03};
  m.rate_ramp = Parameter{1e-3};
  auto km = BuildKalmanBiasModel(m, Options(10.0));
  ASSERT_TRUE(km) << km.error().message;
  const int n = km->size();
  ASSERT_EQ(n, 4);  // gm, random_walk, constant, ramp_slope
  const double dt = km->dt_s;
  const int steps = 200000;
  Eigen::MatrixXd integral = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i <= steps; ++i) {
    const double s = dt * i / steps;
    // e^{F s} for this F: diagonal exponentials, and the nilpotent ramp block.
    Eigen::MatrixXd e = Eigen::MatrixXd::Identity(n, n);
    for (int d = 0; d < n; ++d) e(d, d) = std::exp(km->F(d, d) * s);
    e(2, 3) = s;
    const Eigen::MatrixXd f = e * km->G * km->Q * km->G.transpose() * e.transpose();
    integral += (i == 0 || i == steps ? 0.5 : 1.0) * f * (dt / steps);
  }
  EXPECT_LT((integral - km->Qd).norm(), 1e-9 * km->Qd.norm());
  EXPECT_DOUBLE_EQ(km->Phi(2, 3), dt);
  EXPECT_DOUBLE_EQ(km->Phi(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(km->Qd(1, 1), 0.03 * 0.03 * dt);
}

TEST(KalmanBiasModel, QuantizationEntersRAsDifferencedAngleVariance) {
  NoiseModel m = WhiteGm(0.01, 0.1, 100.0);
  m.quantization = Parameter{2e-4};
  auto km = BuildKalmanBiasModel(m, Options(100.0));
  ASSERT_TRUE(km);
  // Var((e_k - e_{k-1})/dt) = 2 Q^2/dt^2 for white e of variance Q^2.
  EXPECT_DOUBLE_EQ(km->r_quantization, 2.0 * 4e-8 / 1e-4);
  EXPECT_DOUBLE_EQ(km->r, 0.0001 / 0.01 + 2.0 * 4e-8 / 1e-4);
}

TEST(KalmanBiasModel, RefusesModelsWithoutMeasurementNoise) {
  NoiseModel m;
  m.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.1}, Parameter{10.0}});
  auto km = BuildKalmanBiasModel(m, Options(100.0));
  ASSERT_FALSE(km);
  EXPECT_EQ(km.error().code, ErrorCode::kInput);
  NoiseModel bad = WhiteGm(0.01, -0.1, 10.0);
  EXPECT_FALSE(BuildKalmanBiasModel(bad, Options(100.0)));
  KalmanModelOptions o;  // sample rate 0: from a file, so an input error
  EXPECT_EQ(BuildKalmanBiasModel(WhiteGm(0.01, 0.1, 10.0), o).error().code, ErrorCode::kInput);
}

// docs/theory.md, The Kalman bias estimator: the seed paper's steady-state
// gains for Table 1. Tolerance 1e-4 relative (the issue's); the published
// values have 5 significant digits, so their own rounding is <= 3.5e-5.
TEST(SteadyState, ReproducesSeedPaperGainsForTable1) {
  const double variances[] = {0.01, 0.015, 0.02};
  const double gains[] = {1.4122e-3, 1.7296e-3, 1.9970e-3};
  const double time_constants[] = {7.07, 5.77, 5.00};
  for (int axis = 0; axis < 3; ++axis) {
    auto km = BuildKalmanBiasModel(Table1Axis(variances[axis]), Options(100.0, false));
    ASSERT_TRUE(km);
    EXPECT_NEAR(km->r, 0.01, 1e-15);  // white variance 0.01 per sample
    auto ss = SolveSteadyState(*km);
    ASSERT_TRUE(ss);
    EXPECT_NEAR(ss->bias_gain / gains[axis] - 1.0, 0.0, 1e-4) << "axis " << axis;
    EXPECT_NEAR(ss->time_constant_s / time_constants[axis] - 1.0, 0.0, 1e-3);  // 3 digits published
    // The constant-bias state does not change the steady state (its P -> 0).
    auto with_constant = BuildKalmanBiasModel(Table1Axis(variances[axis]), Options(100.0, true));
    auto ss2 = SolveSteadyState(*with_constant);
    ASSERT_TRUE(ss2);
    EXPECT_NEAR(ss2->bias_gain / ss->bias_gain - 1.0, 0.0, 1e-12);
  }
}

TEST(SteadyState, FilterGainConvergesToTheRiccatiSolution) {
  // The Riccati recursion does not depend on the data: run the filter on zeros
  // long enough (many tau_f = 7 s) and compare its gain with the closed form.
  auto km = BuildKalmanBiasModel(Table1Axis(0.01), Options(100.0, false));
  ASSERT_TRUE(km);
  auto filter = BiasFilter::Create(*km);
  ASSERT_TRUE(filter);
  std::vector<double> zeros(200000, 0.0);
  ASSERT_TRUE(filter->Process(zeros));
  auto ss = SolveSteadyState(*km);
  EXPECT_NEAR(filter->last_bias_gain() / ss->bias_gain - 1.0, 0.0, 1e-12);
  EXPECT_NEAR(filter->last_bias_gain() / 1.4122e-3 - 1.0, 0.0, 1e-4);
}

TEST(SteadyState, DoublingMatchesPlainRiccatiIteration) {
  NoiseModel m = WhiteGm(0.01, 0.05, 2.0);
  m.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.02}, Parameter{50.0}});
  m.random_walk = Parameter{0.002};
  auto km = BuildKalmanBiasModel(m, Options(100.0, false));
  ASSERT_TRUE(km);
  auto ss = SolveSteadyState(*km);
  ASSERT_TRUE(ss) << ss.error().message;
  Eigen::MatrixXd p = km->Qd;
  for (int it = 0; it < 300000; ++it) {  // slowest closed-loop mode ~T/dt = 5e3 steps
    const double s = (km->H * p * km->H.transpose())(0, 0) + km->r;
    const Eigen::VectorXd ph = p * km->H.transpose();
    const Eigen::MatrixXd post = p - ph * ph.transpose() / s;
    p = km->Phi * post * km->Phi.transpose() + km->Qd;
  }
  EXPECT_LT((p - ss->p_prior).norm(), 1e-9 * p.norm());
}

TEST(FlickerFit, ApproximatesThePlateauAndReportsItsWorstError) {
  const double b = 1e-4, tau0 = 0.01;
  auto fit = FitFlickerWithGaussMarkov(b, tau0, 0.1, 1e4);
  ASSERT_TRUE(fit) << fit.error().message;
  EXPECT_GE(fit->sigma.size(), 2u);
  EXPECT_LE(fit->sigma.size(), static_cast<std::size_t>(FlickerFitOptions{}.max_terms));
  // Re-evaluate independently on a finer grid (20 per decade) than the fit's 8.
  const double plateau = 2.0 * std::numbers::ln2 / std::numbers::pi * b * b;
  double worst = 0.0;
  for (double tau = 0.1; tau <= 1e4 * 1.0001; tau *= std::pow(10.0, 0.05)) {
    const auto m = static_cast<long long>(std::llround(tau / tau0));
    double av = 0.0;
    for (std::size_t i = 0; i < fit->sigma.size(); ++i)
      av += theory::GaussMarkovAllanVariance(fit->sigma[i], fit->correlation_time_s[i], m, tau0);
    worst = std::max(worst, std::abs(av / plateau - 1.0));
  }
  // The reported worst error is from the coarser grid: the fine grid may find
  // a little more (the error curve is smooth; 1.5x allows for the grid).
  EXPECT_LE(worst, 1.5 * fit->worst_relative_error + 1e-3);
  EXPECT_LE(fit->worst_relative_error, 0.25);  // 5 decades with <= 4 terms
}

TEST(KalmanBiasModel, ReplacesBiasInstabilityByGaussMarkovStates) {
  NoiseModel m;
  m.white = Parameter{1e-3};
  m.bias_instability = Parameter{1e-4};
  KalmanModelOptions o = Options(100.0);
  EXPECT_EQ(BuildKalmanBiasModel(m, o).error().code, ErrorCode::kInput);  // needs the duration
  o.record_duration_s = 1e5;
  auto km = BuildKalmanBiasModel(m, o);
  ASSERT_TRUE(km) << km.error().message;
  ASSERT_TRUE(km->flicker.has_value());
  EXPECT_EQ(km->size(), static_cast<int>(km->flicker->sigma.size()) + 1);  // + constant
  EXPECT_EQ(km->states.back().kind, BiasStateKind::kConstant);
  EXPECT_LE(km->flicker->tau_max_s, 0.5e5 * 1.0001);
  EXPECT_GE(km->flicker->tau_min_s, 0.01);
}

}  // namespace
}  // namespace sn
