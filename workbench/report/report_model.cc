#include "workbench/report/report_model.h"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "workbench/result/run_result_json.h"

namespace sn::report {
namespace {

using json = nlohmann::json;

std::string ScalarText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "null";
  if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
  return v.dump();
}

// Flattens an object (or a scalar, as one row keyed `prefix`) into key/value rows.
void Flatten(const json& v, const std::string& prefix, std::vector<KeyValue>& out) {
  if (v.is_object()) {
    for (const auto& [key, value] : v.items()) {
      Flatten(value, prefix.empty() ? key : prefix + "." + key, out);
    }
    return;
  }
  if (v.is_array()) {
    const bool scalars = std::all_of(v.begin(), v.end(), [](const json& e) { return !e.is_object() && !e.is_array(); });
    if (scalars && v.size() <= 16) {
      std::string text;
      for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + ScalarText(v[i]);
      out.push_back({prefix, "[" + text + "]"});
    } else if (scalars) {
      out.push_back({prefix, fmt::format("[{} values]", v.size())});
    } else {
      for (std::size_t i = 0; i < v.size(); ++i) Flatten(v[i], fmt::format("{}[{}]", prefix, i), out);
    }
    return;
  }
  out.push_back({prefix.empty() ? "value" : prefix, ScalarText(v)});
}

std::vector<KeyValue> Flattened(const json* v) {
  std::vector<KeyValue> out;
  if (v != nullptr) Flatten(*v, "", out);
  return out;
}

// Drops the "[N values]" rows of long arrays (curves, autocorrelation sequences):
// they are figures, not table cells.
std::vector<KeyValue> WithoutLongArrays(std::vector<KeyValue> rows) {
  std::erase_if(rows, [](const KeyValue& kv) {
    return kv.value.size() > 8 && kv.value.front() == '[' && kv.value.ends_with(" values]");
  });
  return rows;
}

DeviationCurve CurveOf(const AllanCurve& c) {
  DeviationCurve out;
  out.statistic = c.statistic;
  out.tau_s = c.tau_s;
  out.deviation = c.deviation;
  out.low = c.deviation_low;
  out.high = c.deviation_high;
  out.edf = c.edf;
  return out;
}

ClassicalReadOff ReadOffOf(const ClassicalFigures& c) {
  ClassicalReadOff r;
  if (c.white_density) r.n = c.white_density, r.n_tau_s = c.white_tau_s;
  if (c.bias_instability) r.b = c.bias_instability, r.b_tau_s = c.bias_instability_tau_s;
  if (c.random_walk) r.k = c.random_walk, r.k_tau_s = c.random_walk_tau_s;
  return r;
}

// The verdict and its statistics; every scalar the view does not name is kept
// as a row of `written`, the block as the codec writes it.
ValidationResult ValidationOf(const ValidationRecord& v, json written) {
  ValidationResult out;
  out.verdict = v.verdict;
  out.reasons = v.reasons;
  if (!v.validated) return out;
  out.nis_mean = v.nis_mean;
  out.nis_low = v.nis_low;
  out.nis_high = v.nis_high;
  out.nis_confidence = v.nis_confidence;
  out.nis_accept_low = v.nis_accept_low;
  out.nis_accept_high = v.nis_accept_high;
  out.notes = v.notes;
  out.allan_after = CurveOf(v.allan_after);
  out.predicted_white.tau_s = v.corrected_band.tau_s;
  out.predicted_white.deviation = v.corrected_band.expected;
  out.corrected_band.tau_s = v.corrected_band.tau_s;
  out.corrected_band.low = v.corrected_band.accept_low;
  out.corrected_band.high = v.corrected_band.accept_high;
  out.whiteness = WithoutLongArrays(Flattened(&written["whiteness"]));
  for (const char* key : {"verdict", "reasons", "notes", "nis_mean", "nis_low", "nis_high", "nis_confidence",
                          "nis_accept", "whiteness", "allan_after", "predicted_white"})
    written.erase(key);
  out.other = WithoutLongArrays(Flattened(&written));
  return out;
}

ChannelResult ChannelOf(const ChannelRecord& c, const json& written) {
  const ChannelAnalysis& a = c.analysis;
  ChannelResult ch;
  ch.name = a.name;
  ch.units = a.units;
  if (!a.allan.empty()) ch.allan = CurveOf(a.allan[0]);
  if (!a.psd.binned_freq_hz.empty()) ch.psd = PsdCurve{a.psd.binned_freq_hz, a.psd.binned_density};
  if (c.line_search) {
    std::vector<FftLine> lines;
    for (const SpectralLine& l : a.lines) lines.push_back({l.freq_hz, l.amplitude, l.snr_db});
    ch.fft_lines = std::move(lines);
  }
  ch.warnings = a.warnings;
  if (c.fit) {
    ch.noise_model = c.fit->model;
    ch.noise_model->bias = Parameter{a.mean};
    ch.classical = ReadOffOf(c.fit->classical);
    ch.precision = c.fit->precision;
    if (c.fit->psd.performed && !c.fit->psd.agree) ch.psd_disagreement = c.fit->psd.summary;
    const FitQuality& q = c.fit->quality;
    if (!q.ratio.empty()) {
      FitQualityCurve fq;
      fq.tau_s = ch.allan.tau_s;
      fq.ratio = q.ratio;
      fq.low = q.low;
      fq.high = q.high;
      fq.worst_ratio = q.worst_ratio;
      fq.worst_tau_s = q.worst_tau_s;
      fq.outside = q.outside_count;
      fq.judged = q.judged_count;
      ch.fit_quality = std::move(fq);
    }
  }
  if (c.validation) ch.validation = ValidationOf(*c.validation, written.at("validation"));
  if (c.spec) ch.spec = *c.spec;
  ch.drift = c.drift;
  ch.inflation = c.inflation;
  return ch;
}

}  // namespace

std::string StatisticName(std::string_view statistic) {
  if (statistic == "oadev") return "overlapping Allan deviation";
  if (statistic == "adev") return "Allan deviation";
  if (statistic == "mdev") return "modified Allan deviation";
  if (statistic == "ohdev") return "overlapping Hadamard deviation";
  if (statistic == "hdev") return "Hadamard deviation";
  if (statistic == "totdev") return "total deviation";
  return std::string(statistic);
}

std::string ChannelResult::Signal() const {
  const auto slash = name.rfind('/');
  return slash == std::string::npos ? name : name.substr(0, slash);
}

std::string ChannelResult::Axis() const {
  const auto slash = name.rfind('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

std::vector<std::string> ReportData::Signals() const {
  std::vector<std::string> out;
  for (const ChannelResult& c : channels) {
    const std::string s = c.Signal();
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

std::vector<const ChannelResult*> ReportData::ChannelsOf(std::string_view signal) const {
  std::vector<const ChannelResult*> out;
  for (const ChannelResult& c : channels) {
    if (c.Signal() == signal) out.push_back(&c);
  }
  return out;
}

ReportData ReportDataOf(const RunResult& run) {
  ReportData data;
  if (!run.tool.name.empty()) data.tool_name = run.tool.name;
  data.tool_version = run.tool.version;
  // The free-form parts (signals, options, timings, the validation's
  // statistics) as rows of what the codec writes, serialised once.
  const json written = RunResultToJson(run);
  const RecordingRecord& rec = run.recording;
  data.recording.path = rec.path;
  data.recording.sha256 = rec.sha256.value_or("");
  // A file without them (made by hand) reads as 0: shown as not given.
  if (rec.size_bytes > 0) data.recording.size_bytes = static_cast<long long>(rec.size_bytes);
  if (rec.samples > 0) data.recording.samples = rec.samples;
  if (rec.sample_rate_hz > 0) {
    data.recording.sample_rate_hz = rec.sample_rate_hz;
    data.recording.duration_s = rec.duration_s();
  }
  for (const json& s : written["recording"]["signals"]) data.recording.signals.push_back(Flattened(&s));
  for (std::size_t i = 0; i < run.channels.size(); ++i)
    data.channels.push_back(ChannelOf(run.channels[i], written["channels"][i]));
  if (run.provenance) {
    Provenance p;
    p.command_line = run.provenance->command_line;
    p.options = Flattened(&written["provenance"]["options"]);
    p.timings_s = Flattened(&written["provenance"]["timings_s"]);
    data.provenance = std::move(p);
  }
  if (run.exports)
    for (const auto& [format, text] : *run.exports) data.exports[format] = text;
  return data;
}

Expected<ReportData> ReportDataOf(Expected<RunResult> run, std::string_view source) {
  if (!run) return std::unexpected(run.error());
  if (run->channels.empty()) return InputError(fmt::format("{}: channels: empty; nothing to report", source));
  return ReportDataOf(*run);
}

Expected<ReportData> ParseResults(std::string_view json_text, std::string_view source) {
  return ReportDataOf(ParseRunResult(json_text, std::string(source)), source);
}

Expected<ReportData> ReadResults(const std::filesystem::path& path) {
  return ReportDataOf(ReadRunResult(path), path.string());
}

}  // namespace sn::report
