// Tests of lib/noise_theory.h: every closed-form Allan variance against the
// numerical integral of its own PSD (continuous forms with the continuous Allan
// kernel, sampled forms with the exact discrete kernel), and against simulated
// records (lib/simulator.h) within the chi-square spread of the estimate.
#include "lib/noise_theory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>
#include <vector>

#include "lib/simulator.h"
#include "tests/fitters/test_support.h"

namespace sn::theory {
namespace {

constexpr double kPi = std::numbers::pi;

// Composite 8-point Gauss-Legendre over [lo, hi]: log-spaced breakpoints from
// lo_scale (so the 1/T and 1/tau corners are resolved), panels no wider than
// max_width (a quarter of the kernel's period 1/tau).
double Integrate(const std::function<double(double)>& f, double lo, double hi, double lo_scale, double max_width) {
  static const double x8[] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w8[] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  auto panel = [&](double a, double b) {
    const double c = 0.5 * (a + b), h = 0.5 * (b - a);
    double s = 0.0;
    for (int i = 0; i < 4; ++i) s += w8[i] * (f(c - h * x8[i]) + f(c + h * x8[i]));
    return s * h;
  };
  std::vector<double> breaks{lo};
  for (double x = std::max(lo, lo_scale); x < hi; x *= 1.05) breaks.push_back(x);
  breaks.push_back(hi);
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
    const double a = breaks[i], b = breaks[i + 1];
    if (b <= a) continue;
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a) / max_width)));
    for (int p = 0; p < pieces; ++p) total += panel(a + (b - a) * p / pieces, a + (b - a) * (p + 1) / pieces);
  }
  return total;
}

// AV = 2 int_0^inf G(f) sin^4(pi f tau)/(pi f tau)^2 df (docs/theory.md, Conventions),
// integrated to f = 4000/tau; the tail beyond is added with the mean sin^4 = 3/8,
// which is exact to O(G'/G) for the smooth G used here.
double ContinuousAllanIntegral(const std::function<double(double)>& g, double tau, double lo_scale,
                               double upper = 0.0) {
  const double hi = upper > 0.0 ? upper : 4000.0 / tau;
  auto integrand = [&](double f) {
    const double x = kPi * f * tau;
    const double s = std::sin(x);
    return 2.0 * g(f) * s * s * s * s / (x * x);
  };
  double av = Integrate(integrand, 1e-300, hi, lo_scale, 0.25 / tau);
  if (upper <= 0.0) {
    // Tail: 2 * (3/8) * int_hi^inf G(f)/(pi f tau)^2 df with G ~ G(hi) (hi/f)^p, p = 0 or 2.
    const double g_hi = g(hi);
    const double p = std::abs(g(2.0 * hi) - g_hi) < 1e-3 * g_hi ? 0.0 : 2.0;
    av += 0.75 * g_hi / (kPi * kPi * tau * tau) / ((1.0 + p) * hi);
  }
  return av;
}

// Discrete-time counterpart, exact for sampled sequences (Parseval):
// AV(m) = 2 int_0^{fs/2} G(f) sin^4(pi f m tau0) / (m^2 sin^2(pi f tau0)) df.
double SampledAllanIntegral(const std::function<double(double)>& g, long long m, double tau0, double lo_scale) {
  const double md = static_cast<double>(m);
  auto integrand = [&](double f) {
    const double s = std::sin(kPi * f * md * tau0);
    const double s1 = std::sin(kPi * f * tau0);
    return 2.0 * g(f) * s * s * s * s / (md * md * s1 * s1);
  };
  return Integrate(integrand, 1e-300, 0.5 / tau0, lo_scale, 0.25 / (md * tau0));
}

// Quadrature + tail error is far below this; 1e-6 is the accuracy docs/theory.md
// quotes for its own PSD-integral check of the GM form.
constexpr double kQuadratureTolerance = 2e-6;

TEST(NoiseTheory, CosineIntegralMatchesTabulatedValues) {
  // Abramowitz & Stegun Table 5.1 (10 digits).
  EXPECT_NEAR(CosineIntegral(0.5), -0.1777840788, 1e-10);
  EXPECT_NEAR(CosineIntegral(1.0), 0.3374039229, 1e-10);
  EXPECT_NEAR(CosineIntegral(2.0), 0.4229808288, 1e-10);
  EXPECT_NEAR(CosineIntegral(2.0000001), 0.4229808288 + 0.0000001 * std::cos(2.0) / 2.0, 1e-10);
  EXPECT_NEAR(CosineIntegral(5.0), -0.1900297497, 1e-10);
  EXPECT_NEAR(CosineIntegral(10.0), -0.0454564330, 1e-10);
}

TEST(NoiseTheory, ContinuousFormsMatchTheirPsdIntegral) {
  const double n = 0.01, k = 3e-4, sigma = 0.02, t_c = 50.0, b = 1e-3;
  for (double tau : {0.1, 1.0, 13.0, 100.0, 900.0}) {
    SCOPED_TRACE(tau);
    const double white = ContinuousAllanIntegral([&](double) { return WhitePsd(n); }, tau, 1e-3 / tau);
    EXPECT_NEAR(white / WhiteAllanVariance(n, tau), 1.0, kQuadratureTolerance);
    const double rw = ContinuousAllanIntegral([&](double f) { return RandomWalkPsd(k, f); }, tau, 1e-3 / tau);
    EXPECT_NEAR(rw / RandomWalkContinuousAllanVariance(k, tau), 1.0, kQuadratureTolerance);
    const double gm = ContinuousAllanIntegral([&](double f) { return GaussMarkovPsd(sigma, t_c, f); }, tau,
                                              1e-3 / std::max(tau, t_c));
    EXPECT_NEAR(gm / GaussMarkovContinuousAllanVariance(sigma, t_c, tau), 1.0, kQuadratureTolerance);
    const double f0 = 5.0;  // flicker cut at f0: integrate exactly up to f0
    const double flicker =
        ContinuousAllanIntegral([&](double f) { return BiasInstabilityPsd(b, f, f0); }, tau, 1e-4 / tau, f0);
    EXPECT_NEAR(flicker / BiasInstabilityAllanVariance(b, tau, f0), 1.0, kQuadratureTolerance);
  }
}

TEST(NoiseTheory, BiasInstabilityTendsToThePlateau) {
  // (2 ln2/pi) B^2 is the x -> inf limit of the IEEE form; the oscillating part decays as 1/x.
  const double b = 2.0;
  EXPECT_NEAR(BiasInstabilityAllanVariance(b, 1e4, 10.0) / BiasInstabilityPlateauAllanVariance(b), 1.0, 1e-4);
  EXPECT_NEAR(std::sqrt(BiasInstabilityPlateauAllanVariance(1.0)), 0.6643, 1e-4);  // B = ADEV_min / 0.664
}

TEST(NoiseTheory, SampledFormsMatchTheDiscretePsdIntegral) {
  const double tau0 = 0.01, q = 1e-4, n = 0.01, k = 3e-4, sigma = 0.02;
  for (long long m : {1LL, 2LL, 7LL, 64LL, 1000LL}) {
    SCOPED_TRACE(m);
    const double tau = m * tau0;
    EXPECT_NEAR(SampledAllanIntegral([&](double f) { return QuantizationSampledPsd(q, f, tau0); }, m, tau0, 1.0) /
                    QuantizationAllanVariance(q, tau),
                1.0, kQuadratureTolerance);
    EXPECT_NEAR(SampledAllanIntegral([&](double) { return WhitePsd(n); }, m, tau0, 1.0) / WhiteAllanVariance(n, tau),
                1.0, kQuadratureTolerance);
    EXPECT_NEAR(SampledAllanIntegral([&](double f) { return RandomWalkSampledPsd(k, f, tau0); }, m, tau0, 1e-3 / tau) /
                    RandomWalkAllanVariance(k, m, tau0),
                1.0, kQuadratureTolerance);
    for (double t_c : {0.004, 0.05, 3.0, 1e4}) {  // T below one sample up to 1e6 samples
      SCOPED_TRACE(t_c);
      const double integral = SampledAllanIntegral([&](double f) { return GaussMarkovSampledPsd(sigma, t_c, f, tau0); },
                                                   m, tau0, 1e-3 / std::max(tau, t_c));
      EXPECT_NEAR(integral / GaussMarkovAllanVariance(sigma, t_c, m, tau0), 1.0, kQuadratureTolerance);
    }
  }
}

TEST(NoiseTheory, SampledGaussMarkovHasTheDiscreteToContinuousRatio) {
  // docs/theory.md, Conventions: ratio 1 + 1/(2 m^2) for T >> tau (1.5 at m = 1, 1.005 at m = 10).
  const double tau0 = 0.01, sigma = 0.1, t_c = 1e4;  // phi = 1 - 1e-6 (Table 1)
  for (long long m : {1LL, 10LL, 100LL}) {
    const double ratio =
        GaussMarkovAllanVariance(sigma, t_c, m, tau0) / GaussMarkovContinuousAllanVariance(sigma, t_c, m * tau0);
    EXPECT_NEAR(ratio, 1.0 + 0.5 / (m * m), 1e-4) << m;  // O(tau/T) = 1e-4 correction
  }
  // Far beyond T both tend to the white limit; the sampled AR(1) has the larger
  // autocovariance sum sigma^2 tau0 (1+phi)/(1-phi) = 2 sigma^2 T (1 + a^2/12 + O(a^4)), a = tau0/T.
  const double a = tau0 / 1.0;
  EXPECT_NEAR(
      GaussMarkovAllanVariance(sigma, 1.0, 100000, tau0) / GaussMarkovContinuousAllanVariance(sigma, 1.0, 1000.0),
      1.0 + a * a / 12.0, 1e-7);
  // Both sides of the series switch of the continuous form (u = 1e-2) agree.
  EXPECT_NEAR(GaussMarkovContinuousAllanVariance(1.0, 1.0, 1e-2 * (1 - 1e-9)) /
                  GaussMarkovContinuousAllanVariance(1.0, 1.0, 1e-2 * (1 + 1e-9)),
              1.0, 1e-8);
}

TEST(NoiseTheory, SampledGaussMarkovSeriesAndExpm1BranchesAgree) {
  // The Taylor branch is taken for (2m+1) tau0/T < 1e-2; both sides of the switch must agree.
  const double tau0 = 1.0, sigma = 1.0;
  for (long long m : {1LL, 4LL, 50LL}) {
    const double t_switch = (2.0 * m + 1.0) * tau0 / 1e-2;
    const double below = GaussMarkovAllanVariance(sigma, t_switch * (1 - 1e-9), m, tau0);
    const double above = GaussMarkovAllanVariance(sigma, t_switch * (1 + 1e-9), m, tau0);
    EXPECT_NEAR(below / above, 1.0, 1e-8) << m;
  }
  // Random-walk limit: AV -> K^2 tau0 (2m^2+1)/(6m) with K^2 = 2 sigma^2 / T.
  const double t_c = 1e9;
  EXPECT_NEAR(GaussMarkovAllanVariance(sigma, t_c, 3, tau0) /
                  RandomWalkAllanVariance(std::sqrt(2.0 * sigma * sigma / t_c), 3, tau0),
              1.0, 1e-8);
}

TEST(NoiseTheory, GaussMarkovPeakIsAtTheQuotedTau) {
  // docs/theory.md, Conventions: ADEV peak 0.6174 sigma at tau = 1.8926 T (continuous form).
  double best = 0.0, best_tau = 0.0;
  for (double u = 1.5; u < 2.3; u += 1e-4) {
    const double adev = std::sqrt(GaussMarkovContinuousAllanVariance(1.0, 1.0, u));
    if (adev > best) best = adev, best_tau = u;
  }
  EXPECT_NEAR(best, 0.6174, 1e-4);
  EXPECT_NEAR(best_tau, 1.8926, 2e-3);
}

TEST(NoiseTheory, ModelAllanVarianceSumsTheTerms) {
  NoiseModel model;
  model.white = Parameter{0.01};
  model.random_walk = Parameter{1e-4};
  model.gauss_markov.push_back({Parameter{0.02}, Parameter{30.0}, true});
  const double tau0 = 0.01;
  const double expected = WhiteAllanVariance(0.01, 5.0) + RandomWalkAllanVariance(1e-4, 500, tau0) +
                          GaussMarkovAllanVariance(0.02, 30.0, 500, tau0);
  EXPECT_DOUBLE_EQ(ModelAllanVariance(model, 500, tau0), expected);
}

// ---------------------------------------------------------------------------
// Against the simulator: OADEV of a simulated record vs the closed form.
// ---------------------------------------------------------------------------

std::vector<double> Simulate(const NoiseModel& model, long long n, double rate_hz, std::uint64_t seed) {
  SimulatorOptions options;
  options.sample_rate_hz = rate_hz;
  options.seed = seed;
  auto sim = ChannelSimulator::Create(model, options);
  EXPECT_TRUE(sim.has_value()) << (sim ? "" : sim.error().message);
  std::vector<double> y(static_cast<std::size_t>(n));
  if (sim) sim->Generate(y);
  return y;
}

// Relative sd of an AV estimate is sqrt(2/edf) (docs/theory.md, EDF and confidence intervals); 4 sd
// keeps the chance of a false failure over all points of this file below 1e-3.
// `edf` is the smallest power-law EDF the term can have at m (conservative).
void ExpectWithinChiSquareBand(double estimate, double theory, double edf, double systematic = 0.0) {
  EXPECT_NEAR(estimate / theory, 1.0, 4.0 * std::sqrt(2.0 / edf) + systematic)
      << "estimate " << estimate << " theory " << theory << " edf " << edf;
}

double RandomWalkEdf(long long n, long long m) {  // NIST SP 1065 Table 5, RW FM
  const double N = n + 1.0, md = static_cast<double>(m);
  return (N - 2.0) / md * ((N - 1.0) * (N - 1.0) - 3.0 * md * (N - 1.0) + 4.0 * md * md) / ((N - 3.0) * (N - 3.0));
}

constexpr long long kSimSamples = 1 << 18;
constexpr double kRate = 100.0, kTau0 = 1.0 / kRate;
const std::vector<long long> kFactors = {1, 4, 16, 64, 256, 1024};

TEST(NoiseTheorySimulated, WhiteQuantizationAndRampMatchTheClosedForms) {
  NoiseModel white;
  white.white = Parameter{0.01};
  NoiseModel quant;
  quant.quantization = Parameter{1e-4};
  NoiseModel ramp;
  ramp.rate_ramp = Parameter{2e-3};
  const auto yw = Simulate(white, kSimSamples, kRate, 11);
  const auto yq = Simulate(quant, kSimSamples, kRate, 12);
  const auto yr = Simulate(ramp, kSimSamples, kRate, 13);
  const auto cw = sn::testing::CumulativeSum(yw), cq = sn::testing::CumulativeSum(yq),
             cr = sn::testing::CumulativeSum(yr);
  for (long long m : kFactors) {
    SCOPED_TRACE(m);
    const double tau = m * kTau0;
    ExpectWithinChiSquareBand(sn::testing::OverlappingAllanVariance(yw, m, cw), WhiteAllanVariance(0.01, tau),
                              sn::testing::WhiteFmEdf(kSimSamples, m));
    // White PM EDF ~ n/2 at every m (NIST Table 5); white-FM EDF is smaller, hence conservative.
    ExpectWithinChiSquareBand(sn::testing::OverlappingAllanVariance(yq, m, cq), QuantizationAllanVariance(1e-4, tau),
                              sn::testing::WhiteFmEdf(kSimSamples, m));
    // A ramp's Allan differences are all R tau: exact up to rounding.
    EXPECT_NEAR(sn::testing::OverlappingAllanVariance(yr, m, cr) / RateRampAllanVariance(2e-3, tau), 1.0, 1e-6);
  }
}

TEST(NoiseTheorySimulated, SampledGaussMarkovAndRandomWalkMatchAndContinuousFormsDoNot) {
  NoiseModel gm;
  gm.gauss_markov.push_back({Parameter{0.05}, Parameter{0.5}, true});  // T = 50 samples
  NoiseModel rw;
  rw.random_walk = Parameter{1e-3};
  const auto yg = Simulate(gm, kSimSamples, kRate, 21);
  const auto yk = Simulate(rw, kSimSamples, kRate, 22);
  const auto cg = sn::testing::CumulativeSum(yg), ck = sn::testing::CumulativeSum(yk);
  for (long long m : kFactors) {
    SCOPED_TRACE(m);
    const double edf = RandomWalkEdf(kSimSamples, m);  // the smallest of the power-law EDFs here
    const double av_gm = sn::testing::OverlappingAllanVariance(yg, m, cg);
    ExpectWithinChiSquareBand(av_gm, GaussMarkovAllanVariance(0.05, 0.5, m, kTau0), edf);
    ExpectWithinChiSquareBand(sn::testing::OverlappingAllanVariance(yk, m, ck), RandomWalkAllanVariance(1e-3, m, kTau0),
                              edf);
  }
  // At m = 1 the continuous forms are 1/1.5 of the truth (docs/theory.md, Conventions); the record resolves that.
  const double av1 = sn::testing::OverlappingAllanVariance(yg, 1, cg);
  EXPECT_GT(std::abs(av1 / GaussMarkovContinuousAllanVariance(0.05, 0.5, kTau0) - 1.0),
            4.0 * std::sqrt(2.0 / RandomWalkEdf(kSimSamples, 1)));
  const double avk = sn::testing::OverlappingAllanVariance(yk, 1, ck);
  EXPECT_GT(std::abs(avk / RandomWalkContinuousAllanVariance(1e-3, kTau0) - 1.0),
            4.0 * std::sqrt(2.0 / RandomWalkEdf(kSimSamples, 1)));
}

TEST(NoiseTheorySimulated, FlickerReachesThePlateau) {
  NoiseModel flicker;
  flicker.bias_instability = Parameter{1e-3};
  const auto y = Simulate(flicker, kSimSamples, kRate, 31);
  const auto c = sn::testing::CumulativeSum(y);
  for (long long m : {64LL, 256LL, 1024LL}) {
    SCOPED_TRACE(m);
    // The simulator's 1/f synthesis has +/-1 % PSD ripple and docs/theory.md
    // quotes AV/plateau = 0.97-1.005 for synthesised 1/f noise: 3 % systematic.
    ExpectWithinChiSquareBand(sn::testing::OverlappingAllanVariance(y, m, c), BiasInstabilityPlateauAllanVariance(1e-3),
                              RandomWalkEdf(kSimSamples, m), 0.03);
  }
}

}  // namespace
}  // namespace sn::theory
