// The Cramér-Rao bounds of fitters/cramer_rao.h against independent references:
// the exact Gaussian Fisher information of the differenced record computed here
// from its Toeplitz covariance (1/2 tr(S^-1 dS_a S^-1 dS_b), Porat & Friedlander
// 1986), and closed forms (white noise: var(ln N) = 1/(2n)).
#include "fitters/cramer_rao.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>

namespace sn {
namespace {

// Exact CRB of (ln N, [ln sigma, ln T], [ln K]) for the first difference of n
// samples at fs of white (R = N^2 fs per sample) + an AR(1) GM + a sampled random
// walk: d_k = y_k - y_{k-1}, cov_d(k) = 2 c(k) - c(k-1) - c(k+1) for the
// stationary parts, K^2 tau0 delta_k for the walk.
std::vector<double> ExactRelativeBounds(double fs, long long n, double white, double sigma, double t, double k) {
  const double tau0 = 1.0 / fs;
  const Eigen::Index m = n - 1;
  const bool gm = sigma > 0.0;
  const bool rw = k > 0.0;
  const int p = 1 + (gm ? 2 : 0) + (rw ? 1 : 0);
  const double phi = gm ? std::exp(-tau0 / t) : 0.0;
  // Autocovariance of the difference and its derivatives by lag.
  auto ar = [&](long long lag) { return std::pow(phi, static_cast<double>(std::llabs(lag))); };
  auto diff = [](auto c, long long lag) { return 2.0 * c(lag) - c(lag - 1) - c(lag + 1); };
  std::vector<Eigen::VectorXd> d(static_cast<std::size_t>(p), Eigen::VectorXd::Zero(m));
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m);
  const double r = white * white * fs;
  for (Eigen::Index lag = 0; lag < m; ++lag) {
    const double dw = lag == 0 ? 2.0 : (lag == 1 ? -1.0 : 0.0);
    c[lag] += r * dw;
    d[0][lag] = 2.0 * r * dw;
    int next = 1;
    if (gm) {
      const double s2 = sigma * sigma;
      c[lag] += s2 * diff(ar, lag);
      d[next++][lag] = 2.0 * s2 * diff(ar, lag);
      // d phi^|l| / d ln T = |l| phi^|l| tau0 / T.
      auto dar = [&](long long l) { return static_cast<double>(std::llabs(l)) * ar(l) * tau0 / t; };
      d[next++][lag] = s2 * diff(dar, lag);
    }
    if (rw) {
      const double q = k * k * tau0;
      c[lag] += lag == 0 ? q : 0.0;
      d[next++][lag] = lag == 0 ? 2.0 * q : 0.0;
    }
  }
  auto toeplitz = [&](const Eigen::VectorXd& v) {
    Eigen::MatrixXd s(m, m);
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j) s(i, j) = v[std::abs(i - j)];
    return s;
  };
  const Eigen::LLT<Eigen::MatrixXd> llt(toeplitz(c));
  std::vector<Eigen::MatrixXd> a;
  for (const Eigen::VectorXd& v : d) a.push_back(llt.solve(toeplitz(v)));
  Eigen::MatrixXd info(p, p);
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < p; ++j) info(i, j) = 0.5 * (a[i].cwiseProduct(a[j].transpose())).sum();
  const Eigen::MatrixXd cov = info.inverse();
  std::vector<double> out;
  for (int i = 0; i < p; ++i) out.push_back(std::sqrt(cov(i, i)));
  return out;
}

NoiseModel Model(double white, double sigma, double t, double k) {
  NoiseModel m;
  m.white = Parameter{white};
  if (sigma > 0.0) m.gauss_markov.push_back(GaussMarkovTerm{Parameter{sigma}, Parameter{t}, true});
  if (k > 0.0) m.random_walk = Parameter{k};
  return m;
}

TEST(CramerRao, WhiteNoiseIsTheClosedForm) {
  // n samples, one difference: var(ln N) = 1/(2 (n-1)) to O(1/n^2).
  for (long long n : {1000LL, 100000LL, 100000000LL}) {
    auto rel = RelativeBounds(Model(1e-3, 0, 0, 0), RecordShape::Contiguous(100.0, n));
    ASSERT_TRUE(rel.has_value()) << rel.error().message;
    EXPECT_NEAR((*rel)[0] * std::sqrt(2.0 * static_cast<double>(n)), 1.0, 2e-3) << n;
  }
}

// The Whittle bound against the exact Gaussian one. The Whittle information
// treats the periodogram ordinates as independent; at 20 T only a few lie below
// the GM corner, where leakage correlates them: the difference measured here is
// the approximation's error at the shortest records the pipeline fits. It errs
// on the safe side (a larger bound): at 45 T with a random walk the record does
// not determine, sigma's bound is 14.5 % above the exact one.
struct ExactCase {
  const char* name;
  double fs;
  long long n;
  double white, sigma, t, k;
  double tolerance;  // largest relative difference of any bound
};

class CramerRaoExact : public ::testing::TestWithParam<ExactCase> {};

TEST_P(CramerRaoExact, WhittleMatchesTheExactGaussianBound) {
  const ExactCase& c = GetParam();
  const std::vector<double> exact = ExactRelativeBounds(c.fs, c.n, c.white, c.sigma, c.t, c.k);
  auto whittle = RelativeBounds(Model(c.white, c.sigma, c.t, c.k), RecordShape::Contiguous(c.fs, c.n));
  ASSERT_TRUE(whittle.has_value()) << whittle.error().message;
  ASSERT_EQ(whittle->size(), exact.size());
  // Where the record determines a parameter the two bounds agree to the
  // tolerance; where it does not, both say so (the bounds themselves then
  // differ: Whittle ignores the leakage between the few informative ordinates).
  for (std::size_t i = 0; i < exact.size(); ++i) {
    if (exact[i] <= kDeterminedRelativeBound)
      EXPECT_NEAR((*whittle)[i] / exact[i], 1.0, c.tolerance) << c.name << " parameter " << i;
    else
      EXPECT_GT((*whittle)[i], kDeterminedRelativeBound) << c.name << " parameter " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, CramerRaoExact,
                         ::testing::Values(ExactCase{"white+gm, L = 20 T", 1.0, 600, 1.0, 1.0, 30.0, 0.0, 0.10},
                                           ExactCase{"white+gm, L = 200 T", 1.0, 1000, 1.0, 1.0, 5.0, 0.0, 0.05},
                                           ExactCase{"white+random walk", 1.0, 800, 1.0, 0.0, 0.0, 0.05, 0.05},
                                           ExactCase{"white+gm+random walk, K not determined", 1.0, 900, 1.0, 1.0, 20.0,
                                                     0.03, 0.16},
                                           ExactCase{"white+gm+random walk", 1.0, 900, 1.0, 1.0, 20.0, 0.1, 0.10}),
                         [](const auto& info) {
                           std::string s = info.param.name;
                           for (char& ch : s)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

TEST(CramerRao, ARateRandomWalkCrossingOverAt1000sIsKnownTo35PercentFrom3Hours) {
  // White + random walk whose Allan lines cross at 1000 s (N^2/tau = K^2 tau/3):
  // the exact Gaussian bound of K is ~35 % from 3 h and ~12 % from 24 h at
  // 100 Hz (the figures of the issue that asked for the bound, computed there
  // independently with the exact REML likelihood).
  const double n = 1e-3;
  const double k = std::sqrt(3.0) * n / 1000.0;
  NoiseModel m = Model(n, 0, 0, k);
  auto r3 = CramerRaoBounds(m, RecordShape::Contiguous(100.0, 3 * 3600 * 100));
  auto r24 = CramerRaoBounds(m, RecordShape::Contiguous(100.0, 24 * 3600 * 100));
  ASSERT_TRUE(r3.has_value() && r24.has_value());
  const ParameterBound* k3 = r3->Find("random_walk.density");
  const ParameterBound* k24 = r24->Find("random_walk.density");
  ASSERT_TRUE(k3 && k24);
  EXPECT_NEAR(k3->relative(), 0.35, 0.035);
  EXPECT_NEAR(k24->relative(), 0.12, 0.012);
  EXPECT_FALSE(k3->determined());
  EXPECT_TRUE(k24->determined());
  // The advice is one contiguous record that reaches 10 %: longer than 24 h.
  EXPECT_GT(k3->length_for_advised_s, 24 * 3600.0);
  auto at_advice =
      RelativeBounds(m, RecordShape::Contiguous(100.0, static_cast<long long>(k3->length_for_advised_s * 100.0)));
  ASSERT_TRUE(at_advice.has_value());
  EXPECT_NEAR((*at_advice)[1], kAdvisedRelativeBound, 1e-3);
}

TEST(CramerRao, SegmentsAddTheirInformation) {
  // Two halves know less than the whole about a long correlation time (each
  // piece has its own bias) and about as much about white noise.
  NoiseModel m = Model(1e-3, 3e-4, 100.0, 0);
  auto whole = RelativeBounds(m, RecordShape::Contiguous(100.0, 2'000'000));
  auto halves = RelativeBounds(m, RecordShape{100.0, {1'000'000, 1'000'000}});
  ASSERT_TRUE(whole.has_value() && halves.has_value());
  EXPECT_NEAR((*halves)[0] / (*whole)[0], 1.0, 1e-3);
  EXPECT_GT((*halves)[2], (*whole)[2]);
  EXPECT_LT((*halves)[2], 1.2 * (*whole)[2]);
}

TEST(CramerRao, AToneAndARampHaveTheirClosedForms) {
  NoiseModel m = Model(1e-3, 0, 0, 0);
  m.sinusoids.push_back(SinusoidTerm{Parameter{1e-3}, 1.5});
  m.rate_ramp = Parameter{-1e-7};
  const double fs = 100.0, length = 1e4;
  auto b = CramerRaoBounds(m, RecordShape::Contiguous(fs, static_cast<long long>(length * fs)));
  ASSERT_TRUE(b.has_value()) << b.error().message;
  // var(A) = G(f0) / L with G = 2 N^2; var(R) = 12 N^2 / L^3 (a line in white noise).
  EXPECT_NEAR(b->Find("sinusoid[0].amplitude")->crb, std::sqrt(2e-6 / length), 1e-12);
  EXPECT_NEAR(b->Find("rate_ramp.r")->crb / std::sqrt(12e-6 / std::pow(length, 3)), 1.0, 1e-9);
  EXPECT_EQ(b->Find("rate_ramp.r")->value, -1e-7);
}

TEST(CramerRao, ApplyBoundsFillsEveryParameter) {
  NoiseModel m = Model(1e-3, 3e-4, 100.0, 1e-6);
  auto b = CramerRaoBounds(m, RecordShape::Contiguous(100.0, 2'000'000));
  ASSERT_TRUE(b.has_value());
  ApplyBounds(*b, m);
  EXPECT_TRUE(m.white->has_crb());
  EXPECT_TRUE(m.gauss_markov[0].sigma.has_crb());
  EXPECT_TRUE(m.gauss_markov[0].correlation_time_s.has_crb());
  EXPECT_TRUE(m.random_walk->has_crb());
  EXPECT_EQ(m.gauss_markov[0].correlation_time_s.crb, b->Find("gauss_markov[0].tau_c_s")->crb);
}

TEST(CramerRao, RefusesWhatItCannotBound) {
  EXPECT_FALSE(RelativeBounds(NoiseModel{}, RecordShape::Contiguous(100.0, 1000)).has_value());
  EXPECT_FALSE(RelativeBounds(Model(1e-3, 0, 0, 0), RecordShape::Contiguous(0.0, 1000)).has_value());
  EXPECT_FALSE(RelativeBounds(Model(1e-3, 0, 0, 0), RecordShape{100.0, {}}).has_value());
  EXPECT_FALSE(RelativeBounds(Model(0.0, 0, 0, 0), RecordShape::Contiguous(100.0, 1000)).has_value());
}

}  // namespace
}  // namespace sn
