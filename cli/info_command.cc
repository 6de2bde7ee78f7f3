// sensornoise info REC.h5 [--json]: every signal with shape, type, rate, units,
// duration, storage, timestamp quality and non-finite samples.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <string>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "lib/recording.h"

#include "workbench/channel_analysis.h"
#include "workbench/result/results_json.h"

namespace sn::cli {
namespace {

struct InfoOptions {
  std::string input;
  std::vector<std::string> datasets;
  std::optional<double> rate_hz;
  bool json = false;
  bool allow_gaps = false;
};

std::string ShapeText(const SignalInfo& s) {
  std::string out = "(";
  for (std::size_t i = 0; i < s.shape.size(); ++i) out += (i ? ", " : "") + std::to_string(s.shape[i]);
  return out + ")" + (s.axes_first ? " axes first" : "");
}

std::string Seconds(double s) {
  char buf[64];
  if (s >= 3600.0)
    std::snprintf(buf, sizeof buf, "%.6g s (%.2f h)", s, s / 3600.0);
  else
    std::snprintf(buf, sizeof buf, "%.6g s", s);
  return buf;
}

Status Run(const InfoOptions& o) {
  RecordingOptions ro;
  ro.datasets = o.datasets;
  ro.rate_hz = o.rate_hz;
  ro.check_timestamps = false;
  auto rec = InspectRecording(o.input, ro);
  if (!rec) return std::unexpected(rec.error());
  nlohmann::json json;
  json["path"] = rec->path;
  json["size_bytes"] = rec->file_size_bytes;
  json["signals"] = nlohmann::json::array();
  SampleBuffer buffer;
  std::string text = "recording " + rec->path + " (" + std::to_string(rec->file_size_bytes) + " bytes)\n";
  bool samples_checksummed = true;
  for (const SignalInfo& s : rec->signals) samples_checksummed = samples_checksummed && s.checksummed;
  json["checksums"] = {{"metadata", rec->metadata_checksummed}, {"samples", samples_checksummed}};
  if (rec->metadata_checksummed && samples_checksummed) {
    text += "checksums   metadata and samples checksummed: corruption is detected when read\n";
  } else {
    text += std::string("checksums   note: ") +
            (rec->metadata_checksummed ? "samples"
             : samples_checksummed     ? "metadata"
                                       : "metadata and samples") +
            " not checksummed (an older or foreign writer): corruption there goes undetected; "
            "`sensornoise import` or `simulate` write checksummed files\n";
  }
  for (const SignalInfo& s : rec->signals) {
    nlohmann::json js;
    js["path"] = s.path;
    js["shape"] = s.shape;
    js["axes_first"] = s.axes_first;
    js["type"] = s.element_type;
    js["samples"] = s.samples;
    js["axes"] = s.axes;
    js["units"] = s.units;
    js["sample_rate_hz"] = s.sample_rate_hz;
    js["rate_source"] = s.rate_source;
    if (s.measured_rate_hz > 0.0) js["measured_sample_rate_hz"] = s.measured_rate_hz;
    if (!s.rate_note.empty()) js["rate_note"] = s.rate_note;
    js["duration_s"] = s.duration_s();
    js["storage"] = s.storage;
    js["compressed"] = s.compressed;
    if (s.is_integer) {
      js["scale_factor"] = s.scale_factor;
      js["offset"] = s.offset;
    }
    char rate[64];
    std::snprintf(rate, sizeof rate, "%.9g Hz", s.sample_rate_hz);
    text += "signal " + s.path + "\n";
    text += "  shape       " + ShapeText(s) + ", " + s.element_type +
            (s.is_integer ? " counts x " + std::to_string(s.scale_factor) + " + " + std::to_string(s.offset) : "") +
            "\n";
    text += "  samples     " + std::to_string(s.samples) + " per axis, axes ";
    for (std::size_t i = 0; i < s.axes.size(); ++i) text += (i ? "," : "") + s.axes[i];
    text += "\n  units       " + (s.units.empty() ? std::string("(none given)") : s.units) + "\n";
    text += "  rate        " + std::string(rate) + " (from " + s.rate_source + ")\n";
    if (s.measured_rate_hz > 0.0 && s.rate_source.rfind("time stamps", 0) != 0 &&
        s.rate_source.rfind("mean step", 0) != 0)
      text += "  measured    " + FormatNumber(s.measured_rate_hz) + " Hz from the mean step of " + s.time.path + "\n";
    if (!s.rate_note.empty()) text += "  rate note   " + s.rate_note + "\n";
    text += "  duration    " + Seconds(s.duration_s()) + "\n";
    text += "  storage     " + s.storage +
            (s.compressed ? " (compressed: reads at ~0.2 GB/s per thread against ~10 GB/s uncompressed)" : "") + "\n";
    if (s.time.present) {
      const TimestampQuality& q = s.time;
      nlohmann::json jt = {{"path", q.path},
                           {"nominal_period_s", q.nominal_period_s},
                           {"mean_period_s", q.mean_period_s},
                           {"jitter_rms_s", q.jitter_rms_s},
                           {"max_step_s", q.max_step_s},
                           {"gaps", q.gaps},
                           {"first_gap", q.first_gap},
                           {"duplicates", q.duplicates},
                           {"first_duplicate", q.first_duplicate},
                           {"out_of_order", q.out_of_order},
                           {"first_out_of_order", q.first_out_of_order}};
      js["time"] = jt;
      char line[256];
      std::snprintf(line, sizeof line, "  time        %s: step %.6g s, jitter rms %.3g s, max step %.6g s\n",
                    q.path.c_str(), q.nominal_period_s, q.jitter_rms_s, q.max_step_s);
      text += line;
      auto issue = [&](const char* what, long long count, long long first) {
        if (count > 0)
          text += "  time        " + std::to_string(count) + " " + what + ", first at index " + std::to_string(first) +
                  "\n";
      };
      issue("gaps > 1.5 periods", q.gaps, q.first_gap);
      issue("duplicate stamps", q.duplicates, q.first_duplicate);
      issue("out-of-order stamps", q.out_of_order, q.first_out_of_order);
    }
    js["non_finite"] = nlohmann::json::array();
    for (int a = 0; a < s.axis_count(); ++a) {
      auto scan = ReadChannel(*rec, s, a, buffer);
      if (!scan) return std::unexpected(scan.error());
      js["non_finite"].push_back({{"axis", s.axes[a]},
                                  {"nan", scan->nan_count},
                                  {"first_nan", scan->first_nan},
                                  {"inf", scan->inf_count},
                                  {"first_inf", scan->first_inf}});
      if (scan->AllFinite()) {
        ChannelAnalysis screened;
        screened.sample_rate_hz = s.sample_rate_hz;
        ScreenChannel(buffer.span(), s.sample_rate_hz, RobustMode::kOff, screened);
        nlohmann::json sj = ScreeningToJson(screened);
        sj["axis"] = s.axes[a];
        js["resolution"].push_back(sj["resolution"]);
        js["outliers"].push_back(sj["outliers"]);
        js["shocks"].push_back(sj["shocks"]);
        js["warmup"].push_back(sj["warmup"]);
        for (const char* key : {"resolution", "outliers", "warmup"}) js[key].back()["axis"] = s.axes[a];
        const Resolution& r = screened.resolution;
        char line[512];
        if (r.quantized)
          std::snprintf(line, sizeof line, "  %-11s %lld distinct values, LSB %.6g %s\n", s.axes[a].c_str(), r.distinct,
                        r.lsb, s.units.c_str());
        else
          std::snprintf(line, sizeof line, "  %-11s %s%lld distinct values (not quantized)\n", s.axes[a].c_str(),
                        r.distinct_capped ? "more than " : "", r.distinct_capped ? r.distinct - 1 : r.distinct);
        text += line;
        const OutlierScan& o = screened.outliers;
        std::snprintf(line, sizeof line,
                      "  %-11s %lld outliers (%.3g %%) beyond %.3g robust sigma (%.4g %s), largest %.3g sigma%s\n", "",
                      o.count, 100.0 * o.fraction, o.threshold_sigma, o.robust_sigma, s.units.c_str(), o.largest_sigma,
                      o.far_above_gaussian() ? "; far above Gaussian: robust mode is on by default" : "");
        text += line;
        for (const std::string& w : screened.warnings) text += "  " + std::string(13, ' ') + w + "\n";
      }
      if (!scan->AllFinite())
        text += "  " + s.axes[a] + ": " + std::to_string(scan->nan_count) + " NaN (first " +
                std::to_string(scan->first_nan) + "), " + std::to_string(scan->inf_count) + " Inf (first " +
                std::to_string(scan->first_inf) + ")\n";
    }
    json["signals"].push_back(js);
  }
  const std::string out = o.json ? json.dump(2) + "\n" : text;
  std::fwrite(out.data(), 1, out.size(), stdout);
  std::fflush(stdout);
  // Facts first, then the verdict on the timestamps (docs/formats.md, Recordings).
  return CheckTimestamps(*rec, o.allow_gaps);
}

}  // namespace

void RegisterInfoCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags&) {
  auto options = std::make_shared<InfoOptions>();
  CLI::App* app = root.add_subcommand("info", "describe the signals of a recording");
  app->add_option("input", options->input, "recording (.h5)")->required();
  app->add_option("--dataset", options->datasets, "dataset path to describe (repeatable)");
  app->add_option("--rate", options->rate_hz, "sample rate [Hz] when the file has none")
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_flag("--json", options->json, "machine-readable output");
  app->add_flag("--allow-gaps", options->allow_gaps, "do not fail on time gaps");
  commands.push_back({app, [options] { return Run(*options); }});
}

}  // namespace sn::cli
