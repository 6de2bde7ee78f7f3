// The Allan family against Stable32 result files (allantools' reference set,
// read from SN_REFERENCE_DIR (tests/data); see tests/data/allantools/README.md for each
// file's meaning and the conventions used upstream).
//
// Tolerances: the files print 5 significant digits, so 1e-4 relative on the
// deviation and on tau is the tightest meaningful check (the upstream
// tolerance); term counts and averaging factors must match exactly; the
// 68.3 % bounds to 1e-3 (upstream's CI tolerance: the EDF tables are given to
// ~4 digits). The ocxo *_octave files were computed by Stable32 on f/1e7
// (values near 1.0) and carry its precision loss (README 2.4): deviation to
// 2e-4 for ADEV, 2e-3 for the others, as upstream; their bounds are compared
// as ratios to the file's own deviation (1e-3), which isolates the EDF.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/tau_grid.h"
#include "tests/analyzers/allan_reference.h"

namespace sn {
namespace {

using testing::ReadDataFile;
using testing::ReadStable32;
using testing::ReferencePath;
using testing::Stable32Row;

enum class Ci { kNone, kFileAlpha, kAlphaZero };
enum class Transform { kNone, kOcxoFractional };

struct Case {
  const char* name;
  const char* result;
  const char* data;
  AllanStatistic statistic;
  bool phase;
  double tau0;
  Transform transform;
  double dev_tol;
  Ci ci;
  double ci_tol;
  std::optional<TauGridKind> grid;  // the file's AF list must equal our grid of this kind
  // Compare the bounds relative to the file's own deviation (low/sigma, high/sigma):
  // isolates the EDF + chi-square part from Stable32's precision loss (ocxo octave).
  bool ci_as_ratio = false;
  // The deviation of this file is not exact (ocxo totdev octave: up to 1.2e-2 off
  // the exact all-tau file beyond AF 128); the deviation is checked by *_alltau.
  bool skip_deviation = false;
};

std::ostream& operator<<(std::ostream& os, const Case& c) { return os << c.name; }

const std::vector<double>& Data(const std::string& file, Transform transform) {
  static std::map<std::string, std::vector<double>> cache;
  const std::string key = file + (transform == Transform::kOcxoFractional ? "#frac" : "");
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  std::vector<double> values = ReadDataFile(ReferencePath(file));
  if (transform == Transform::kOcxoFractional) {
    // README 2.4: y = (f - 1e7) / 1e7 (upstream frequency2fractional, mean 1e7).
    for (double& v : values) v = (v - 1.0e7) / 1.0e7;
  }
  return cache.emplace(key, std::move(values)).first->second;
}

double Rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

class Stable32 : public ::testing::TestWithParam<Case> {};

TEST_P(Stable32, ReproducesDeviationTermCountsAndBounds) {
  const Case& c = GetParam();
  const std::vector<double>& data = Data(c.data, c.transform);
  ASSERT_GT(data.size(), 100u) << c.data;
  const std::vector<Stable32Row> rows = ReadStable32(ReferencePath(c.result));
  ASSERT_GT(rows.size(), 3u) << c.result;

  AllanOptions options;
  options.statistic = c.statistic;
  options.phase_input = c.phase;
  for (const Stable32Row& r : rows) options.averaging_factors.push_back(r.af);
  options.compute_intervals = c.ci != Ci::kNone;
  options.edf_method = EdfMethod::kGreenhallRiley;  // Stable32's EDF
  if (c.ci == Ci::kAlphaZero) options.alpha_override = {0};
  if (c.ci == Ci::kFileAlpha) {
    for (const Stable32Row& r : rows) options.alpha_override.push_back(r.alpha);
  }
  AllanSummary summary;
  auto curve = ComputeAllanCurve(data, 1.0 / c.tau0, options, &summary);
  ASSERT_TRUE(curve.has_value()) << curve.error().message;
  ASSERT_EQ(curve->size(), rows.size()) << "clipped: " << summary.clip_message;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Stable32Row& r = rows[k];
    SCOPED_TRACE("AF " + std::to_string(r.af));
    EXPECT_EQ(curve->m[k], r.af);
    EXPECT_LT(Rel(curve->tau_s[k], r.tau), 1e-4);
    EXPECT_EQ(curve->term_count[k], r.count);
    if (!c.skip_deviation) {
      EXPECT_LT(Rel(curve->deviation[k], r.sigma), c.dev_tol) << curve->deviation[k] << " vs " << r.sigma;
    }
    // TOTVAR's EDF is defined for white, flicker and RW FM only (SP 1065 Table 7);
    // Stable32's choice for PM noise is undocumented (gps AF 65536, alpha 1, is
    // 2e-3 off the simple-formula EDF we use, as allantools does): not compared.
    const bool totvar_pm = c.statistic == AllanStatistic::kTotal && r.alpha > 0;
    if (c.ci != Ci::kNone && r.min_sigma > 0.0 && !totvar_pm) {
      const double ref = c.ci_as_ratio ? r.sigma : 1.0;
      const double dev = c.ci_as_ratio ? curve->deviation[k] : 1.0;
      EXPECT_LT(Rel(curve->deviation_low[k] / dev, r.min_sigma / ref), c.ci_tol)
          << curve->deviation_low[k] << " vs " << r.min_sigma << " edf " << curve->edf[k];
      EXPECT_LT(Rel(curve->deviation_high[k] / dev, r.max_sigma / ref), c.ci_tol)
          << curve->deviation_high[k] << " vs " << r.max_sigma << " edf " << curve->edf[k];
    }
  }
  if (c.grid.has_value()) {
    const long long n = static_cast<long long>(data.size()) - (c.phase ? 1 : 0);
    auto grid = MakeTauGrid(*c.grid, 10, c.statistic, n);
    ASSERT_TRUE(grid.has_value());
    EXPECT_EQ(grid->m, options.averaging_factors) << "our grid differs from Stable32's";
  }
}

constexpr auto kO = AllanStatistic::kOverlapping;
constexpr auto kA = AllanStatistic::kNonOverlapping;
constexpr auto kM = AllanStatistic::kModified;
constexpr auto kH = AllanStatistic::kOverlappingHadamard;
constexpr auto kT = AllanStatistic::kTotal;
constexpr auto kOct = TauGridKind::kOctave;
constexpr auto kDec = TauGridKind::kDecade;
constexpr auto kNo = Transform::kNone;
constexpr auto kFrac = Transform::kOcxoFractional;
constexpr const char* kPhaseDat = "phasedat/PHASE.DAT";
constexpr const char* kCs = "Cs5071A/5071A_phase.txt.gz";
constexpr const char* kGps = "gps/gps_1pps_phase_data.txt.gz";
constexpr const char* kTic = "Keysight53230A_ti_noise_floor/tic_phase.txt";
constexpr const char* kOcxo = "ocxo/ocxo_frequency.txt";
constexpr const char* kPink = "pink_frequency/pink_frequency.txt";

const Case kCases[] = {
    // PHASE.DAT (NBS14 as phase): all-tau files (no CI), octave files with CI at alpha = 0.
    {"PhaseDatAdevAll", "phasedat/phase_dat_adev.txt", kPhaseDat, kA, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PhaseDatOadevAll", "phasedat/phase_dat_oadev.txt", kPhaseDat, kO, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PhaseDatMdevAll", "phasedat/phase_dat_mdev.txt", kPhaseDat, kM, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PhaseDatOhdevAll", "phasedat/phase_dat_ohdev.txt", kPhaseDat, kH, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PhaseDatTotdevAll", "phasedat/phase_dat_totdev.txt", kPhaseDat, kT, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PhaseDatAdevOctave", "phasedat/phase_dat_adev_octave.txt", kPhaseDat, kA, true, 1, kNo, 1e-4, Ci::kAlphaZero,
     1e-3, kOct},
    {"PhaseDatOadevOctave", "phasedat/phase_dat_oadev_octave.txt", kPhaseDat, kO, true, 1, kNo, 1e-4, Ci::kAlphaZero,
     1e-3, kOct},
    {"PhaseDatMdevOctave", "phasedat/phase_dat_mdev_octave.txt", kPhaseDat, kM, true, 1, kNo, 1e-4, Ci::kAlphaZero,
     1e-3, kOct},
    {"PhaseDatOhdevOctave", "phasedat/phase_dat_ohdev_octave.txt", kPhaseDat, kH, true, 1, kNo, 1e-4, Ci::kAlphaZero,
     1e-3, kOct},
    {"PhaseDatTotdevOctave", "phasedat/phase_dat_totdev_octave.txt", kPhaseDat, kT, true, 1, kNo, 1e-4, Ci::kAlphaZero,
     1e-3, kOct},
    // Cs 5071A: decade files with CI from the file's alpha; many-tau files.
    {"CsAdevDecade", "Cs5071A/adev_decade.txt", kCs, kA, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kDec},
    {"CsOadevDecade", "Cs5071A/oadev_decade.txt", kCs, kO, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kDec},
    {"CsMdevDecade", "Cs5071A/mdev_decade.txt", kCs, kM, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kDec},
    {"CsOhdevDecade", "Cs5071A/ohdev_decade.txt", kCs, kH, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kDec},
    {"CsTotdevDecade", "Cs5071A/totdev_decade.txt", kCs, kT, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kDec},
    {"CsAdevAll", "Cs5071A/adev_all.txt", kCs, kA, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"CsOadevAll", "Cs5071A/oadev_all.txt", kCs, kO, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"CsMdevAll", "Cs5071A/mdev_all.txt", kCs, kM, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"CsOhdevAll", "Cs5071A/ohdev_all.txt", kCs, kH, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"CsTotdevAll", "Cs5071A/totdev_all.txt", kCs, kT, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    // GPS 1 PPS: mixed noise types.
    {"GpsAdevDecade", "gps/stable32_ADEV_decade.txt", kGps, kA, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kDec},
    {"GpsOadevOctave", "gps/stable32_OADEV_octave.txt", kGps, kO, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kOct},
    {"GpsMdevOctave", "gps/stable32_MDEV_octave.txt", kGps, kM, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kOct},
    {"GpsOhdevOctave", "gps/stable32_OHDEV_octave.txt", kGps, kH, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kOct},
    {"GpsTotdevOctave", "gps/stable32_TOTDEV_octave.txt", kGps, kT, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3, kOct},
    // Keysight 53230A noise floor (white PM).
    {"TicAdevAll", "Keysight53230A_ti_noise_floor/tic_adev.txt", kTic, kA, true, 1, kNo, 1e-4, Ci::kNone, 0, {}},
    {"TicOadevOctave", "Keysight53230A_ti_noise_floor/tic_oadev.txt", kTic, kO, true, 1, kNo, 1e-4, Ci::kFileAlpha,
     1e-3, kOct},
    {"TicMdevOctave", "Keysight53230A_ti_noise_floor/tic_mdev.txt", kTic, kM, true, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3,
     kOct},
    {"TicOhdevOctave", "Keysight53230A_ti_noise_floor/tic_ohdev.txt", kTic, kH, true, 1, kNo, 1e-4, Ci::kFileAlpha,
     1e-3, kOct},
    {"TicTotdevOctave", "Keysight53230A_ti_noise_floor/tic_totdev.txt", kTic, kT, true, 1, kNo, 1e-4, Ci::kFileAlpha,
     1e-3, kOct},
    // OCXO frequency data: the all-tau files (exact) and the octave files (Stable32 precision loss).
    {"OcxoAdevAll", "ocxo/stable32_adev_alltau.txt", kOcxo, kA, false, 1, kFrac, 1e-4, Ci::kNone, 0, {}},
    {"OcxoOadevAll", "ocxo/stable32_oadev_alltau.txt", kOcxo, kO, false, 1, kFrac, 1e-4, Ci::kNone, 0, {}},
    {"OcxoMdevAll", "ocxo/stable32_mdev_alltau.txt", kOcxo, kM, false, 1, kFrac, 1e-4, Ci::kNone, 0, {}},
    {"OcxoOhdevAll", "ocxo/stable32_ohdev_alltau.txt", kOcxo, kH, false, 1, kFrac, 1e-4, Ci::kNone, 0, {}},
    {"OcxoTotdevAll", "ocxo/stable32_totdev_alltau.txt", kOcxo, kT, false, 1, kFrac, 1e-4, Ci::kNone, 0, {}},
    {"OcxoAdevOctave", "ocxo/adev_octave.txt", kOcxo, kA, false, 1, kFrac, 2e-4, Ci::kFileAlpha, 1e-3, kOct, true},
    {"OcxoOadevOctave", "ocxo/oadev_octave.txt", kOcxo, kO, false, 1, kFrac, 2e-3, Ci::kFileAlpha, 1e-3, kOct, true},
    {"OcxoMdevOctave", "ocxo/mdev_octave.txt", kOcxo, kM, false, 1, kFrac, 2e-3, Ci::kFileAlpha, 1e-3, kOct, true},
    {"OcxoOhdevOctave", "ocxo/ohdev_octave.txt", kOcxo, kH, false, 1, kFrac, 2e-3, Ci::kFileAlpha, 1e-3, kOct, true},
    {"OcxoTotdevOctave", "ocxo/totdev_octave.txt", kOcxo, kT, false, 1, kFrac, 2e-3, Ci::kFileAlpha, 1e-3, kOct, true,
     true},
    // Simulated flicker FM, frequency data, tau0 = 42 s (s32_oadev_octave: tau0 = 1 s).
    {"PinkAdevAll", "pink_frequency/adev.txt", kPink, kA, false, 42, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PinkOadevAll", "pink_frequency/oadev.txt", kPink, kO, false, 42, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PinkMdevAll", "pink_frequency/mdev.txt", kPink, kM, false, 42, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PinkOhdevAll", "pink_frequency/ohdev.txt", kPink, kH, false, 42, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PinkTotdevAll", "pink_frequency/totdev_alpha0.txt", kPink, kT, false, 42, kNo, 1e-4, Ci::kNone, 0, {}},
    {"PinkOadevOctave", "pink_frequency/s32_oadev_octave.txt", kPink, kO, false, 1, kNo, 1e-4, Ci::kFileAlpha, 1e-3,
     kOct},
};

INSTANTIATE_TEST_SUITE_P(ReferenceFiles, Stable32, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

}  // namespace
}  // namespace sn
