// Tests of the exact-likelihood refinement (fitters/likelihood_fit.h).
#include "fitters/likelihood_fit.h"

#include "fitters/cramer_rao.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <vector>

#include "fitters/allan_fit.h"
#include "fitters/noise_fit.h"
#include "lib/simulator.h"
#include "tests/fitters/test_support.h"

namespace sn {
namespace {

using testing::Simulate;

constexpr double kN = 8.727e-5, kSigma = 8.727e-5;  // docs/theory.md, "Likelihood refinement and achievable accuracy"

NoiseModel GmWhite(double t_c) {
  NoiseModel model;
  model.white = Parameter{kN};
  model.gauss_markov.push_back({Parameter{kSigma}, Parameter{t_c}, true});
  return model;
}

// The REML -2 ln L of y ~ N(mu 1, Sigma) with mu unknown, by brute force:
//   ln det Sigma + ln(1' Sigma^-1 1) + r' Sigma^-1 r,  r = y - mu_GLS 1.
double DenseRestrictedNeg2LogLikelihood(const Eigen::MatrixXd& cov, const Eigen::VectorXd& yv) {
  const Eigen::Index n = yv.size();
  Eigen::LLT<Eigen::MatrixXd> llt(cov);
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(n);
  const Eigen::VectorXd si1 = llt.solve(ones), siy = llt.solve(yv);
  const double mu = ones.dot(siy) / ones.dot(si1);
  const Eigen::VectorXd r = yv - mu * ones;
  const Eigen::MatrixXd L = llt.matrixL();
  double logdet = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) logdet += 2.0 * std::log(L(i, i));
  return logdet + std::log(ones.dot(si1)) + r.dot(llt.solve(r));
}

TEST(LikelihoodFit, MatchesTheDenseGaussianRestrictedLikelihood) {
  // Independent check: the REML -2 ln L of y ~ N(mu 1, Sigma) with mu unknown,
  //   ln det Sigma + ln(1' Sigma^-1 1) + r' Sigma^-1 r,  r = y - mu_GLS 1,
  // with the dense Toeplitz covariance of GM + GM + random walk + white (the RW
  // started at 0: its unknown start is the constant offset). Equal up to the
  // dropped constant, so differences between two models must agree to rounding.
  const double rate = 10.0, tau0 = 0.1;
  const int n = 120;
  NoiseModel a;
  a.white = Parameter{0.3};
  a.gauss_markov = {{Parameter{0.5}, Parameter{0.7}, true}, {Parameter{0.2}, Parameter{5.0}, true}};
  a.random_walk = Parameter{0.05};
  NoiseModel b = a;
  b.gauss_markov[0].correlation_time_s = Parameter{2.0};
  b.white = Parameter{0.25};
  const auto y = Simulate(a, n, rate, 3);
  auto dense = [&](const NoiseModel& m) {
    Eigen::MatrixXd cov(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double c = (i == j) ? m.white->value * m.white->value / tau0 : 0.0;
        for (const auto& gm : m.gauss_markov)
          c += gm.sigma.value * gm.sigma.value * std::exp(-std::abs(i - j) * tau0 / gm.correlation_time_s.value);
        // RW state x_k = sum of k steps (x_0 = 0): Cov = K^2 tau0 min(i, j).
        c += m.random_walk->value * m.random_walk->value * tau0 * std::min(i, j);
        cov(i, j) = c;
      }
    return DenseRestrictedNeg2LogLikelihood(cov, Eigen::Map<const Eigen::VectorXd>(y.data(), n));
  };
  const double kf_a = *GaussMarkovNeg2LogLikelihood(y, rate, a), kf_b = *GaussMarkovNeg2LogLikelihood(y, rate, b);
  EXPECT_NEAR(kf_a - kf_b, dense(a) - dense(b), 1e-8 * std::abs(dense(a)));
  // and the offset convention: the same constant for every model of this record.
  EXPECT_NEAR(kf_a - dense(a), kf_b - dense(b), 1e-8 * std::abs(dense(a)));
}

TEST(LikelihoodFit, BlockMeansMatchTheDenseGaussianRestrictedLikelihood) {
  // The block-mean state-space model against brute force: the covariance of the
  // means of blocks of m samples is A Sigma A' (A averages each block), Sigma the
  // dense sample covariance of GM + GM + random walk + white; REML as above.
  const double rate = 10.0, tau0 = 0.1;
  const int m = 7, blocks = 40, n = m * blocks + 3;  // 3 trailing samples are dropped
  NoiseModel a;
  a.white = Parameter{0.3};
  a.gauss_markov = {{Parameter{0.5}, Parameter{0.9}, true}, {Parameter{0.2}, Parameter{12.0}, true}};
  a.random_walk = Parameter{0.05};
  NoiseModel b = a;
  b.gauss_markov[0].correlation_time_s = Parameter{3.0};
  b.gauss_markov[1].sigma = Parameter{0.35};
  b.random_walk = Parameter{0.02};
  const auto y = Simulate(a, n, rate, 5);
  auto dense = [&](const NoiseModel& model) {
    Eigen::MatrixXd cov(blocks, blocks);
    for (int bi = 0; bi < blocks; ++bi)
      for (int bj = 0; bj < blocks; ++bj) {
        double c = 0.0;
        for (int i = bi * m; i < (bi + 1) * m; ++i)
          for (int j = bj * m; j < (bj + 1) * m; ++j) {
            double s = (i == j) ? model.white->value * model.white->value / tau0 : 0.0;
            for (const auto& gm : model.gauss_markov)
              s += gm.sigma.value * gm.sigma.value * std::exp(-std::abs(i - j) * tau0 / gm.correlation_time_s.value);
            s += model.random_walk->value * model.random_walk->value * tau0 * std::min(i, j);
            c += s;
          }
        cov(bi, bj) = c / (m * m);
      }
    Eigen::VectorXd yv(blocks);
    for (int bi = 0; bi < blocks; ++bi) {
      double acc = 0.0;
      for (int i = bi * m; i < (bi + 1) * m; ++i) acc += y[i];
      yv(bi) = acc / m;
    }
    return DenseRestrictedNeg2LogLikelihood(cov, yv);
  };
  const double kf_a = *GaussMarkovNeg2LogLikelihood(y, rate, a, m), kf_b = *GaussMarkovNeg2LogLikelihood(y, rate, b, m);
  EXPECT_NEAR(kf_a - kf_b, dense(a) - dense(b), 1e-8 * std::abs(dense(a)));
  EXPECT_NEAR(kf_a - dense(a), kf_b - dense(b), 1e-8 * std::abs(dense(a)));
  EXPECT_EQ(GaussMarkovNeg2LogLikelihood(y, rate, a, 0).error().code, ErrorCode::kUsage);
}

TEST(LikelihoodFit, WhitePlusRandomWalkMatchesTheDenseLikelihood) {
  // Kalibr's model, no Gauss-Markov term: the walk is the only state.
  const double rate = 10.0, tau0 = 0.1;
  const int n = 150;
  NoiseModel a;
  a.white = Parameter{0.3};
  a.random_walk = Parameter{0.08};
  NoiseModel b = a;
  b.random_walk = Parameter{0.02};
  b.white = Parameter{0.35};
  const auto y = Simulate(a, n, rate, 9);
  auto dense = [&](const NoiseModel& m) {
    Eigen::MatrixXd cov(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        cov(i, j) = (i == j ? m.white->value * m.white->value / tau0 : 0.0) +
                    m.random_walk->value * m.random_walk->value * tau0 * std::min(i, j);
    return DenseRestrictedNeg2LogLikelihood(cov, Eigen::Map<const Eigen::VectorXd>(y.data(), n));
  };
  ASSERT_TRUE(SupportsLikelihoodRefinement(ModelSpec::Of(a)));
  const double kf_a = *GaussMarkovNeg2LogLikelihood(y, rate, a), kf_b = *GaussMarkovNeg2LogLikelihood(y, rate, b);
  EXPECT_NEAR(kf_a - kf_b, dense(a) - dense(b), 1e-8 * std::abs(dense(a)));
}

TEST(LikelihoodFit, RefinesARandomWalkToItsCramerRaoBound) {
  // White + random walk crossing at 100 s, 40 crossover times at 10 Hz: the
  // refined K over 12 seeds has an RMS relative error near its Cramér-Rao
  // bound (fitters/cramer_rao.h), which the reported standard error matches.
  const double rate = 10.0, n_white = 0.1, k = std::sqrt(3.0) * n_white / 100.0;
  const long long n = 40000;
  NoiseModel truth;
  truth.white = Parameter{n_white};
  truth.random_walk = Parameter{k};
  const double crb = (*RelativeBounds(truth, RecordShape::Contiguous(rate, n)))[1];
  double sum2 = 0.0, se_sum = 0.0;
  const int seeds = 12;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto y = Simulate(truth, n, rate, 100 + seed);
    NoiseModel start = truth;
    start.random_walk->value *= 1.5;  // the Allan fit's value is somewhere else
    auto ml = RefineByLikelihood(y, rate, start);
    ASSERT_TRUE(ml.has_value()) << ml.error().message;
    ASSERT_TRUE(ml->usable) << ml->message;
    const double rel = ml->model.random_walk->value / k - 1.0;
    sum2 += rel * rel;
    se_sum += ml->model.random_walk->stderr_ / ml->model.random_walk->value;
  }
  const double rmse = std::sqrt(sum2 / seeds);
  // An efficient estimator: the mean square of 12 draws over its expectation is
  // chi-square(12)/12, inside [0.256, 2.36] with probability 0.99, so the RMS
  // is inside [0.51, 1.54] of the bound.
  EXPECT_GT(rmse / crb, 0.51);
  EXPECT_LT(rmse / crb, 1.54);
  EXPECT_NEAR(se_sum / seeds / crb, 1.0, 0.2);
}

TEST(LikelihoodFit, TakesTheWhiteDensityFromTheSpreadWithinTheBlocksAtItsBound) {
  // White + GM (T 5 s) + random walk at 100 Hz, blocks of m > 1 samples, and a
  // start whose N is 2 % off (an Allan fit biased by a fast term): the refined N
  // over 12 seeds has an RMS relative error at its Cramér-Rao bound, and the
  // reported standard error is 1 / sqrt(2 B (m - 1)), the bound times
  // sqrt(m / (m - 1)) (docs/theory.md, "Likelihood refinement and achievable accuracy").
  const double rate = 100.0;
  const long long n = 200000;
  NoiseModel truth;
  truth.white = Parameter{1e-3};
  truth.gauss_markov.push_back({Parameter{3e-4}, Parameter{5.0}, true});
  truth.random_walk = Parameter{std::sqrt(3.0) * 1e-3 / 500.0};
  const double crb = (*RelativeBounds(truth, RecordShape::Contiguous(rate, n)))[0];
  double sum2 = 0.0, se_sum = 0.0;
  long long m = 0;
  const int seeds = 12;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto y = Simulate(truth, n, rate, 300 + seed);
    NoiseModel start = truth;
    start.white->value *= 1.02;
    auto ml = RefineByLikelihood(y, rate, start);
    ASSERT_TRUE(ml.has_value()) << ml.error().message;
    ASSERT_TRUE(ml->usable) << ml->message;
    m = ml->block_size;
    const double rel = ml->model.white->value / truth.white->value - 1.0;
    sum2 += rel * rel;
    se_sum += ml->model.white->stderr_ / ml->model.white->value;
  }
  ASSERT_GT(m, 1);  // the block path, where the likelihood itself holds N
  const double rmse = std::sqrt(sum2 / seeds);
  // chi-square(12)/12 in [0.256, 2.36] with probability 0.99 (as above); the
  // start's 2 % offset would be 2 / (100 crb) ~ 9 times the bound.
  EXPECT_GT(rmse / crb, 0.51);
  EXPECT_LT(rmse / crb, 1.54 * std::sqrt(m / (m - 1.0)));
  const double blocks = static_cast<double>(n / m);
  EXPECT_NEAR(se_sum / seeds, 1.0 / std::sqrt(2.0 * blocks * (m - 1.0)), 1e-3 * crb);
}

TEST(LikelihoodFit, BlockSizeFollowsTheWhiteCrossover) {
  // Table 1 x axis (seed paper): N = 0.01, sigma = 0.1, T = 1e4 s at 100 Hz:
  // K_tot = sigma sqrt(2/T) = 1.414e-3, D = pi N sqrt(0.01) / K_tot = 2.22 s = 222 samples.
  NoiseModel t1;
  t1.white = Parameter{0.01};
  t1.gauss_markov.push_back({Parameter{0.1}, Parameter{1.0e4}, true});
  EXPECT_EQ(LikelihoodBlockSize(t1, 100.0, 20000000), 222);
  EXPECT_EQ(LikelihoodBlockSize(t1, 100.0, 20000), 100);  // at least 200 blocks
  // A GM hardly above the white floor: the T_min/10 cap (T = 100 s -> 1000 samples) does not bind,
  // the crossover rule does: 2 sigma^2/T = 2e-4/100 -> D = pi 1e-2 0.1 / 1.414e-3 = 2.22 s.
  NoiseModel weak = t1;
  weak.gauss_markov[0] = {Parameter{0.01}, Parameter{100.0}, true};
  EXPECT_EQ(LikelihoodBlockSize(weak, 100.0, 20000000), 222);
  // A short GM: the T_min / 10 cap, 0.02 s at 100 Hz = 2 samples -> no blocks.
  NoiseModel fast = t1;
  fast.gauss_markov[0] = {Parameter{0.1}, Parameter{0.2}, true};
  EXPECT_EQ(LikelihoodBlockSize(fast, 100.0, 20000000), 1);
}

TEST(LikelihoodFit, ClosesTheGapOfTheAllanFitAtTwentyCorrelationTimes) {
  // docs/theory.md, "Likelihood refinement and achievable accuracy": at L = 20 T the weighted Allan fit overestimates T
  // (+15-24 % mean) with heavy tails; the likelihood is the efficient estimator.
  // Over 8 fixed seeds (paired): the likelihood's mean |ln(T_hat/T)| must be
  // smaller than the Allan fit's, and each likelihood estimate inside the
  // recommended tolerances (sigma 2 sqrt(T/L), T 5 sqrt(T/L); N 4 sd of the
  // efficient estimate, 4 / sqrt(2n)). The 50-seed q95 table at fs = 100 Hz is in
  // bench/fit_bench.cc; here fs = 20 Hz keeps the test cheap under sanitizers
  // (sigma and T are set by the low frequencies; SNR sigma^2 T / N^2 = 100 as in 8.1).
  const double rate = 20.0, t_c = 100.0, ratio = 20.0;
  const long long n = static_cast<long long>(ratio * t_c * rate);
  const double root = std::sqrt(1.0 / ratio);
  double wls_err = 0.0, ml_err = 0.0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    const auto y = Simulate(GmWhite(t_c), n, rate, seed);
    const AllanCurve curve = sn::testing::MakeCurve(y, rate, sn::testing::OctaveFactors(n));
    auto data = PrepareAllanFitData(curve);
    ASSERT_TRUE(data.has_value());
    const ModelSpec spec{.white = true, .gauss_markov_count = 1};
    auto wls = FitAllanSpec(*data, spec, DefaultStarts(*data, spec));
    ASSERT_TRUE(wls.has_value());
    EXPECT_TRUE(ShouldRefineByLikelihood(wls->model));
    auto ml = RefineByLikelihood(y, rate, wls->model);
    ASSERT_TRUE(ml.has_value()) << ml.error().message;
    EXPECT_TRUE(ml->usable) << ml->message;
    const auto& g = ml->model.gauss_markov[0];
    EXPECT_NEAR(ml->model.white->value / kN, 1.0, 4.0 / std::sqrt(2.0 * static_cast<double>(n)));
    EXPECT_NEAR(g.sigma.value / kSigma, 1.0, 2.0 * root);
    EXPECT_NEAR(g.correlation_time_s.value / t_c, 1.0, 5.0 * root);
    EXPECT_TRUE(g.sigma.has_stderr() && g.correlation_time_s.has_stderr());
    wls_err += std::abs(std::log(wls->model.gauss_markov[0].correlation_time_s.value / t_c));
    ml_err += std::abs(std::log(g.correlation_time_s.value / t_c));
  }
  EXPECT_LT(ml_err, wls_err) << "mean |ln T error|: likelihood " << ml_err / 8 << ", Allan fit " << wls_err / 8;
}

TEST(LikelihoodFit, RefinesAShortRecordsFitResult) {
  const double rate = 100.0, t_c = 20.0;
  const long long n = static_cast<long long>(20 * t_c * rate);
  const auto y = Simulate(GmWhite(t_c), n, rate, 21);
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  auto fit = FitNoiseModel(sn::testing::MakeCurve(y, rate, sn::testing::OctaveFactors(n)), nullptr, options);
  ASSERT_TRUE(fit.has_value());
  const double t_allan = fit->model.gauss_markov[0].correlation_time_s.value;
  auto applied = ApplyLikelihoodRefinement(y, rate, *fit);
  ASSERT_TRUE(applied.has_value()) << applied.error().message;
  EXPECT_TRUE(*applied);
  EXPECT_NE(fit->message.find("refined by the exact likelihood"), std::string::npos);
  EXPECT_NE(fit->model.gauss_markov[0].correlation_time_s.value, t_allan);
  EXPECT_TRUE(fit->model.gauss_markov[0].correlation_time_s.has_stderr());
  // A long record (L >= 300 T) is refined too: the gate does not look at the
  // fitted T it would improve.
  const auto y_long = Simulate(GmWhite(0.5), 40000, rate, 22);
  auto fit_long =
      FitNoiseModel(sn::testing::MakeCurve(y_long, rate, sn::testing::OctaveFactors(40000)), nullptr, options);
  ASSERT_TRUE(fit_long.has_value());
  EXPECT_TRUE(*ApplyLikelihoodRefinement(y_long, rate, *fit_long));
}

TEST(LikelihoodFit, RefusesModelsItCannotRepresent) {
  // A front-end term and a deterministic ramp have no state form here.
  NoiseModel m;
  m.white = Parameter{1.0};
  m.quantization = Parameter{1.0};
  m.gauss_markov.push_back({Parameter{1.0}, Parameter{1.0}, true});
  const std::vector<double> y(100, 0.0);
  EXPECT_EQ(RefineByLikelihood(y, 1.0, m).error().code, ErrorCode::kUsage);
  EXPECT_FALSE(SupportsLikelihood(ModelSpec::Of(m)));
  m.quantization.reset();
  m.rate_ramp = Parameter{1.0};
  EXPECT_EQ(RefineByLikelihood(y, 1.0, m).error().code, ErrorCode::kUsage);
  // Bias instability is held as its GM-sum approximation: the likelihood (for
  // the selection) takes it, the refinement of the reported values does not.
  m.rate_ramp.reset();
  m.bias_instability = Parameter{1.0};
  EXPECT_TRUE(SupportsLikelihood(ModelSpec::Of(m)));
  EXPECT_FALSE(SupportsLikelihoodRefinement(ModelSpec::Of(m)));
}

TEST(LikelihoodFit, DataProblemsAreNeverUsageErrors) {
  NoiseModel m;
  m.white = Parameter{1.0};
  m.gauss_markov.push_back({Parameter{1.0}, Parameter{10.0}, true});
  const std::vector<double> few(8, 0.0);
  EXPECT_EQ(RefineByLikelihood(few, 1.0, m).error().code, ErrorCode::kInput);
  const std::vector<double> y(100, 0.0);
  EXPECT_EQ(RefineByLikelihood(y, std::nan(""), m).error().code, ErrorCode::kInput);
  m.white = Parameter{0.0};  // a start model from an Allan fit that pinned a term at 0
  EXPECT_EQ(RefineByLikelihood(y, 1.0, m).error().code, ErrorCode::kNumerical);
}

}  // namespace
}  // namespace sn
