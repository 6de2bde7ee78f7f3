#include "lib/kalman/bias_filter.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "lib/kalman/consistency.h"
#include "tests/kalman/test_support.h"

namespace sn {
namespace {

using testing::Simulate;
using testing::WhiteGm;

// Textbook Kalman filter with dense Eigen matrices, the reference for the
// fast paths (docs/theory.md, The Kalman bias estimator equations, no shortcuts).
struct Reference {
  std::vector<double> bias, var, nu;
  std::vector<Eigen::VectorXd> x_plus;
  std::vector<Eigen::MatrixXd> p_plus;
};

Reference RunReference(const KalmanBiasModel& m, const std::vector<double>& y) {
  Reference r;
  Eigen::VectorXd x = m.x0;
  Eigen::MatrixXd p = m.P0;  // P-_0
  for (std::size_t k = 0; k < y.size(); ++k) {
    if (k > 0) {
      x = m.Phi * x;
      p = m.Phi * p * m.Phi.transpose() + m.Qd;
    }
    const double s = (m.H * p * m.H.transpose())(0, 0) + m.r;
    const Eigen::VectorXd gain = p * m.H.transpose() / s;
    const double nu = y[k] - (m.H * x)(0, 0);
    x += gain * nu;
    p -= gain * s * gain.transpose();
    r.bias.push_back((m.H * x)(0, 0));
    r.var.push_back((m.H * p * m.H.transpose())(0, 0));
    r.nu.push_back(nu / std::sqrt(s));
    r.x_plus.push_back(x);
    r.p_plus.push_back(p);
  }
  return r;
}

BiasFilterOutputs Outputs(std::span<double> bias, std::span<double> variance = {}) {
  BiasFilterOutputs o;
  o.bias = bias;
  o.bias_variance = variance;
  return o;
}

KalmanBiasModel Build(const NoiseModel& nm, double rate, bool constant) {
  KalmanModelOptions o;
  o.sample_rate_hz = rate;
  o.constant_bias_state = constant;
  auto km = BuildKalmanBiasModel(nm, o);
  EXPECT_TRUE(km) << km.error().message;
  return *km;
}

void ExpectMatchesReference(const KalmanBiasModel& km, const std::vector<double>& y, double tol) {
  auto f = BiasFilter::Create(km);
  ASSERT_TRUE(f);
  const std::size_t n = y.size();
  std::vector<double> b(n), c(n), nu(n), v(n);
  ASSERT_TRUE(f->Process(y, {b, c, nu, v}));
  const Reference r = RunReference(km, y);
  double worst_b = 0.0, worst_nu = 0.0, worst_v = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    worst_b = std::max(worst_b, std::abs(b[k] - r.bias[k]) / std::sqrt(r.var[k]));
    worst_nu = std::max(worst_nu, std::abs(nu[k] - r.nu[k]));
    worst_v = std::max(worst_v, std::abs(v[k] / r.var[k] - 1.0));
    ASSERT_DOUBLE_EQ(c[k], y[k] - b[k]);
  }
  // Same equations in a different order: differences are rounding, amplified
  // by the diffuse prior's 1e6 dynamic range (hence tol, stated per call).
  EXPECT_LT(worst_b, tol);
  EXPECT_LT(worst_nu, tol);
  EXPECT_LT(worst_v, tol);
}

TEST(BiasFilter, OneStateFastPathMatchesTextbookFilter) {
  const NoiseModel nm = WhiteGm(0.01, 0.1, 20.0);
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 11, 50000, y, truth);  // 50000 >> convergence (~3000 steps): exercises the constant-gain loop
  ExpectMatchesReference(Build(nm, 100.0, false), y, 1e-10);
}

TEST(BiasFilter, TwoStateFastPathMatchesTextbookFilter) {
  NoiseModel nm = WhiteGm(0.01, 0.1, 20.0, /*bias=*/0.5);
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 12, 20000, y, truth);
  ExpectMatchesReference(Build(nm, 100.0, true), y, 1e-8);
}

TEST(BiasFilter, GenericPathMatchesTextbookFilter) {
  NoiseModel nm = WhiteGm(0.01, 0.1, 20.0, 0.5);
  nm.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.05}, Parameter{2.0}});
  nm.random_walk = Parameter{0.001};
  nm.quantization = Parameter{1e-5};
  nm.rate_ramp = Parameter{1e-4};
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 13, 20000, y, truth);
  const KalmanBiasModel km = Build(nm, 100.0, true);
  ASSERT_EQ(km.size(), 5);
  ExpectMatchesReference(km, y, 1e-7);
}

TEST(BiasFilter, GenericPathReachesItsSteadyStateAndStillMatches) {
  // GM + GM + random walk: the walk's diffuse start stands for the constant bias
  // (no separate state), so the Riccati recursion converges (a few thousand
  // steps here) and the constant-gain loop runs for most of the 60000 samples.
  NoiseModel nm = WhiteGm(0.01, 0.1, 5.0, 0.5);
  nm.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.05}, Parameter{0.5}});
  nm.random_walk = Parameter{0.002};
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 14, 60000, y, truth);
  const KalmanBiasModel km = Build(nm, 100.0, true);
  ASSERT_EQ(km.size(), 3);
  EXPECT_TRUE(km.states.back().diffuse);
  ExpectMatchesReference(km, y, 1e-8);
}

TEST(BiasFilter, ProfiledConstantMatchesTheTextbookFilterStateAndCovariance) {
  // GM + GM + constant bias: the constant is profiled out (augmented filter,
  // de Jong 1991), the GM filter reaches its steady state and runs at constant
  // gain; outputs, the final full state and covariance must be the textbook
  // filter's (which carries the constant with its finite diffuse prior).
  NoiseModel nm = WhiteGm(0.01, 0.1, 5.0, 0.5);
  nm.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.05}, Parameter{0.5}});
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 15, 60000, y, truth);
  const KalmanBiasModel km = Build(nm, 100.0, true);
  ASSERT_EQ(km.size(), 3);
  ASSERT_EQ(km.states.back().kind, BiasStateKind::kConstant);
  ExpectMatchesReference(km, y, 1e-8);
  auto f = BiasFilter::Create(km);
  ASSERT_TRUE(f);
  ASSERT_TRUE(f->Process(y));
  const Reference r = RunReference(km, y);
  const Eigen::VectorXd x = f->state();
  const Eigen::MatrixXd p = f->covariance();
  ASSERT_EQ(x.size(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(x(i), r.x_plus.back()(i), 1e-8 * std::sqrt(r.p_plus.back()(i, i))) << i;
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p(i, j), r.p_plus.back()(i, j), 1e-7 * std::sqrt(r.p_plus.back()(i, i) * r.p_plus.back()(j, j)))
          << i << "," << j;
  }
}

TEST(BiasFilter, ChunkedProcessingEqualsOnePass) {
  const NoiseModel nm = WhiteGm(0.01, 0.1, 20.0, 0.2);
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 14, 30000, y, truth);
  for (bool constant : {false, true}) {
    const KalmanBiasModel km = Build(nm, 100.0, constant);
    auto one = BiasFilter::Create(km);
    auto chunked = BiasFilter::Create(km);
    std::vector<double> b1(y.size()), b2(y.size());
    ASSERT_TRUE(one->Process(y, Outputs(b1)));
    for (std::size_t start = 0; start < y.size(); start += 777) {
      const std::size_t len = std::min<std::size_t>(777, y.size() - start);
      ASSERT_TRUE(chunked->Process(std::span<const double>(y).subspan(start, len),
                                   Outputs(std::span<double>(b2).subspan(start, len))));
    }
    for (std::size_t k = 0; k < y.size(); ++k) ASSERT_EQ(b1[k], b2[k]) << k;
    EXPECT_EQ(chunked->samples(), static_cast<long long>(y.size()));
  }
}

TEST(BiasFilter, ReportsNonFiniteSampleAndBadBuffers) {
  const KalmanBiasModel km = Build(WhiteGm(0.01, 0.1, 20.0), 100.0, true);
  auto f = BiasFilter::Create(km);
  std::vector<double> y(100, 0.0);
  y[42] = std::nan("");
  auto st = f->Process(y);
  ASSERT_FALSE(st);
  EXPECT_EQ(st.error().code, ErrorCode::kInput);
  EXPECT_NE(st.error().message.find("sample 42"), std::string::npos) << st.error().message;
  auto g = BiasFilter::Create(km);
  std::vector<double> small(10);
  EXPECT_EQ(g->Process(std::vector<double>(100, 0.0), Outputs(small)).error().code, ErrorCode::kUsage);
}

TEST(BiasFilter, EstimatesTrueBiasConsistently) {
  // Filter with the true model on a simulated GM record: NEES consistent with
  // 1 within its chi-square 99.9 % band at n_eff = n tau0/(2 tau_f).
  const NoiseModel nm = WhiteGm(0.01, 0.05, 5.0, 0.3);
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 15, 400000, y, truth);
  for (double& t : truth) t += 0.3;  // the constant bias is part of what b_hat estimates
  const KalmanBiasModel km = Build(nm, 100.0, true);
  auto f = BiasFilter::Create(km);
  std::vector<double> b(y.size()), v(y.size());
  ASSERT_TRUE(f->Process(y, Outputs(b, v)));
  auto ss = SolveSteadyState(km);
  auto cmp = CompareWithTruth(std::span<const double>(b).subspan(1000), std::span<const double>(v).subspan(1000),
                              std::span<const double>(truth).subspan(1000), km.dt_s, ss->time_constant_s, 0.999);
  ASSERT_TRUE(cmp);
  EXPECT_TRUE(cmp->inside()) << cmp->nees_mean << " [" << cmp->interval.lower << ", " << cmp->interval.upper << "]";
  EXPECT_NEAR(cmp->bias_rmse / std::sqrt(ss->bias_variance), 1.0, 0.1);  // ~1/sqrt(2 n_eff) = 0.8 % sd
}

TEST(Smoother, MatchesTextbookRtsAndBeatsTheFilter) {
  NoiseModel nm = WhiteGm(0.01, 0.05, 5.0, 0.3);
  nm.random_walk = Parameter{0.0005};
  std::vector<double> y, truth;
  Simulate(nm, 100.0, 16, 20000, y, truth);
  const KalmanBiasModel km = Build(nm, 100.0, true);
  const std::size_t n = y.size();
  std::vector<double> sb(n), sv(n);
  ASSERT_TRUE(SmoothBias(km, y, {sb, sv}));
  // Reference RTS over stored textbook filter output [Rauch et al. 1965].
  const Reference r = RunReference(km, y);
  Eigen::VectorXd xs = r.x_plus.back();
  Eigen::MatrixXd ps = r.p_plus.back();
  double worst = 0.0;
  for (std::size_t k = n - 1; k-- > 0;) {
    const Eigen::MatrixXd pm = km.Phi * r.p_plus[k] * km.Phi.transpose() + km.Qd;
    const Eigen::MatrixXd c = r.p_plus[k] * km.Phi.transpose() * pm.inverse();
    xs = r.x_plus[k] + c * (xs - km.Phi * r.x_plus[k]);
    ps = r.p_plus[k] + c * (ps - pm) * c.transpose();
    const double bias = (km.H * xs)(0, 0);
    const double var = (km.H * ps * km.H.transpose())(0, 0);
    worst = std::max(worst, std::abs(sb[k] - bias) / std::sqrt(var));
    ASSERT_NEAR(sv[k] / var, 1.0, 1e-6) << k;
  }
  EXPECT_LT(worst, 1e-6);
  // The smoother uses the future too: its error variance is below the filter's.
  double filter_var = 0.0, smooth_var = 0.0;
  for (std::size_t k = 1000; k < n - 1000; ++k) {
    filter_var += r.var[k];
    smooth_var += sv[k];
  }
  EXPECT_LT(smooth_var, 0.8 * filter_var);
  // A workspace that is too short is refused.
  std::vector<double> ws(SmootherWorkspaceSize(km, n) - 1);
  EXPECT_EQ(SmoothBias(km, y, {sb, sv}, ws).error().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace sn
