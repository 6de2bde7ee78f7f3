// Power-law noise identification: against Stable32's Alpha column on the
// reference sets, and on simulated noise of known type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/noise_identification.h"
#include "lib/noise_model.h"
#include "lib/simulator.h"
#include "tests/analyzers/allan_reference.h"

namespace sn {
namespace {

using testing::ReadDataFile;
using testing::ReadStable32;
using testing::ReferencePath;

struct File {
  const char* result;
  const char* data;
  AllanStatistic statistic;
  bool phase;
  bool ocxo;
};

const std::vector<double>& Load(const File& f) {
  static std::map<std::string, std::vector<double>> cache;  // each file is parsed once
  auto it = cache.find(f.data);
  if (it != cache.end()) return it->second;
  std::vector<double> d = ReadDataFile(ReferencePath(f.data));
  if (f.ocxo) {
    for (double& v : d) v = (v - 1.0e7) / 1.0e7;  // README 2.4
  }
  return cache.emplace(f.data, std::move(d)).first->second;
}

AllanCurve OwnIdentification(const File& f, const std::vector<double>& data,
                             const std::vector<testing::Stable32Row>& rows) {
  AllanOptions options;
  options.statistic = f.statistic;
  options.phase_input = f.phase;
  options.edf_method = EdfMethod::kGreenhallRiley;  // Stable32's EDF
  for (const auto& r : rows) options.averaging_factors.push_back(r.af);
  auto curve = ComputeAllanCurve(data, 1.0, options);
  EXPECT_TRUE(curve.has_value()) << f.result;
  return curve.value_or(AllanCurve{});
}

constexpr const char* kGps = "gps/gps_1pps_phase_data.txt.gz";
constexpr const char* kTic = "Keysight53230A_ti_noise_floor/tic_phase.txt";
constexpr const char* kCs = "Cs5071A/5071A_phase.txt.gz";
constexpr const char* kOcxo = "ocxo/ocxo_frequency.txt";

TEST(NoiseIdentification, ReproducesStable32AlphaWhereTheLag1MethodApplies) {
  // Riley & Greenhall's lag-1 method needs >= 30 averages; there it must give
  // Stable32's integer alpha at every tau of every file (white/flicker PM, white,
  // flicker and RW FM all occur). Cs 5071A TOTDEV is left out: its Alpha column
  // is 0 at every tau, even where the same program's OADEV column says 2 and 1.
  const File files[] = {
      {"gps/stable32_ADEV_decade.txt", kGps, AllanStatistic::kNonOverlapping, true, false},
      {"gps/stable32_OADEV_octave.txt", kGps, AllanStatistic::kOverlapping, true, false},
      {"gps/stable32_MDEV_octave.txt", kGps, AllanStatistic::kModified, true, false},
      {"gps/stable32_OHDEV_octave.txt", kGps, AllanStatistic::kOverlappingHadamard, true, false},
      {"gps/stable32_TOTDEV_octave.txt", kGps, AllanStatistic::kTotal, true, false},
      {"Keysight53230A_ti_noise_floor/tic_oadev.txt", kTic, AllanStatistic::kOverlapping, true, false},
      {"Keysight53230A_ti_noise_floor/tic_mdev.txt", kTic, AllanStatistic::kModified, true, false},
      {"Keysight53230A_ti_noise_floor/tic_ohdev.txt", kTic, AllanStatistic::kOverlappingHadamard, true, false},
      {"Keysight53230A_ti_noise_floor/tic_totdev.txt", kTic, AllanStatistic::kTotal, true, false},
      {"Cs5071A/adev_decade.txt", kCs, AllanStatistic::kNonOverlapping, true, false},
      {"Cs5071A/oadev_decade.txt", kCs, AllanStatistic::kOverlapping, true, false},
      {"Cs5071A/mdev_decade.txt", kCs, AllanStatistic::kModified, true, false},
      {"Cs5071A/ohdev_decade.txt", kCs, AllanStatistic::kOverlappingHadamard, true, false},
      {"pink_frequency/s32_oadev_octave.txt", "pink_frequency/pink_frequency.txt", AllanStatistic::kOverlapping, false,
       false},
      {"ocxo/adev_octave.txt", kOcxo, AllanStatistic::kNonOverlapping, false, true},
      {"ocxo/oadev_octave.txt", kOcxo, AllanStatistic::kOverlapping, false, true},
      {"ocxo/mdev_octave.txt", kOcxo, AllanStatistic::kModified, false, true},
      {"ocxo/ohdev_octave.txt", kOcxo, AllanStatistic::kOverlappingHadamard, false, true},
      {"ocxo/totdev_octave.txt", kOcxo, AllanStatistic::kTotal, false, true},
      {"phasedat/phase_dat_oadev_octave.txt", "phasedat/PHASE.DAT", AllanStatistic::kOverlapping, true, false},
  };
  int compared = 0;
  for (const File& f : files) {
    SCOPED_TRACE(f.result);
    const std::vector<double>& data = Load(f);
    const auto rows = ReadStable32(ReferencePath(f.result));
    ASSERT_FALSE(rows.empty());
    const AllanCurve curve = OwnIdentification(f, data, rows);
    ASSERT_EQ(curve.size(), rows.size());
    const long long n = static_cast<long long>(data.size()) - (f.phase ? 1 : 0);
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (n / rows[k].af < kMinLag1Points) continue;
      EXPECT_EQ(curve.alpha[k], rows[k].alpha) << "AF " << rows[k].af;
      ++compared;
    }
  }
  EXPECT_GT(compared, 200);
}

TEST(NoiseIdentification, OwnIdentificationReproducesStable32IntervalsOnGps) {
  // Upstream's check (allantools test_gps): intervals from the project's own
  // noise ID against Stable32's. On gps every alpha agrees (also at the B1
  // taus), so the bounds must match as tightly as with the file's alpha: 1e-3.
  const File files[] = {
      {"gps/stable32_ADEV_decade.txt", kGps, AllanStatistic::kNonOverlapping, true, false},
      {"gps/stable32_OADEV_octave.txt", kGps, AllanStatistic::kOverlapping, true, false},
      {"gps/stable32_MDEV_octave.txt", kGps, AllanStatistic::kModified, true, false},
      {"gps/stable32_OHDEV_octave.txt", kGps, AllanStatistic::kOverlappingHadamard, true, false},
  };
  for (const File& f : files) {
    SCOPED_TRACE(f.result);
    const std::vector<double>& data = Load(f);
    const auto rows = ReadStable32(ReferencePath(f.result));
    const AllanCurve curve = OwnIdentification(f, data, rows);
    ASSERT_EQ(curve.size(), rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k) {
      EXPECT_EQ(curve.alpha[k], rows[k].alpha) << "AF " << rows[k].af;
      EXPECT_NEAR(curve.deviation_low[k] / rows[k].min_sigma, 1.0, 1e-3) << "AF " << rows[k].af;
      EXPECT_NEAR(curve.deviation_high[k] / rows[k].max_sigma, 1.0, 1e-3) << "AF " << rows[k].af;
    }
  }
}

// Simulated rate noise of one known type (simulator of the foundation issue).
std::vector<double> Simulate(const NoiseModel& model, std::size_t n, std::uint64_t seed) {
  SimulatorOptions options;
  options.sample_rate_hz = 1.0;
  options.seed = seed;
  options.flicker_max_time_s = 1.0e7;
  auto sim = ChannelSimulator::Create(model, options);
  EXPECT_TRUE(sim.has_value());
  std::vector<double> y(n);
  sim->Generate(y);
  return y;
}

// Flicker FM by the Kasdin-Walter fractional-difference filter (exact f^-1 PSD
// above 1/taps): h_0 = 1, h_k = h_{k-1} (k - 1/2) / k, applied to white noise.
std::vector<double> KasdinFlicker(std::size_t n, std::uint64_t seed) {
  constexpr std::size_t kTaps = 4096;
  std::vector<double> h(kTaps);
  h[0] = 1.0;
  for (std::size_t k = 1; k < kTaps; ++k) h[k] = h[k - 1] * (static_cast<double>(k) - 0.5) / k;
  NoiseModel white;
  white.white = Parameter{1.0};
  const std::vector<double> w = Simulate(white, n + kTaps, seed);
  std::vector<double> y(n);
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0.0;
    for (std::size_t k = 0; k < kTaps; ++k) s += h[k] * w[i + kTaps - 1 - k];
    y[i] = s;
  }
  return y;
}

TEST(NoiseIdentification, IdentifiesSimulatedPowerLawNoise) {
  // 2^16 samples, m <= 256: >= 256 averages, so the lag-1 estimate of delta
  // has standard error <= 1/sqrt(256) = 0.06 against a decision half-width of
  // 0.25 (4 sigma): every point must be right. Flicker FM is the exception: the
  // method reads it at alpha ~ -1.0 .. -1.42 (a known bias of the lag-1
  // estimator, Riley & Greenhall 2004), 0.08 from the -1.5 boundary, so it is
  // checked only where >= 4096 averages make that margin 2.7 standard errors.
  struct Kind {
    const char* name;
    std::vector<double> y;
    int alpha;
    std::vector<long long> m;
  };
  NoiseModel wpm;
  wpm.quantization = Parameter{1.0};
  NoiseModel wfm;
  wfm.white = Parameter{1.0};
  NoiseModel rwfm;
  rwfm.random_walk = Parameter{1.0};
  const std::size_t n = 1 << 16;
  const std::vector<long long> all = {1, 4, 16, 64, 256};
  const Kind kinds[] = {
      {"white PM (quantization)", Simulate(wpm, n, 20261214), 2, all},
      {"white FM", Simulate(wfm, n, 20261215), 0, all},
      {"flicker FM (Kasdin-Walter)", KasdinFlicker(n, 20261216), -1, {1, 4, 16}},
      {"random-walk FM", Simulate(rwfm, n, 20261217), -2, all},
  };
  for (const Kind& kind : kinds) {
    SCOPED_TRACE(kind.name);
    AllanOptions options;
    options.averaging_factors = kind.m;
    auto curve = ComputeAllanCurve(kind.y, 1.0, options);
    ASSERT_TRUE(curve.has_value()) << curve.error().message;
    for (std::size_t k = 0; k < curve->size(); ++k) {
      EXPECT_EQ(curve->alpha[k], kind.alpha) << "m = " << curve->m[k];
    }
  }
}

TEST(NoiseIdentification, Lag1AutocorrelationAndB1TheoryClosedForms) {
  // r1 of an alternating series is -(n-1)/n; of a constant series 0 by convention.
  std::vector<double> alt(10);
  for (std::size_t i = 0; i < alt.size(); ++i) alt[i] = (i % 2 == 0) ? 1.0 : -1.0;
  EXPECT_NEAR(Lag1Autocorrelation(alt), -0.9, 1e-15);
  EXPECT_EQ(Lag1Autocorrelation(std::vector<double>(5, 3.0)), 0.0);
  // B1(N, mu): -1 -> 1 (white FM: the standard variance equals the Allan variance);
  // 1 -> N/2; 2 -> N(N+1)/6; -2 -> (N^2-1)/(1.5 N (N-1)) (SP 1065 sec. 5.6).
  EXPECT_NEAR(B1Theory(20, -1), 1.0, 1e-15);
  EXPECT_NEAR(B1Theory(20, 1), 10.0, 1e-13);
  EXPECT_NEAR(B1Theory(20, 2), 70.0, 1e-12);
  EXPECT_NEAR(B1Theory(20, -2), 399.0 / (1.5 * 20 * 19), 1e-15);
  EXPECT_NEAR(B1Theory(20, 0), 20.0 * std::log(20.0) / (2.0 * 19.0 * std::log(2.0)), 1e-13);
  std::vector<double> few(10, 1.0);
  EXPECT_FALSE(IdentifyNoiseLag1(few, false, 2).has_value());
}

}  // namespace
}  // namespace sn
