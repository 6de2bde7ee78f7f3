// The result of a run as one value: what results.json holds (docs/results.md),
// typed. The pipeline fills it from the stages' hand-off types; results.json
// is written and read by one codec (workbench/result/run_result_json.h); the
// report, the fleet and the Python module read it through that codec.
//
// A record holds what the file holds, no more: it is lossless for the file
// (write, read, write gives the same bytes), so a value that the file stores in
// a derived form (a band's bounds in the signal's units, a missing value as
// null) is kept in that form here. Where a stage's own type is exactly what the
// file stores (an Allan curve, a PSD, a fitted model) that type is used; a
// FitResult read back from a file has no raw fit (`allan_fit`), which no file
// carries.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fitters/noise_fit.h"
#include "lib/allan_curve.h"
#include "lib/recording.h"
#include "workbench/result/analysis_result.h"
#include "workbench/result/spec_check.h"

namespace sn {

struct ToolRecord {
  std::string name = "sensornoise";
  std::string version;
};

/// The recording block: the file and its signals (SignalInfo's stored fields).
struct RecordingRecord {
  std::string path;  ///< as given, or the demo's published name
  std::uint64_t size_bytes = 0;
  double sample_rate_hz = 0.0;  ///< of the first signal
  long long samples = 0;        ///< of the first signal
  std::optional<std::string> sha256;
  std::vector<SignalInfo> signals;
  /// samples / sample_rate_hz, as written (0 without a rate).
  [[nodiscard]] double duration_s() const;
};

/// An ADEV comparison of the validation ("corrected_band", "innovation_band")
/// as stored: the bounds in the curve's units (ratio x expected).
struct BandRecord {
  std::string name;
  std::vector<double> tau_s, adev, expected, accept_low, accept_high;
  std::vector<bool> tested, apart;
  int above = 0, below = 0;
};

struct WhitenessRecord {
  std::vector<long long> lags;
  std::vector<double> autocorrelation;
  double bound = 0.0, limit = 0.0, expected_lag1 = 0.0;
  int outside = 0;
  double ljung_box = 0.0;
  int ljung_box_lags = 0;
  double ljung_box_p_value = 1.0;
};

struct TruthRecord {
  double bias_rmse = 0.0, predicted_rms = 0.0;
  /// Absent for the smoother's comparison, which has no NEES.
  std::optional<double> nees_mean, nees_low, nees_high, effective_samples;
};

/// The flicker (bias instability) approximation of the filter's model.
struct FlickerRecord {
  long long gm_terms = 0;
  double tau_min_s = 0.0, tau_max_s = 0.0, worst_relative_error = 0.0, worst_error_tau_s = 0.0;
};

/// The `validation` block: the verdict and the statistics behind it
/// (docs/results.md, "Validation"). A channel that was not validated has
/// verdict "not validated", its reasons, and nothing else (`validated` false).
struct ValidationRecord {
  std::string verdict;  ///< "pass" | "fail" | "not validated"
  std::vector<std::string> reasons;
  bool validated = false;
  std::vector<std::string> notes;
  double judged_from_tau_s = 0.0;
  std::optional<double> expected_nis;  ///< written when judged_from_tau_s > 0
  double nis_mean = 0.0, nis_low = 0.0, nis_high = 0.0, nis_confidence = 0.0;
  double nis_accept_low = 0.0, nis_accept_high = 0.0;
  int tests = 0;
  double family_wise_level = 0.0, nis_floor = 0.0, adev_floor = 0.0, autocorrelation_floor = 0.0;
  double test_level = 0.0;
  double bias_gain = 0.0, innovation_variance = 0.0, time_constant_s = 0.0;  ///< the filter's steady state
  AllanCurve allan_after;                                                    ///< ADEV of the Kalman-corrected signal
  BandRecord corrected_band, innovation_band;
  WhitenessRecord whiteness;
  std::optional<TruthRecord> truth, smoother_truth;
  double final_bias = 0.0, final_bias_std = 0.0;
  std::optional<FlickerRecord> bias_instability_approximation;
  [[nodiscard]] bool pass() const { return verdict == "pass"; }
};

struct ChannelTimings {
  double analysis = 0.0, fit = 0.0, validation = 0.0;  ///< wall seconds
};

/// One channel: its analysis, and after a fit its model and read-off figures,
/// validation, spec checks and timings.
/// The drift a channel's model means (lib/drift.h): the 1-sigma error of the
/// integrated signal at each horizon, under the fitted model and under the
/// model each consumer family is given by its export (filter_export.h).
struct DriftRecord {
  std::string quantity;  ///< "angle" (a gyro), "velocity" or "position" (an accelerometer)
  std::string units;     ///< of the integral: "rad", "m/s", "m", or "<units>*s" ...
  int order = 1;         ///< 1: the integral, 2: the double integral
  std::vector<double> horizon_s;
  std::vector<double> full;  ///< under the fitted model
  /// Under each consumer family's model: {name, sigma per horizon}.
  std::vector<std::pair<std::string, std::vector<double>>> consumers;
  std::vector<std::string> left_out;  ///< terms not in a 1-sigma drift (lib/drift.h)
};

/// The principled factor a consumer family's values need (exports/inflation.h).
struct InflationRecord {
  std::string consumer;  ///< the DriftRecord consumer name it applies to
  double factor = 1.0;   ///< >= 1
  std::string reasoning;
  double horizon_from_s = 0.0, horizon_to_s = 0.0, confidence = 0.0;
};

struct ChannelRecord {
  ChannelAnalysis analysis;
  /// False when the file has no fft_lines: the line search was not run (a
  /// partial file); the writer always writes the lines found.
  bool line_search = true;
  /// The fit (noise_model, fit, classical blocks); the model's bias is the
  /// record mean (analysis.mean), as written.
  std::optional<FitResult> fit;
  std::optional<ValidationRecord> validation;
  std::optional<std::vector<SpecCheck>> spec;
  std::optional<ChannelTimings> timings;
  std::vector<DriftRecord> drift;          ///< empty when not computed (no usable fit)
  std::vector<InflationRecord> inflation;  ///< per consumer family; empty with the drift
};

/// The run's verdict against a spec (--spec), over every channel.
struct SpecSummaryRecord {
  std::string path;
  double confidence = 0.0;
  std::string verdict;  ///< "pass" | "fail" | "inconclusive"
  std::vector<std::string> signals_missing;
};

struct StreamedRecord {
  long long block_samples = 0, exact_oadev_up_to_m = 0, stride_above = 0, head_samples = 0;
};

/// How the run was made: the command line, the options and the timings.
struct ProvenanceRecord {
  std::string command_line;
  /// The analysis and fit settings as given (AnalysisSettings/FitSettings
  /// Describe()): descriptive echoes, kept as written.
  nlohmann::json analysis_options, fit_options;
  std::string model;  ///< "auto" or the spec
  int max_gm = 0;
  int bootstrap = 0;
  int jobs = 0;
  double max_memory_gb = 0.0;
  int channels_at_once = 0;
  std::optional<StreamedRecord> streamed;
  int threads_per_channel = 0;
  bool smoother = false;
  std::optional<double> demo_simulation_s;  ///< the demo's in-process simulation
  double total_before_report_s = 0.0;
};

/// results.json as one value.
struct RunResult {
  ToolRecord tool;
  RecordingRecord recording;
  std::vector<ChannelRecord> channels;
  /// Format name -> the file's text, or "not written: <reason>"; present (maybe
  /// empty) after a run, absent after `analyze`.
  std::optional<std::vector<std::pair<std::string, std::string>>> exports;
  std::optional<SpecSummaryRecord> spec;
  std::optional<ProvenanceRecord> provenance;
};

/// The recording block of `recording` (tool and channels are the caller's).
RecordingRecord RecordingRecordOf(const RecordingInfo& recording);

}  // namespace sn
