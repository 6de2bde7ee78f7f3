#include "lib/workbench/pipeline.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <mutex>

#include "lib/atomic_file.h"
#include "lib/workbench/channel_analysis.h"
#include "lib/workbench/channel_fit.h"
#include "lib/workbench/channel_runner.h"
#include "lib/workbench/file_digest.h"
#include "lib/workbench/fit_json.h"
#include "lib/workbench/params_writer.h"
#include "lib/workbench/progress_note.h"
#include "lib/workbench/tool_version.h"
#include "lib/report/report.h"
#include <fmt/format.h>
#include "lib/workbench/results_json.h"
#include "lib/workbench/truth.h"
#include "lib/workbench/validation_json.h"
#include "lib/workbench/validation_step.h"
#include "lib/kalman/filter_export.h"
#include "lib/message_text.h"

namespace sn {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Everything one channel contributes.
struct ChannelOutcome {
  nlohmann::json json;
  ParamsChannel params;
  bool fit_usable = true;
  std::string fit_problem;
  bool pass = true;
  std::vector<SpecCheck> spec;
  double seconds_analysis = 0.0, seconds_fit = 0.0, seconds_validation = 0.0;
  std::string summary;
};

std::string Summary(const std::string& name, const std::string& units, const FitResult& fit, double tau0_s,
                    const std::string& verdict) {
  char buf[512];
  std::string out = name + ":";
  // N is the effective white level (white + front end) at taus above the front end.
  if (const double n = EffectiveWhiteDensity(fit.model, tau0_s); n > 0.0) {
    std::snprintf(buf, sizeof buf, " N %.4g %s/sqrt(Hz)", n, units.c_str());
    out += buf;
  }
  if (fit.classical.bias_instability) {
    std::snprintf(buf, sizeof buf, ", B %.4g %s (ADEV min at %.3g s)", *fit.classical.bias_instability, units.c_str(),
                  fit.classical.bias_instability_tau_s);
    out += buf;
  }
  for (std::size_t i = 0; i < fit.model.gauss_markov.size(); ++i) {
    const GaussMarkovTerm& gm = fit.model.gauss_markov[i];
    if (IsFrontEnd(gm, tau0_s)) {
      std::snprintf(buf, sizeof buf, ", front end T %.3g s", gm.correlation_time_s.value);
      out += buf;
      continue;
    }
    std::snprintf(buf, sizeof buf, ", GM sigma %.4g %s T %.4g s%s", gm.sigma.value, units.c_str(),
                  gm.correlation_time_s.value,
                  i < fit.gauss_markov.size() && fit.gauss_markov[i].random_walk_like ? " (random-walk-like)" : "");
    out += buf;
  }
  if (fit.model.random_walk) {
    std::snprintf(buf, sizeof buf, ", K %.4g %s/sqrt(s)", fit.model.random_walk->value, units.c_str());
    out += buf;
  }
  return out + "; model " + fit.spec.ToString() + (fit.usable ? "" : " (fit NOT usable)") + "; verdict " + verdict;
}

bool IsInertial(const std::vector<ChannelModel>& channels) {
  for (const ChannelModel& c : channels) {
    const std::string signal = c.name.substr(0, c.name.find('/'));
    if (signal == "gyro" || signal == "accel") return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> PipelineOutputNames() {
  return {"results.json", "params.yaml", "kalibr_imu.yaml", "report.html", "report.md"};
}

Expected<PipelineSummary> RunPipeline(const PipelineOptions& o, OutputFolder& output) {
  const auto start = Clock::now();
  namespace fs = std::filesystem;
  const AnalysisOptions* analysis_options = &o.analysis;
  const FitOptions* fit_options = &o.fit;
  if (auto ok = o.fit.Validate(); !ok) return UsageError(ok.error().message);
  auto rec = InspectRecording(o.recording, o.recording_options);
  if (!rec) return std::unexpected(rec.error());
  if (o.spec)
    for (const SignalInfo& s : rec->signals)
      if (auto ok = CheckSpecUnits(*o.spec, s.name, s.units); !ok) return std::unexpected(ok.error());

  // The digest of a long file costs seconds: it runs beside the analysis.
  auto digest = std::async(std::launch::async, [&] { return Sha256OfFile(o.recording); });

  const int jobs = o.jobs > 0 ? o.jobs : DefaultJobs();
  const ChannelPlan plan = PlanChannels(*rec, jobs, o.max_memory_gb * 1e9, RecordingHasTruth(rec->path));
  ChannelProgress progress("run", static_cast<int>(ListChannels(*rec).size()), rec->signals[0].samples, o.progress);
  auto outcomes = ForEachChannel<ChannelOutcome>(
      *rec, plan, [&](const ChannelRef& ref, WorkerBuffers& buffers) -> Expected<ChannelOutcome> {
        const std::string name = ref.name();
        const std::string where = o.recording + ": " + name;
        ChannelOutcome out;
        Note(o.progress, "run " + name + ": analyse");
        auto t = Clock::now();
        auto analysis = AnalyzeChannel(buffers.samples, ref.signal->sample_rate_hz, *analysis_options,
                                       buffers.scratch, buffers.threads);
        if (!analysis) return std::unexpected(analysis.error().WithContext(where));
        analysis->name = name;
        analysis->units = ref.signal->units;
        out.seconds_analysis = Since(t);

        Note(o.progress, "run " + name + ": fit");
        t = Clock::now();
        auto fit = FitChannel(*analysis, buffers.samples.span(), *fit_options, o.refine);
        if (!fit) return std::unexpected(fit.error().WithContext(where));
        out.seconds_fit = Since(t);
        const NoiseModel model = FittedNoiseModel(*fit, analysis->mean);

        out.json = ChannelAnalysisToJson(*analysis);
        const nlohmann::json fj = FitResultToJson(*fit, analysis->mean, analysis->units);
        out.json["noise_model"] = fj["noise_model"];
        out.json["fit"] = fj["fit"];
        out.json["classical"] = fj["classical"];
        out.params.model = {name, ref.signal->units, model};
        out.params.extra["fit"] = fj["fit"];
        out.params.extra["classical"] = fj["classical"];
        out.fit_usable = fit->usable;
        if (!fit->usable) out.fit_problem = name + " (" + fit->termination + ": " + fit->message + ")";

        std::string verdict = "not validated";
        if (fit->usable && HasMeasurementNoise(model, 1.0 / ref.signal->sample_rate_hz)) {
          Note(o.progress, "run " + name + ": validate");
          t = Clock::now();
          auto v = ValidateOneChannel(*rec, ref, model, buffers, o.smoother);
          if (!v) return std::unexpected(v.error().WithContext(where));
          out.seconds_validation = Since(t);
          out.json["validation"] = ValidationToJson(*v);
          out.pass = v->result.pass;
          verdict = v->result.pass ? "pass" : "fail";
        } else {
          out.json["validation"] = {{"verdict", "not validated"},
                                    {"reasons", {fit->usable ? "the model has no white or quantization noise, so no "
                                                               "measurement noise for the filter"
                                                             : "the fit is not usable"}}};
        }
        out.summary = Summary(EscapeControl(name), EscapeControl(ref.signal->units), *fit, 1.0 / ref.signal->sample_rate_hz, verdict);
        if (o.spec) {
          SpecChannelInput input{name, ref.signal->units, 1.0 / ref.signal->sample_rate_hz, fit->model,
                                 analysis->allan.empty() ? nullptr : &analysis->allan[0], fit->classical};
          auto checks = CheckAgainstSpec(*o.spec, input);
          if (!checks) return std::unexpected(checks.error());
          // A fit that is not usable decides nothing.
          if (!fit->usable)
            for (SpecCheck& c : *checks) {
              c.verdict = SpecVerdict::kInconclusive;
              c.basis = "fit not usable; " + c.basis;
            }
          out.spec = std::move(*checks);
          out.json["spec"] = SpecChecksToJson(out.spec);
          if (!out.spec.empty()) out.summary += "; spec " + SpecChecksSummary(out.spec);
        }
        out.json["timings_s"] = {{"analysis", out.seconds_analysis}, {"fit", out.seconds_fit},
                                 {"validation", out.seconds_validation}};
        progress.Done(name, "done (" + verdict + ")");
        return out;
      });
  if (!outcomes) return std::unexpected(outcomes.error());

  // Results, parameter files and exports.
  nlohmann::json results = ResultsSkeleton(*rec);
  if (!o.recording_display.empty()) results["recording"]["path"] = o.recording_display;
  auto sha = digest.get();
  if (sha) results["recording"]["sha256"] = *sha;
  ParamsDocument params;
  params.recording_path = o.recording_display.empty() ? rec->path : o.recording_display;
  params.sample_rate_hz = rec->signals[0].sample_rate_hz;
  params.samples = rec->signals[0].samples;
  std::vector<std::string> unusable;
  bool all_pass = true;
  nlohmann::json timings = nlohmann::json::object();
  for (const auto& [label, seconds] : o.extra_timings_s) timings[label] = seconds;
  for (ChannelOutcome& c : *outcomes) {
    results["channels"].push_back(c.json);
    params.channels.push_back(c.params);
    if (!c.fit_usable) unusable.push_back(c.fit_problem);
    all_pass = all_pass && c.pass;
    timings["channels"][c.params.model.name] = c.json["timings_s"];
  }
  auto yaml = ParamsToYaml(params);
  if (!yaml) return std::unexpected(yaml.error());
  std::vector<ChannelModel> models;
  for (const ParamsChannel& p : params.channels) models.push_back(p.model);
  std::vector<ExportChannel> export_channels;
  for (const ChannelModel& c : models) export_channels.push_back({c.name, c.units, c.model});
  ExportOptions export_options;
  export_options.sample_rate_hz = params.sample_rate_hz;
  export_options.source = o.outdir + "/params.yaml";
  export_options.tool_version = ToolVersion();
  nlohmann::json exports = nlohmann::json::object();
  std::string kalibr;
  if (IsInertial(models) && unusable.empty()) {
    for (ExportFormat f : {ExportFormat::kKalibr, ExportFormat::kOpenVins, ExportFormat::kPx4, ExportFormat::kArduPilot,
                           ExportFormat::kGazebo, ExportFormat::kSdf}) {
      auto doc = RenderFilterExport(f, export_channels, export_options);
      if (doc) {
        exports[ExportFormatName(f)] = doc->text;
        if (f == ExportFormat::kKalibr) kalibr = doc->text;
      } else {
        exports[ExportFormatName(f)] = "not written: " + doc.error().message;
      }
    }
  }
  results["exports"] = exports;
  bool spec_fail = false;
  std::vector<std::string> spec_failures;
  if (o.spec) {
    std::vector<std::string> signals;
    for (const SignalInfo& sig : rec->signals) signals.push_back(sig.name);
    std::string overall = "pass";
    for (const ChannelOutcome& c : *outcomes)
      for (const SpecCheck& check : c.spec) {
        if (check.verdict == SpecVerdict::kFail) {
          overall = "fail";
          spec_failures.push_back(c.params.model.name + " " + check.key);
        } else if (check.verdict == SpecVerdict::kInconclusive && overall == "pass") {
          overall = "inconclusive";
        }
      }
    spec_fail = !spec_failures.empty();
    results["spec"] = {{"path", o.spec->path},
                       {"confidence", o.spec->confidence},
                       {"verdict", overall},
                       {"signals_missing", SpecSignalsMissing(*o.spec, signals)}};
  }
  timings["total_before_report"] = Since(start);
  results["provenance"] = {{"command_line", o.command_line},
                           {"options", {{"analysis", o.analysis_description},
                                        {"model", o.fit.auto_select ? std::string("auto") : o.fit.spec.ToString()},
                                        {"max_gm", o.fit.max_gauss_markov},
                                        {"bootstrap", o.fit.bootstrap},
                                        {"jobs", jobs},
                                        {"max_memory_gb", o.max_memory_gb},
                                        {"channels_at_once", plan.workers},
                                        {"threads_per_channel", plan.threads_per_channel},
                                        {"smoother", o.smoother}}},
                           {"timings_s", timings}};
  const fs::path dir = output.staging();
  if (auto ok = WriteFileAtomically((dir / "results.json").string(), results.dump(1) + "\n"); !ok) return std::unexpected(ok.error());
  if (auto ok = WriteFileAtomically((dir / "params.yaml").string(), *yaml); !ok) return std::unexpected(ok.error());
  if (!kalibr.empty())
    if (auto ok = WriteFileAtomically((dir / "kalibr_imu.yaml").string(), kalibr); !ok) return std::unexpected(ok.error());
  Note(o.progress, "run: report");
  std::error_code ec;
  auto report = report::WriteReport(dir);
  if (!report) return std::unexpected(report.error().WithContext(o.outdir));
  if (o.remove_recording_before_publish) fs::remove(o.recording, ec);
  if (auto published = output.Publish(); !published) return std::unexpected(published.error());
  // A kalibr_imu.yaml of an earlier run (replaceable: Open checked it) must not
  // stand beside results that say Kalibr would refuse this model.
  if (kalibr.empty()) fs::remove(output.folder() / "kalibr_imu.yaml", ec);

  PipelineSummary summary;
  for (const ChannelOutcome& c : *outcomes) summary.channel_lines.push_back(c.summary);
  summary.unusable = std::move(unusable);
  summary.all_pass = all_pass;
  summary.spec_fail = spec_fail;
  summary.spec_failures = std::move(spec_failures);
  summary.seconds = Since(start);
  return summary;
}

Status PipelineStatus(const PipelineSummary& summary, const std::string& recording, bool strict) {
  if (!summary.unusable.empty()) {
    std::string list;
    for (const auto& u : summary.unusable) list += (list.empty() ? "" : "; ") + u;
    return NumericalError(recording + ": fit not usable for " + list);
  }
  if (summary.spec_fail) {
    std::string list;
    for (const auto& f : summary.spec_failures) list += (list.empty() ? "" : ", ") + f;
    return std::unexpected(Error{ErrorCode::kSpecFail, recording + ": outside the spec: " + list});
  }
  if (strict && !summary.all_pass)
    return std::unexpected(
        Error{ErrorCode::kVerdictFail, recording + ": the model fails validation on at least one channel (--strict)"});
  return {};
}

}  // namespace sn
