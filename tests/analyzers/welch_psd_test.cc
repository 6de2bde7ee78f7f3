#include "analyzers/welch_psd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <numeric>
#include <vector>

#include "analyzers/log_binning.h"
#include "analyzers/welch_edf.h"
#include "analyzers/window.h"
#include "lib/simulator.h"
#include "tests/analyzers/spectral_test_signals.h"

namespace sn {
namespace {

using std::numbers::pi;

// Per-bin tolerance: the binned value is S * chi^2_edf / edf, relative sd
// sqrt(2/edf) (near Gaussian for the edf >= 30 used here). 4.5 sd keeps the
// chance that any of ~100 bins fails by chance below 1e-3.
constexpr double kSigmas = 4.5;

double SampleVariance(const std::vector<double>& x) {
  const double mean = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  double s = 0.0;
  for (double v : x) s += (v - mean) * (v - mean);
  return s / static_cast<double>(x.size() - 1);
}

TEST(WelchPsd, WhiteNoiseHasOneSidedLevelTwoNSquared) {
  // docs/theory.md, Conventions: white coefficient N -> one-sided G = 2 N^2.
  const double fs = 100.0;
  const double density = 0.01;
  const auto x = testing::WhiteNoise(1 << 20, density, fs, /*seed=*/11);
  WelchOptions options;
  options.segment_samples = 1024;
  auto psd = ComputeWelchPsd(x, fs, options);
  ASSERT_TRUE(psd) << psd.error().message;
  EXPECT_EQ(psd->segment_samples, 1024);
  EXPECT_EQ(psd->segments_averaged, ((1 << 20) - 1024) / 512 + 1);
  EXPECT_EQ(psd->window, "hann");
  ASSERT_EQ(psd->freq_hz.size(), 512u);
  EXPECT_DOUBLE_EQ(psd->freq_hz.front(), fs / 1024);
  EXPECT_DOUBLE_EQ(psd->freq_hz.back(), fs / 2);
  const double level = 2.0 * density * density;
  ASSERT_FALSE(psd->binned_density.empty());
  ASSERT_EQ(psd->binned_count.front(), 1);
  for (std::size_t b = 0; b < psd->binned_density.size(); ++b) {
    const double tol = kSigmas * std::sqrt(2.0 / psd->binned_edf[b]);
    // The segment-mean removal takes |W(1)|^2 / (N sum w^2) = 1/6 of the first
    // Hann ordinate (W(1) = -N/4, sum w^2 = 3N/8).
    const double expected = b == 0 ? 5.0 / 6.0 : 1.0;
    EXPECT_NEAR(psd->binned_density[b] / level, expected, tol)
        << "bin at " << psd->binned_freq_hz[b] << " Hz, edf " << psd->binned_edf[b];
  }
}

TEST(WelchPsd, IntegralEqualsSampleVarianceWithinOnePercent) {
  // Parseval: trapezoidal sum_k G_k df = variance of the detrended, windowed
  // segments. For a GM (T = 0.02 s) plus white noise, the per-segment mean
  // removal takes only the variance of a 40.96 s mean, about 2 sigma^2 T / L =
  // 0.1 % of the GM power, so the integral is the sample variance.
  const double fs = 100.0;
  const long long n = 1 << 20;
  auto x = testing::GaussMarkov(n, 1.0, 0.02, fs, /*seed=*/21);
  const auto w = testing::WhiteNoise(n, 0.05, fs, /*seed=*/22);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += w[i];
  for (WindowKind kind : {WindowKind::kHann, WindowKind::kHamming, WindowKind::kBlackmanHarris, WindowKind::kFlatTop}) {
    WelchOptions options;
    options.segment_samples = 4096;
    options.window = kind;
    auto psd = ComputeWelchPsd(x, fs, options);
    ASSERT_TRUE(psd) << psd.error().message;
    const double df = fs / 4096.0;
    double integral = 0.0;
    for (double g : psd->density) integral += g * df;
    integral -= 0.5 * psd->density.back() * df;  // trapezoid: half weight at Nyquist
    EXPECT_NEAR(integral / SampleVariance(x), 1.0, 0.01) << ToString(kind);
  }
}

// Expected Welch ordinate (no detrend) of a stationary process with
// autocovariance gamma(l): E G_k = 2/(fs sum w^2) sum_l gamma(l) c_w(l) cos(2 pi k l / N),
// c_w(l) = sum_t w_t w_{t+|l|}; a direct time-domain sum, independent of the FFT path.
template <typename Gamma>
double ExpectedWelchOrdinate(const std::vector<double>& w, double fs, long long k, long long lmax, Gamma gamma) {
  const long long n = static_cast<long long>(w.size());
  double sw2 = 0.0;
  for (double v : w) sw2 += v * v;
  double sum = 0.0;
  for (long long l = -lmax; l <= lmax; ++l) {
    const long long a = std::abs(l);
    double c = 0.0;
    for (long long t = 0; t + a < n; ++t) c += w[static_cast<std::size_t>(t)] * w[static_cast<std::size_t>(t + a)];
    sum += gamma(a) * c * std::cos(2.0 * pi * static_cast<double>(k * l) / static_cast<double>(n));
  }
  return 2.0 * sum / (fs * sw2);
}

TEST(WelchPsd, GaussMarkovMatchesSampledAr1Spectrum) {
  // Exact one-sided PSD of the sampled GM (AR(1)):
  //   G(f) = 2 tau0 sigma^2 (1 - phi^2) / (1 - 2 phi cos(2 pi f tau0) + phi^2),
  // which tends to 4 sigma^2 T / (1 + (2 pi f T)^2) for f << fs.
  const double fs = 100.0;
  const double sigma = 1.0;
  const double t_s = 1.0;
  const double phi = std::exp(-1.0 / (t_s * fs));
  const auto x = testing::GaussMarkov(1 << 21, sigma, t_s, fs, /*seed=*/31);
  WelchOptions options;
  options.segment_samples = 4096;
  options.detrend = Detrend::kNone;  // stationary zero-mean: the expectation below is exact
  auto psd = ComputeWelchPsd(x, fs, options);
  ASSERT_TRUE(psd) << psd.error().message;
  const std::vector<double> w = MakeWindow(WindowKind::kHann, 4096);
  const double tau0 = 1.0 / fs;
  auto ar1 = [&](double f) {
    return 2.0 * tau0 * sigma * sigma * (1.0 - phi * phi) /
           (1.0 - 2.0 * phi * std::cos(2.0 * pi * f * tau0) + phi * phi);
  };
  // The expectation of the estimator (closed-form gamma(l) = sigma^2 phi^l,
  // convolved with the window) differs from the closed-form spectrum only by
  // leakage; check that it is below 1 % from the 3rd ordinate on, then test the
  // estimate against the closed form where the bin tolerance exceeds that leakage.
  const long long lmax = static_cast<long long>(40.0 * t_s * fs);  // phi^lmax = e^-40
  for (long long k : {3, 10, 100, 1000, 2000}) {
    const double expected =
        ExpectedWelchOrdinate(w, fs, k, lmax, [&](long long l) { return sigma * sigma * std::pow(phi, l); });
    EXPECT_NEAR(expected / ar1(k * fs / 4096), 1.0, 0.01) << "k = " << k;
  }
  for (std::size_t b = 0; b < psd->binned_density.size(); ++b) {
    const double f = psd->binned_freq_hz[b];
    if (f < 3.0 * fs / 4096) continue;
    // Mean of the closed form over the bin's ordinates (reconstructed from the
    // bin's mean frequency and count: the ordinates are consecutive).
    const long long m = psd->binned_count[b];
    const double k_first = f * 4096 / fs - 0.5 * static_cast<double>(m - 1);
    double truth = 0.0;
    for (long long j = 0; j < m; ++j) truth += ar1((k_first + static_cast<double>(j)) * fs / 4096);
    truth /= static_cast<double>(m);
    const double tol = kSigmas * std::sqrt(2.0 / psd->binned_edf[b]);
    EXPECT_NEAR(psd->binned_density[b] / truth, 1.0, tol) << "f = " << f << " Hz";
  }
  // The continuous GM form agrees with the sampled one below fs/50 (aliasing small).
  for (double f : {0.01, 0.1, 1.0}) {
    const double continuous = 4.0 * sigma * sigma * t_s / (1.0 + std::pow(2.0 * pi * f * t_s, 2));
    EXPECT_NEAR(ar1(f) / continuous, 1.0, 0.005) << f;
  }
}

TEST(WelchPsd, RandomWalkMatchesClosedFormAwayFromDc) {
  // Sampled random walk, steps K sqrt(tau0): G(f) = K^2 tau0^2 / (2 sin^2(pi f tau0)),
  // -> K^2 / (2 pi^2 f^2) for f << fs (docs/theory.md, Conventions). Mean of 8
  // records (edf 8x a bin's), linear detrend per segment. Leakage: the Hann
  // power kernel has second moment 1/3 bin^2, so the curvature of an f^-2
  // spectrum (G''/G = 6/k^2) biases ordinate k by about +1/k^2; allowed for.
  const double fs = 100.0;
  const double k_rw = 0.02;
  const int records = 8;
  const long long seg = 4096;
  const double tau0 = 1.0 / fs;
  auto sampled = [&](double f) {
    const double s = std::sin(pi * f * tau0);
    return k_rw * k_rw * tau0 * tau0 / (2.0 * s * s);
  };
  WelchOptions options;
  options.segment_samples = seg;
  options.detrend = Detrend::kLinear;
  PsdEstimate mean;
  for (int r = 0; r < records; ++r) {
    const auto x = testing::RandomWalk(1 << 19, k_rw, fs, /*seed=*/41 + static_cast<std::uint64_t>(r));
    auto psd = ComputeWelchPsd(x, fs, options);
    ASSERT_TRUE(psd) << psd.error().message;
    if (r == 0) {
      mean = *psd;
    } else {
      for (std::size_t b = 0; b < mean.binned_density.size(); ++b) mean.binned_density[b] += psd->binned_density[b];
    }
  }
  int tested = 0;
  for (std::size_t b = 0; b < mean.binned_density.size(); ++b) {
    const double f = mean.binned_freq_hz[b];
    const long long m = mean.binned_count[b];
    const double k_first = f * static_cast<double>(seg) / fs - 0.5 * static_cast<double>(m - 1);
    if (k_first < 5.0) continue;
    double truth = 0.0;
    for (long long j = 0; j < m; ++j)
      truth += sampled((k_first + static_cast<double>(j)) * fs / static_cast<double>(seg));
    truth /= static_cast<double>(m);
    const double tol = kSigmas * std::sqrt(2.0 / (records * mean.binned_edf[b])) + 1.0 / (k_first * k_first);
    EXPECT_NEAR(mean.binned_density[b] / records / truth, 1.0, tol) << "f = " << f << " Hz";
    ++tested;
  }
  EXPECT_GT(tested, 30);
  // Closed form of docs/theory.md at 0.5 Hz: within 0.1 % of the sampled form.
  EXPECT_NEAR(sampled(0.5) / (k_rw * k_rw / (2 * pi * pi * 0.25)), 1.0, 1e-3);
}

TEST(WelchPsd, MatchesClosedFormOnTheProjectSimulator) {
  // Cross-check with the foundation simulator (lib/simulator.h): white N = 0.01
  // plus GM sigma = 0.1, T = 2 s at 100 Hz. Expected one-sided density: 2 N^2
  // plus the sampled AR(1) form (docs/theory.md, Conventions-2). Bins from the
  // 3rd ordinate on. Leakage: the Hann power kernel has second moment 1/3
  // bin^2, so curvature biases an ordinate by about G''/(6 G) (G'' per bin^2);
  // allowed for at the bin's worst ordinate.
  const double fs = 100.0;
  NoiseModel model;
  model.white = Parameter{0.01};
  GaussMarkovTerm gm;
  gm.sigma.value = 0.1;
  gm.correlation_time_s.value = 2.0;
  model.gauss_markov.push_back(gm);
  SimulatorOptions sim_options;
  sim_options.sample_rate_hz = fs;
  sim_options.seed = 131;
  auto sim = ChannelSimulator::Create(model, sim_options);
  ASSERT_TRUE(sim) << sim.error().message;
  std::vector<double> x(1 << 21);
  sim->Generate(x);
  WelchOptions options;
  options.segment_samples = 4096;
  auto psd = ComputeWelchPsd(x, fs, options);
  ASSERT_TRUE(psd) << psd.error().message;
  const double tau0 = 1.0 / fs;
  const double phi = std::exp(-tau0 / 2.0);
  auto truth_at = [&](double f) {
    return 2.0 * 0.01 * 0.01 +
           2.0 * tau0 * 0.01 * (1.0 - phi * phi) / (1.0 - 2.0 * phi * std::cos(2.0 * pi * f * tau0) + phi * phi);
  };
  int tested = 0;
  for (std::size_t b = 0; b < psd->binned_density.size(); ++b) {
    const long long m = psd->binned_count[b];
    const double k_first = psd->binned_freq_hz[b] * 4096 / fs - 0.5 * static_cast<double>(m - 1);
    if (k_first < 3.0) continue;
    double truth = 0.0;
    double leakage = 0.0;
    const double df = fs / 4096;
    for (long long j = 0; j < m; ++j) {
      const double f = (k_first + static_cast<double>(j)) * df;
      truth += truth_at(f);
      const double curvature = (truth_at(f + df) - 2.0 * truth_at(f) + truth_at(f - df)) / truth_at(f);
      leakage = std::max(leakage, std::abs(curvature) / 6.0);
    }
    truth /= static_cast<double>(m);
    const double tol = kSigmas * std::sqrt(2.0 / psd->binned_edf[b]) + leakage;
    EXPECT_NEAR(psd->binned_density[b] / truth, 1.0, tol) << "f = " << psd->binned_freq_hz[b];
    ++tested;
  }
  EXPECT_GT(tested, 50);
}

TEST(WelchPsd, SineOfKnownAmplitudeGivesItsPowerForEveryWindow) {
  // A tone A sin(2 pi f t) has power A^2/2: the density integrates to it, and a
  // bin-centred tone's peak ordinate is A^2/2 / (ENBW * df) (Harris 1978 eq. (15)).
  const double fs = 64.0;
  const long long n = 1 << 14;
  const long long seg = 1024;
  const double amplitude = 2.0;
  for (WindowKind kind : {WindowKind::kHann, WindowKind::kHamming, WindowKind::kBlackmanHarris, WindowKind::kFlatTop}) {
    const WindowGains gains = ComputeWindowGains(MakeWindow(kind, seg));
    for (double bin : {100.0, 100.37}) {
      std::vector<double> x(static_cast<std::size_t>(n));
      const double f = bin * fs / static_cast<double>(seg);
      for (long long t = 0; t < n; ++t) x[static_cast<std::size_t>(t)] = amplitude * std::sin(2 * pi * f * t / fs);
      WelchOptions options;
      options.segment_samples = seg;
      options.window = kind;
      options.detrend = Detrend::kNone;
      auto psd = ComputeWelchPsd(x, fs, options);
      ASSERT_TRUE(psd) << psd.error().message;
      const double df = fs / static_cast<double>(seg);
      double power = 0.0;
      for (double g : psd->density) power += g * df;
      power -= 0.5 * psd->density.back() * df;
      // Off-centre tones differ from A^2/2 by the w^2 transform at 2f (< 1e-6 here).
      EXPECT_NEAR(power / (amplitude * amplitude / 2), 1.0, 1e-6) << ToString(kind) << " " << bin;
      if (bin == 100.0) {
        EXPECT_NEAR(psd->density[99] * gains.enbw_bins * df / (amplitude * amplitude / 2), 1.0, 1e-9) << ToString(kind);
      }
    }
  }
}

TEST(WindowGains, MatchHarrisTable) {
  // Harris 1978 Table 1: coherent gain and ENBW [bins], given to 2-3 digits
  // (hence the 0.005 tolerance); the flat top (scipy's coefficients, not in
  // Harris) from its cosine coefficients: CG = a0, ENBW = (a0^2 + sum a_r^2/2)/a0^2.
  struct Row {
    WindowKind kind;
    double coherent_gain;
    double enbw;
  };
  const double a0 = 0.21557895;
  const double flat_top_enbw = (a0 * a0 + 0.5 * (0.41663158 * 0.41663158 + 0.277263158 * 0.277263158 +
                                                 0.083578947 * 0.083578947 + 0.006947368 * 0.006947368)) /
                               (a0 * a0);
  for (const Row& row : {Row{WindowKind::kHann, 0.50, 1.50}, Row{WindowKind::kHamming, 0.54, 1.36},
                         Row{WindowKind::kBlackmanHarris, 0.36, 2.00}, Row{WindowKind::kFlatTop, a0, flat_top_enbw}}) {
    const WindowGains g = ComputeWindowGains(MakeWindow(row.kind, 4096));
    EXPECT_NEAR(g.coherent_gain, row.coherent_gain, 0.005) << ToString(row.kind);
    EXPECT_NEAR(g.enbw_bins, row.enbw, 0.005) << ToString(row.kind);
  }
  for (const auto& row : WindowKindNames()) {
    auto parsed = ParseWindowKind(row.name);
    ASSERT_TRUE(parsed);
    EXPECT_EQ(*parsed, row.kind);
    EXPECT_EQ(ToString(row.kind), row.name);
  }
  EXPECT_EQ(ParseWindowKind("flat-top").value(), WindowKind::kFlatTop);
  EXPECT_EQ(ParseWindowKind("blackman-harris").value(), WindowKind::kBlackmanHarris);
  EXPECT_FALSE(ParseWindowKind("boxcar"));
  EXPECT_EQ(ParseWindowKind("boxcar").error().code, ErrorCode::kUsage);
}

TEST(WelchEdf, HannHalfOverlapMatchesPercivalWalden) {
  // Percival & Walden (1993) p. 294: Hann, 50 % overlap: nu = 36 K^2 / (19 K - 1).
  const std::vector<double> w = MakeWindow(WindowKind::kHann, 1024);
  for (long long k : {1, 2, 5, 31, 1000}) {
    auto edf = WelchOrdinateEdf(w, 512, k);
    ASSERT_TRUE(edf);
    const double kd = static_cast<double>(k);
    EXPECT_NEAR(*edf / (36.0 * kd * kd / (19.0 * kd - 1.0)), 1.0, 1e-12) << k;
    auto bins = WelchBinEdf(w, 512, k, std::vector<long long>{1});
    ASSERT_TRUE(bins);
    EXPECT_NEAR((*bins)[0] / *edf, 1.0, 1e-9);
  }
  // No overlap: independent segments, 2 K.
  auto edf = WelchOrdinateEdf(w, 1024, 10);
  ASSERT_TRUE(edf);
  EXPECT_NEAR(*edf, 20.0, 1e-12);
}

TEST(WelchEdf, BinVarianceMatchesMonteCarlo) {
  // 400 records: the sample variance of a bin's value over records, relative to
  // its mean squared, estimates 2/edf with relative sd sqrt(2/399) = 7 %; 4 sd.
  // Two configurations: Hann at 50 % overlap (one overlapping lag) and
  // Blackman-Harris at 75 % (three lags, wider frequency correlation).
  const double fs = 10.0;
  const int records = 400;
  struct Config {
    WindowKind window;
    double overlap;
  };
  for (const Config& config : {Config{WindowKind::kHann, 0.5}, Config{WindowKind::kBlackmanHarris, 0.75}}) {
    WelchOptions options;
    options.segment_samples = 512;
    options.bins_per_decade = 10;
    options.window = config.window;
    options.overlap = config.overlap;
    std::vector<std::vector<double>> values;
    std::vector<double> edf;
    std::vector<long long> counts;
    for (int r = 0; r < records; ++r) {
      const auto x = testing::WhiteNoise(8192, 1.0, fs, /*seed=*/1000 + static_cast<std::uint64_t>(r));
      auto psd = ComputeWelchPsd(x, fs, options);
      ASSERT_TRUE(psd) << psd.error().message;
      if (values.empty()) {
        values.resize(psd->binned_density.size());
        edf = psd->binned_edf;
        counts = psd->binned_count;
      }
      for (std::size_t b = 0; b < values.size(); ++b) values[b].push_back(psd->binned_density[b]);
    }
    int checked = 0;
    for (std::size_t b = 0; b < values.size(); ++b) {
      if (counts[b] < 4) continue;  // multi-ordinate bins: where frequency correlation matters
      const double mean = std::accumulate(values[b].begin(), values[b].end(), 0.0) / records;
      double var = 0.0;
      for (double v : values[b]) var += (v - mean) * (v - mean);
      var /= records - 1;
      const double predicted = 2.0 / edf[b];
      EXPECT_NEAR(var / (mean * mean) / predicted, 1.0, 4.0 * std::sqrt(2.0 / (records - 1)))
          << ToString(config.window) << " overlap " << config.overlap << ", bin of " << counts[b] << " ordinates";
      ++checked;
    }
    EXPECT_GE(checked, 5);
  }
}

TEST(LogBinning, KeepsLowOrdinatesAndCoversEveryOrdinateOnce) {
  const auto bins = MakeLogOrdinateBins(1, 32768, 20);
  ASSERT_FALSE(bins.empty());
  long long next = 1;
  for (const auto& bin : bins) {
    EXPECT_EQ(bin.first, next);
    EXPECT_GE(bin.count, 1);
    next = bin.first + bin.count;
    // 20 per decade: bins span a ratio of at most 10^(1/20), so k <= 8 stay single.
    if (bin.first <= 8) {
      EXPECT_EQ(bin.count, 1) << bin.first;
    }
    EXPECT_LE(static_cast<double>(bin.first + bin.count - 1) / static_cast<double>(bin.first),
              std::pow(10.0, 1.0 / 20.0));
  }
  EXPECT_EQ(next, 32769);
  // 4.5 decades at 20 per decade, minus the empty low bins.
  EXPECT_LE(bins.size(), 91u);
  EXPECT_GE(bins.size(), 80u);
}

TEST(WelchPsd, RejectsSegmentLongerThanRecord) {
  const auto x = testing::WhiteNoise(1000, 1.0, 100.0, 1);
  WelchOptions options;
  options.segment_samples = 2048;
  auto psd = ComputeWelchPsd(x, 100.0, options);
  ASSERT_FALSE(psd);
  EXPECT_EQ(psd.error().code, ErrorCode::kInput);
  EXPECT_NE(psd.error().message.find("longer than the record"), std::string::npos) << psd.error().message;
  options.segment_samples = 0;
  options.segment_s = 20.48;
  psd = ComputeWelchPsd(x, 100.0, options);
  ASSERT_FALSE(psd);
  EXPECT_NE(psd.error().message.find("2048 samples (20.48 s)"), std::string::npos) << psd.error().message;
}

TEST(WelchPsd, RejectsBadOptionsAndNonFiniteSamples) {
  auto x = testing::WhiteNoise(4096, 1.0, 100.0, 2);
  WelchOptions options;
  options.overlap = 1.0;
  auto psd = ComputeWelchPsd(x, 100.0, options);
  ASSERT_FALSE(psd);
  EXPECT_EQ(psd.error().code, ErrorCode::kUsage);
  EXPECT_NE(psd.error().message.find("WelchOptions::overlap"), std::string::npos);
  options = {};
  options.segment_samples = 256;
  options.segment_s = 1.0;
  EXPECT_EQ(ComputeWelchPsd(x, 100.0, options).error().code, ErrorCode::kUsage);
  options = {};
  EXPECT_EQ(ComputeWelchPsd(x, 0.0, options).error().code, ErrorCode::kInput);
  EXPECT_EQ(ComputeWelchPsd(std::span<const double>(x.data(), 10), 100.0, options).error().code, ErrorCode::kInput);
  x[1234] = std::nan("");
  psd = ComputeWelchPsd(x, 100.0, options);
  ASSERT_FALSE(psd);
  EXPECT_EQ(psd.error().code, ErrorCode::kInput);
  EXPECT_NE(psd.error().message.find("NaN"), std::string::npos);
}

TEST(WelchPsd, DefaultSegmentKeepsSixteenSegmentsUpTo65536) {
  EXPECT_EQ(DefaultWelchSegmentSamples(100000000), 65536);
  EXPECT_EQ(DefaultWelchSegmentSamples(17 * 65536 / 2), 65536);
  EXPECT_EQ(DefaultWelchSegmentSamples(17 * 65536 / 2 - 1), 32768);
  EXPECT_EQ(DefaultWelchSegmentSamples(10000), 1024);  // 2 * 10000 / 17 = 1176
  EXPECT_EQ(DefaultWelchSegmentSamples(100), 64);      // too short for 16: largest 2^k <= n
  EXPECT_EQ(DefaultWelchSegmentSamples(15), 0);
  const auto x = testing::WhiteNoise(10000, 1.0, 100.0, 3);
  auto psd = ComputeWelchPsd(x, 100.0);
  ASSERT_TRUE(psd);
  EXPECT_EQ(psd->segment_samples, 1024);
  EXPECT_GE(psd->segments_averaged, 16);
  WelchOptions options;
  options.segment_s = 2.56;
  psd = ComputeWelchPsd(x, 100.0, options);
  ASSERT_TRUE(psd);
  EXPECT_EQ(psd->segment_samples, 256);
}

TEST(WelchPsd, DetrendMatchesTimeDomainLeastSquaresRemoval) {
  // The analyser removes the trend in the frequency domain; the reference
  // removes the least-squares mean / line from the samples, windows and
  // transforms. Linearity makes them equal up to rounding: the offset (1e3 sd)
  // costs ~eps * 1e3 * log2 N relative, hence 1e-9.
  const double fs = 10.0;
  const long long n = 2048;
  auto x = testing::WhiteNoise(n, 1.0 / std::sqrt(fs), fs, 5);
  for (long long t = 0; t < n; ++t) x[static_cast<std::size_t>(t)] += 1000.0 + 0.37 * static_cast<double>(t);
  const std::vector<double> w = MakeWindow(WindowKind::kBlackmanHarris, n);
  double sw2 = 0.0;
  for (double v : w) sw2 += v * v;
  auto plan = RealFftPlan::Get(n);
  ASSERT_TRUE(plan);
  for (Detrend detrend : {Detrend::kMean, Detrend::kLinear}) {
    // Least-squares fit of a + b t by the normal equations in long double.
    long double st = 0, stt = 0, sx = 0, stx = 0;
    for (long long t = 0; t < n; ++t) {
      st += t;
      stt += static_cast<long double>(t) * t;
      sx += x[static_cast<std::size_t>(t)];
      stx += static_cast<long double>(t) * x[static_cast<std::size_t>(t)];
    }
    long double b = 0, a = sx / n;
    if (detrend == Detrend::kLinear) {
      b = (n * stx - st * sx) / (n * stt - st * st);
      a = (sx - b * st) / n;
    }
    AlignedBuffer<double> in(static_cast<std::size_t>(n));
    for (long long t = 0; t < n; ++t) {
      in[static_cast<std::size_t>(t)] =
          w[static_cast<std::size_t>(t)] * static_cast<double>(x[static_cast<std::size_t>(t)] - a - b * t);
    }
    AlignedBuffer<std::complex<double>> out(static_cast<std::size_t>(n / 2 + 1));
    (*plan)->Forward(in.span(), out.span());
    WelchOptions options;
    options.segment_samples = n;
    options.window = WindowKind::kBlackmanHarris;
    options.detrend = detrend;
    auto psd = ComputeWelchPsd(x, fs, options);
    ASSERT_TRUE(psd) << psd.error().message;
    ASSERT_EQ(psd->segments_averaged, 1);
    for (long long k = 1; k <= n / 2; ++k) {
      const double ref = 2.0 * std::norm(out[static_cast<std::size_t>(k)]) / (fs * sw2);
      EXPECT_NEAR(psd->density[static_cast<std::size_t>(k - 1)] / ref, 1.0, 1e-9) << ToString(detrend) << " k = " << k;
    }
  }
}

TEST(WelchPsd, ThreadCountChangesOnlyRounding) {
  const auto x = testing::WhiteNoise(1 << 18, 1.0, 100.0, 4);
  WelchOptions one;
  one.segment_samples = 4096;
  one.detrend = Detrend::kLinear;
  WelchOptions three = one;
  three.threads = 3;
  auto a = ComputeWelchPsd(x, 100.0, one);
  auto b = ComputeWelchPsd(x, 100.0, three);
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->density.size(), b->density.size());
  for (std::size_t k = 0; k < a->density.size(); ++k) {
    EXPECT_NEAR(b->density[k] / a->density[k], 1.0, 1e-12);
  }
}

}  // namespace
}  // namespace sn
