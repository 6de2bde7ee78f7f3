#include "analyzers/spectral_lines.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analyzers/window.h"
#include "tests/analyzers/spectral_test_signals.h"

namespace sn {
namespace {

using std::numbers::pi;

struct Tone {
  double freq_hz;
  double amplitude;
};

void AddTones(std::vector<double>& x, double fs, const std::vector<Tone>& tones) {
  for (std::size_t t = 0; t < x.size(); ++t) {
    for (const Tone& tone : tones) {
      x[t] += tone.amplitude * std::sin(2.0 * pi * tone.freq_hz * static_cast<double>(t) / fs + 0.3);
    }
  }
}

// Cramer-Rao bounds for one tone A cos(2 pi f t + phi) in white noise of
// sample variance s2 over n samples (S. M. Kay, "Fundamentals of Statistical
// Signal Processing: Estimation Theory", 1993, eq. (3.41)):
//   var(A) >= 2 s2 / n,  var(f / (fs/n)) >= 12 / ((2 pi)^2 eta n),  eta = A^2 / (2 s2)
// (frequency in bins, n^2 - 1 ~ n^2). A windowed estimator is less efficient
// (Hann: about ENBW = 1.5 in variance, more for frequency), so tests allow
// 10 CRLB = 5 sd of an estimator with 2x the CRLB's sd.
double AmplitudeCrlb(double s2, long long n) { return std::sqrt(2.0 * s2 / static_cast<double>(n)); }
double FrequencyCrlbBins(double s2, double amplitude, long long n) {
  const double eta = amplitude * amplitude / (2.0 * s2);
  return std::sqrt(12.0 / (static_cast<double>(n) * eta)) / (2.0 * pi);
}

TEST(SpectralLines, FindsInjectedTonesInWhiteNoise) {
  const double fs = 100.0;
  const long long n = 1 << 18;
  const double density = 0.01;  // sample sd 0.1
  const double s2 = density * density * fs;
  auto x = testing::WhiteNoise(n, density, fs, /*seed=*/51);
  // SNR in one ENBW bin: A^2/2 / (2 N^2 * 1.5 * fs/n) = 19.4, 29.4, 33.9 dB.
  const std::vector<Tone> tones{{1.2345, 0.004}, {12.5, 0.0125}, {33.3, 0.021}};
  AddTones(x, fs, tones);
  LineSearchOptions options;
  options.segment_samples = n;  // whole record: the CRLB below is for n samples
  auto lines = FindSpectralLines(x, fs, options);
  ASSERT_TRUE(lines) << lines.error().message;
  ASSERT_EQ(lines->size(), tones.size());
  const double df = fs / static_cast<double>(n);
  for (std::size_t i = 0; i < tones.size(); ++i) {
    const SpectralLine& line = (*lines)[i];
    const Tone& tone = tones[i];
    EXPECT_NEAR(line.freq_hz, tone.freq_hz, 10.0 * FrequencyCrlbBins(s2, tone.amplitude, n) * df) << tone.freq_hz;
    EXPECT_NEAR(line.amplitude, tone.amplitude, 10.0 * AmplitudeCrlb(s2, n)) << tone.freq_hz;
    const double snr = 10.0 * std::log10(tone.amplitude * tone.amplitude / 2.0 / (2.0 * density * density * 1.5 * df));
    // Amplitude error of 10 CRLB -> 20 log10(1 +- 10 sd/A) dB.
    const double snr_tol = 20.0 * std::log10(1.0 + 10.0 * AmplitudeCrlb(s2, n) / tone.amplitude) + 0.5;
    EXPECT_NEAR(line.snr_db, snr, snr_tol) << tone.freq_hz;
  }
}

TEST(SpectralLines, EveryWindowRecoversANoiselessToneBetweenBins) {
  // No noise: the estimates are limited only by the kernel model's O(1/n) error.
  const double fs = 50.0;
  const long long n = 1 << 15;
  const double df = fs / static_cast<double>(n);
  for (WindowKind kind : {WindowKind::kHann, WindowKind::kHamming, WindowKind::kBlackmanHarris, WindowKind::kFlatTop}) {
    for (double offset : {0.0, 0.23, 0.5}) {
      std::vector<double> x(static_cast<std::size_t>(n), 0.0);
      // A tiny white floor keeps the median floor positive.
      const auto w = testing::WhiteNoise(n, 1e-6, fs, 61);
      for (std::size_t i = 0; i < x.size(); ++i) x[i] = w[i];
      const double f = (1000.0 + offset) * df;
      AddTones(x, fs, {{f, 0.5}});
      LineSearchOptions options;
      options.window = kind;
      auto lines = FindSpectralLines(x, fs, options);
      ASSERT_TRUE(lines) << lines.error().message;
      ASSERT_EQ(lines->size(), 1u) << ToString(kind) << " offset " << offset;
      EXPECT_NEAR((*lines)[0].freq_hz / df, 1000.0 + offset, 2e-3) << ToString(kind);
      EXPECT_NEAR((*lines)[0].amplitude / 0.5, 1.0, 1e-3) << ToString(kind) << " " << offset;
    }
  }
}

TEST(SpectralLines, StrongToneGivesOneLineNotItsSidelobes) {
  // 0.37 bin off-centre, 95 dB above the floor: Hann sidelobes stand above the
  // floor for dozens of bins and must be attributed to the tone.
  const double fs = 100.0;
  const long long n = 1 << 16;
  auto x = testing::WhiteNoise(n, 1e-4, fs, 71);
  AddTones(x, fs, {{(3000.37) * fs / static_cast<double>(n), 1.0}});
  auto lines = FindSpectralLines(x, fs);
  ASSERT_TRUE(lines);
  ASSERT_EQ(lines->size(), 1u);
  EXPECT_NEAR((*lines)[0].amplitude, 1.0, 1e-3);
}

TEST(SpectralLines, FalseAlarmRateOnPureNoiseIsAtMostTheStatedProbability) {
  // 300 records of white noise, false_alarm_probability 0.1 per record: the
  // number of records with any line is binomial with p <= 0.1 (Bonferroni is
  // conservative): mean <= 30, sd 5.2; fail above 30 + 4 sd.
  const int records = 300;
  int with_lines = 0;
  LineSearchOptions options;
  options.detection.false_alarm_probability = 0.1;
  for (int r = 0; r < records; ++r) {
    const auto x = testing::WhiteNoise(1 << 13, 1.0, 10.0, 2000 + static_cast<std::uint64_t>(r));
    auto lines = FindSpectralLines(x, 10.0, options);
    ASSERT_TRUE(lines) << lines.error().message;
    if (!lines->empty()) ++with_lines;
  }
  EXPECT_LE(with_lines, 30 + 4 * 5.2);
  // Not absurdly conservative either: the threshold is a real 10 % test
  // (a detector that never fires would pass the bound above).
  EXPECT_GE(with_lines, 3);
  RecordProperty("records_with_false_lines", with_lines);
}

TEST(SpectralLines, NoFalseLineOnColouredNoiseAtDefaultThreshold) {
  // Default false_alarm_probability 1e-3 per record: a steep GM spectrum (the
  // floor spans 4 decades) plus white noise, and a random walk, must give no line.
  const double fs = 100.0;
  const long long n = 1 << 18;
  for (std::uint64_t seed : {81u, 82u, 83u}) {
    auto x = testing::GaussMarkov(n, 1.0, 5.0, fs, seed);
    const auto w = testing::WhiteNoise(n, 0.01, fs, seed + 100);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += w[i];
    auto lines = FindSpectralLines(x, fs);
    ASSERT_TRUE(lines);
    EXPECT_TRUE(lines->empty()) << "GM seed " << seed << ": " << lines->size() << " lines, first at "
                                << (lines->empty() ? 0.0 : lines->front().freq_hz) << " Hz";
    const auto rw = testing::RandomWalk(n, 0.01, fs, seed + 200);
    lines = FindSpectralLines(rw, fs);
    ASSERT_TRUE(lines);
    EXPECT_TRUE(lines->empty()) << "RW seed " << seed << ": " << lines->size() << " lines";
  }
}

TEST(SpectralLines, AveragedSegmentsDetectWeakerTones) {
  // 2^14-sample segments over 2^20 samples: nu ~ 230, so a tone only 12 dB above
  // the floor in one ENBW bin is detected; amplitude within 10 CRLB.
  const double fs = 100.0;
  const long long n = 1 << 20;
  const double density = 0.01;
  auto x = testing::WhiteNoise(n, density, fs, 91);
  const double df = fs / 16384.0;
  // A^2/2 = 10^(1.2) * 2 N^2 * 1.5 * df
  const double amplitude = std::sqrt(2.0 * std::pow(10.0, 1.2) * 2.0 * density * density * 1.5 * df);
  AddTones(x, fs, {{2000.4 * df, amplitude}});
  LineSearchOptions options;
  options.segment_samples = 16384;
  auto lines = FindSpectralLines(x, fs, options);
  ASSERT_TRUE(lines) << lines.error().message;
  ASSERT_EQ(lines->size(), 1u);
  EXPECT_NEAR((*lines)[0].freq_hz / df, 2000.4, 0.1);
  EXPECT_NEAR((*lines)[0].amplitude, amplitude, 10.0 * AmplitudeCrlb(density * density * fs, n));
}

TEST(SpectralLinesInPsd, FindsTonesBelowTheFloorSpreadOnColouredNoise) {
  // Welch PSD of 2^21 samples in 4096-sample segments (nu ~ 1940): tones at
  // +10 dB and -3 dB relative to the floor power in one ENBW bin, on a GM
  // (T = 5 s, corner 0.03 Hz) plus white background that falls 30 dB across the band.
  const double fs = 100.0;
  const long long n = 1 << 21;
  const long long seg = 4096;
  auto x = testing::GaussMarkov(n, 1.0, 5.0, fs, /*seed=*/101);
  const auto w = testing::WhiteNoise(n, 0.01, fs, /*seed=*/102);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += w[i];
  const double df = fs / static_cast<double>(seg);
  const double sigma = 1.0;
  const double t_s = 5.0;
  auto floor_density = [&](double f) {  // GM (continuous form, f << fs) + white
    return 4.0 * sigma * sigma * t_s / (1.0 + std::pow(2.0 * pi * f * t_s, 2)) + 2.0 * 0.01 * 0.01;
  };
  auto amplitude_for = [&](double f, double snr_db) {  // A^2/2 = snr * S * ENBW * df
    return std::sqrt(2.0 * std::pow(10.0, snr_db / 10.0) * floor_density(f) * 1.5 * df);
  };
  const std::vector<Tone> tones{{1000.3 * df, amplitude_for(1000.3 * df, 10.0)},
                                {300.0 * df, amplitude_for(300.0 * df, -3.0)}};
  AddTones(x, fs, tones);
  WelchOptions welch;
  welch.segment_samples = seg;
  auto psd = ComputeWelchPsd(x, fs, welch);
  ASSERT_TRUE(psd) << psd.error().message;
  auto lines = FindSpectralLinesInPsd(*psd, welch.overlap);
  ASSERT_TRUE(lines) << lines.error().message;
  ASSERT_EQ(lines->size(), 2u);
  // Sorted by frequency: the -3 dB tone first.
  const SpectralLine& weak = (*lines)[0];
  const SpectralLine& strong = (*lines)[1];
  // Amplitude: the CRLB with the local density as white level, var(A) >= S fs / (2 n) * 2.
  for (std::size_t i = 0; i < 2; ++i) {
    const Tone& tone = tones[1 - i];
    const double sd = std::sqrt(floor_density(tone.freq_hz) * fs / static_cast<double>(n));
    EXPECT_NEAR((*lines)[i].amplitude, tone.amplitude, 10.0 * sd) << tone.freq_hz;
  }
  // Frequency: the +10 dB tone's neighbours carry 2.5x the floor against an
  // ordinate spread of sqrt(2/nu) = 3 %, so the offset is good to ~0.01 bin;
  // the weak tone only to its peak ordinate.
  EXPECT_NEAR(strong.freq_hz / df, 1000.3, 0.05);
  EXPECT_NEAR(weak.freq_hz / df, 300.0, 0.5);
  EXPECT_NEAR(strong.snr_db, 10.0, 1.0);
}

TEST(SpectralLinesInPsd, NoFalseLineOnAveragedRandomWalk) {
  // nu ~ 480 ordinates of a spectrum falling 60 dB across the band: the median
  // floor must follow the slope to well within the ~30 % threshold (1 + 4.9 sqrt(2/nu)).
  const double fs = 100.0;
  for (std::uint64_t seed : {111u, 112u}) {
    const auto x = testing::RandomWalk(1 << 20, 0.01, fs, seed);
    WelchOptions welch;
    welch.segment_samples = 4096;
    welch.detrend = Detrend::kLinear;
    auto psd = ComputeWelchPsd(x, fs, welch);
    ASSERT_TRUE(psd);
    auto lines = FindSpectralLinesInPsd(*psd, welch.overlap);
    ASSERT_TRUE(lines);
    EXPECT_TRUE(lines->empty()) << "seed " << seed << ": " << lines->size() << " lines, first at "
                                << (lines->empty() ? 0.0 : lines->front().freq_hz) << " Hz";
  }
}

TEST(SpectralLinesInPsd, FalseAlarmRateOnAveragedNoiseIsAtMostTheStatedProbability) {
  // As for the single periodogram, with nu ~ 240 (127 half-overlapping segments).
  const int records = 300;
  int with_lines = 0;
  LineDetectionOptions detection;
  detection.false_alarm_probability = 0.1;
  WelchOptions welch;
  welch.segment_samples = 256;
  welch.bins_per_decade = 0;
  for (int r = 0; r < records; ++r) {
    const auto x = testing::WhiteNoise(1 << 14, 1.0, 10.0, 3000 + static_cast<std::uint64_t>(r));
    auto psd = ComputeWelchPsd(x, 10.0, welch);
    ASSERT_TRUE(psd);
    auto lines = FindSpectralLinesInPsd(*psd, welch.overlap, detection);
    ASSERT_TRUE(lines) << lines.error().message;
    if (!lines->empty()) ++with_lines;
  }
  EXPECT_LE(with_lines, 30 + 4 * 5.2);
  EXPECT_GE(with_lines, 3);
  RecordProperty("records_with_false_lines", with_lines);
}

TEST(SpectralLines, SearchesOnlyTheRequestedBandAndKeepsTheStrongest) {
  const double fs = 100.0;
  const long long n = 1 << 16;
  auto x = testing::WhiteNoise(n, 0.01, fs, /*seed=*/121);
  AddTones(x, fs, {{5.0, 0.05}, {20.0, 0.05}, {25.0, 0.2}, {40.0, 0.05}});
  LineSearchOptions options;
  options.detection.min_freq_hz = 10.0;
  options.detection.max_freq_hz = 30.0;
  auto lines = FindSpectralLines(x, fs, options);
  ASSERT_TRUE(lines) << lines.error().message;
  ASSERT_EQ(lines->size(), 2u);
  // 0.1 Hz = 65 ordinates: far more than any estimation error at these SNRs.
  EXPECT_NEAR((*lines)[0].freq_hz, 20.0, 0.1);
  EXPECT_NEAR((*lines)[1].freq_hz, 25.0, 0.1);
  options.detection.max_lines = 1;
  lines = FindSpectralLines(x, fs, options);
  ASSERT_TRUE(lines);
  ASSERT_EQ(lines->size(), 1u);
  EXPECT_NEAR((*lines)[0].freq_hz, 25.0, 0.1);  // the strongest relative to its floor
}

TEST(SpectralLines, RejectsSegmentLongerThanRecordAndBadOptions) {
  const auto x = testing::WhiteNoise(4096, 1.0, 10.0, 5);
  LineSearchOptions options;
  options.segment_samples = 8192;
  auto lines = FindSpectralLines(x, 10.0, options);
  ASSERT_FALSE(lines);
  EXPECT_EQ(lines.error().code, ErrorCode::kInput);
  EXPECT_NE(lines.error().message.find("longer than the record"), std::string::npos);
  options = {};
  options.detection.false_alarm_probability = 0.0;
  EXPECT_EQ(FindSpectralLines(x, 10.0, options).error().code, ErrorCode::kUsage);
  options = {};
  options.detection.floor_half_width = 3;
  EXPECT_EQ(FindSpectralLines(x, 10.0, options).error().code, ErrorCode::kUsage);
  // Too few ordinates for a floor.
  EXPECT_EQ(FindSpectralLines(std::span<const double>(x.data(), 40), 10.0).error().code, ErrorCode::kInput);
}

}  // namespace
}  // namespace sn
