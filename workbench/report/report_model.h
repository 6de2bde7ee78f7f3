// The report's view of a run: what the figures and the document draw, built
// from the run result (workbench/result/run_result.h) in memory. `run` hands
// its RunResult over; `report OUTDIR` reads OUTDIR/results.json through the one
// codec (workbench/result/run_result_json.h) first. The curves are kept as the
// report draws them (a deviation with its band) and the free-form parts
// (signal descriptions, options, timings, whiteness and the other validation
// statistics) as flattened key/value rows of what the codec writes.
//
// Only tool, recording, channels[].name/units/allan are required in the file;
// every other part is optional, so the report of an `analyze` run still works.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fitters/cramer_rao.h"
#include "lib/error.h"
#include "lib/noise_model.h"
#include "workbench/result/run_result.h"
#include "workbench/result/spec_check.h"

namespace sn::report {

/// One row of a free-form JSON object, flattened: nested keys joined by '.'.
struct KeyValue {
  std::string key;
  std::string value;  ///< the JSON value as text (strings unquoted)
};

/// A deviation curve against averaging time (before or after the Kalman correction).
struct DeviationCurve {
  std::string statistic = "oadev";  ///< oadev | adev | mdev | ohdev | totdev (lib/allan_curve.h)
  std::vector<double> tau_s;        ///< averaging time [s]
  std::vector<double> deviation;    ///< ADEV [units]
  std::vector<double> low;          ///< 68.3 % lower bound [units]; empty when absent
  std::vector<double> high;         ///< 68.3 % upper bound [units]; empty when absent
  std::vector<double> edf;          ///< equivalent degrees of freedom; empty when absent
  [[nodiscard]] bool empty() const { return tau_s.empty(); }
  [[nodiscard]] bool has_bounds() const { return !low.empty() && !high.empty(); }
};

/// The fitted model against the measured curve (results.json fit.quality):
/// measured / model ADEV at every tau of the curve, with the accepted range.
struct FitQualityCurve {
  std::vector<double> tau_s;
  std::vector<double> ratio;
  std::vector<double> low;
  std::vector<double> high;
  std::optional<double> worst_ratio;
  std::optional<double> worst_tau_s;
  std::optional<double> outside;
  std::optional<double> judged;
};

/// One-sided PSD, log-binned [units^2/Hz] against frequency [Hz].
struct PsdCurve {
  std::vector<double> freq_hz;
  std::vector<double> density;
};

struct FftLine {
  double freq_hz = 0.0;
  double amplitude = 0.0;  ///< peak amplitude [units]
  double snr_db = 0.0;
};

/// IEEE Std 952-1997 Annex C graphical read-off values (the "classical" method):
/// N on the -1/2 line at tau = 1 s, B from the flat floor (ADEV_min / 0.664) and
/// K on the +1/2 line at tau = 3 s.
struct ClassicalReadOff {
  std::optional<double> n;  ///< N [units/sqrt(Hz)]
  double n_tau_s = 1.0;     ///< where N was read [s]
  std::optional<double> b;  ///< B [units]
  double b_tau_s = 0.0;     ///< tau of the ADEV minimum [s]; 0 when unknown
  std::optional<double> k;  ///< K [units/sqrt(s)]
  double k_tau_s = 3.0;     ///< where K was read [s]
};

struct ValidationResult {
  std::string verdict;  ///< "pass" | "fail" (empty when absent)
  std::vector<std::string> reasons;
  std::optional<double> nis_mean;
  std::optional<double> nis_low;         ///< lower bound of the NIS mean
  std::optional<double> nis_high;        ///< upper bound of the NIS mean
  std::optional<double> nis_confidence;  ///< two-sided level of [nis_low, nis_high]
  std::optional<double> nis_accept_low;  ///< the verdict's NIS band (test level, practical floor)
  std::optional<double> nis_accept_high;
  std::vector<std::string> notes;  ///< remarks that are not reasons for the verdict
  DeviationCurve allan_after;      ///< ADEV of the Kalman-corrected signal
  DeviationCurve predicted_white;  ///< N sqrt(1-K)/sqrt(tau) (docs/theory.md, The Kalman bias estimator)
  /// The verdict's acceptance band for allan_after ("corrected_band": tau_s,
  /// accept_low, accept_high [units]); deviation empty. Empty when absent.
  DeviationCurve corrected_band;
  std::vector<KeyValue> whiteness;  ///< free-form whiteness statistics (long arrays left out)
  /// Every other scalar of the validation block, flattened ("steady_state.bias_gain",
  /// "truth.nees_mean", "corrected_band.above", ...); long arrays left out.
  std::vector<KeyValue> other;
};

struct ChannelResult {
  std::string name;   ///< "gyro/x"
  std::string units;  ///< "rad/s"
  DeviationCurve allan;
  std::optional<PsdCurve> psd;
  std::optional<std::vector<FftLine>> fft_lines;  ///< absent = not computed; empty = none found
  std::optional<NoiseModel> noise_model;
  std::optional<ClassicalReadOff> classical;
  std::optional<ValidationResult> validation;
  std::optional<FitQualityCurve> fit_quality;  ///< when results.json has fit.quality
  std::optional<PrecisionSummary> precision;   ///< the Cramér-Rao bounds for this record (fit.precision)
  std::vector<SpecCheck> spec;                 ///< the --spec checks of this channel (empty: no spec given)
  /// The Allan/PSD comparison's one line when the two fits disagree (fit.psd_fit.agree false).
  std::optional<std::string> psd_disagreement;
  std::vector<std::string> warnings;       ///< the analysers' warnings ("warnings": [...])
  std::vector<DriftRecord> drift;          ///< the integrated signal's predicted error (results.json drift)
  std::vector<InflationRecord> inflation;  ///< the principled factor per consumer family
  /// "gyro" for "gyro/x": the prefix before the last '/', or the whole name.
  [[nodiscard]] std::string Signal() const;
  /// "x" for "gyro/x"; the whole name when it has no '/'.
  [[nodiscard]] std::string Axis() const;
};

struct RecordingInfo {
  std::string path;
  std::optional<long long> size_bytes;
  std::string sha256;
  std::optional<double> sample_rate_hz;
  std::optional<long long> samples;
  std::optional<double> duration_s;
  std::vector<std::vector<KeyValue>> signals;  ///< one row set per signal entry
  std::vector<KeyValue> timestamp_quality;
};

struct Provenance {
  std::string command_line;
  std::vector<KeyValue> options;
  std::vector<KeyValue> timings_s;
};

struct ReportData {
  std::string tool_name = "sensornoise";
  std::string tool_version;
  RecordingInfo recording;
  std::vector<ChannelResult> channels;
  std::optional<Provenance> provenance;
  std::map<std::string, std::string> exports;  ///< format -> snippet text

  /// Signal names ("gyro", "accel") in first-appearance order.
  [[nodiscard]] std::vector<std::string> Signals() const;
  /// The channels of one signal, in file order.
  [[nodiscard]] std::vector<const ChannelResult*> ChannelsOf(std::string_view signal) const;
};

/// The view of a run result.
ReportData ReportDataOf(const RunResult& run);

/// The view of a results.json text or file, read through the codec: input
/// errors name the file and the JSON path ("results.json: channels[2].units:
/// missing (required)"); a result without a channel has nothing to report.
Expected<ReportData> ParseResults(std::string_view json_text, std::string_view source);
Expected<ReportData> ReadResults(const std::filesystem::path& path);

/// The plotted statistic's name for axis labels: "overlapping Allan deviation" for "oadev".
std::string StatisticName(std::string_view statistic);

}  // namespace sn::report
