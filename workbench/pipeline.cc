#include "workbench/pipeline.h"

#include "fitters/cramer_rao.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <mutex>
#include <tuple>

#include <fmt/format.h>
#include "exports/filter_export.h"
#include "lib/atomic_file.h"
#include "lib/drift.h"
#include "lib/message_text.h"
#include "lib/parallel.h"
#include "workbench/channel_analysis.h"
#include "workbench/channel_fit.h"
#include "workbench/channel_runner.h"
#include "workbench/file_digest.h"
#include "workbench/params_writer.h"
#include "workbench/progress_note.h"
#include "workbench/report/report.h"
#include "workbench/result/fit_json.h"
#include "workbench/result/run_result_json.h"
#include "workbench/run_result_start.h"
#include "workbench/streamed_channels.h"
#include "workbench/tool_version.h"
#include "workbench/truth.h"
#include "workbench/validation_step.h"

namespace sn {
namespace {

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Everything one channel contributes.
struct ChannelOutcome {
  ChannelRecord record;
  ParamsChannel params;
  bool fit_usable = true;
  std::string fit_problem;
  bool pass = true;
  double seconds_analysis = 0.0, seconds_fit = 0.0, seconds_validation = 0.0;
  std::string summary;
};

// " (+/-23 %)" or " (+/-46 %, not determined by this record; +/-10 % needs 851 h)":
// the Cramér-Rao bound of a fitted figure for this record (fitters/cramer_rao.h).
std::string Bound(const FitResult& fit, const std::string& name) {
  if (!fit.precision) return "";
  const ParameterBound* b = fit.precision->Find(name);
  return b ? " (" + DescribeBound(*b) + ")" : "";
}

// The terminal's line per channel. B is one thing on every surface: the fitted
// bias-instability term when the model has one, otherwise the IEEE-952 read-off,
// labelled as such. The model check says what it checks (the model against this
// recording), so that it is never read as a datasheet (--spec) pass.
std::string Summary(const std::string& name, const std::string& units, const FitResult& fit, double tau0_s,
                    const std::string& verdict) {
  char buf[512];
  std::string out = name + ":";
  // N is the effective white level (white + front end) at taus above the front end.
  if (const double n = EffectiveWhiteDensity(fit.model, tau0_s); n > 0.0) {
    std::snprintf(buf, sizeof buf, " N %.4g %s/sqrt(Hz)", n, units.c_str());
    out += buf + (HasFrontEnd(fit.model, tau0_s) ? std::string() : Bound(fit, "white.density"));
  }
  if (fit.model.bias_instability) {
    std::snprintf(buf, sizeof buf, ", B %.4g %s", fit.model.bias_instability->value, units.c_str());
    out += buf + Bound(fit, "bias_instability.b");
  } else if (fit.classical.bias_instability) {
    std::snprintf(buf, sizeof buf, ", B read-off %.4g %s (ADEV min / 0.664 at %.3g s; not a model term)",
                  *fit.classical.bias_instability, units.c_str(), fit.classical.bias_instability_tau_s);
    out += buf;
  }
  for (std::size_t i = 0; i < fit.model.gauss_markov.size(); ++i) {
    const GaussMarkovTerm& gm = fit.model.gauss_markov[i];
    if (IsFrontEnd(gm, tau0_s)) {
      std::snprintf(buf, sizeof buf, ", front end T %.3g s", gm.correlation_time_s.value);
      out += buf;
      continue;
    }
    const std::string at = "gauss_markov[" + std::to_string(i) + "].";
    std::snprintf(buf, sizeof buf, ", GM sigma %.4g %s", gm.sigma.value, units.c_str());
    out += buf + Bound(fit, at + "sigma");
    std::snprintf(buf, sizeof buf, " T %.4g s", gm.correlation_time_s.value);
    out += buf + Bound(fit, at + "tau_c_s");
    if (i < fit.gauss_markov.size() && fit.gauss_markov[i].random_walk_like) out += " (random-walk-like)";
  }
  if (fit.model.random_walk) {
    std::snprintf(buf, sizeof buf, ", K %.4g %s/sqrt(s)", fit.model.random_walk->value, units.c_str());
    out += buf + Bound(fit, "random_walk.density");
  }
  if (fit.precision) out += "; record " + FormatLength(fit.precision->record_length_s);
  const std::string check = verdict == "pass"   ? "consistent with the recording"
                            : verdict == "fail" ? "NOT consistent with the recording"
                                                : verdict;
  return out + "; model " + fit.spec.ToString() + (fit.usable ? "" : " (fit NOT usable)") + "; model check: " + check;
}

bool IsInertial(const std::vector<ChannelModel>& channels) {
  for (const ChannelModel& c : channels) {
    const std::string signal = c.name.substr(0, c.name.find('/'));
    if (signal == "gyro" || signal == "accel") return true;
  }
  return false;
}

/// A channel analysed and fitted, before its validation.
struct FittedChannel {
  ChannelOutcome out;
  FitResult fit;
  NoiseModel model;
  bool validate = false;  ///< the fit is usable and gives the filter a measurement noise
  std::string verdict = "not validated";
  /// After a failed check of the auto selection's model: what the summary line
  /// adds ("'white+random_walk' failed it and was replaced", "no alternative passes").
  std::string fallback;
};

/// A model tried in place of the auto selection's, which failed its own check:
/// the selection it replaces keeps its candidates and reason, with `note`.
struct Replacing {
  const FitResult* selected = nullptr;
  std::string note;
};

Expected<FittedChannel> FitAnalysedChannel(const PipelineOptions& o, const SignalInfo& signal,
                                           const ChannelAnalysis& analysis, const FitSamples& samples,
                                           const Replacing* replacing = nullptr) {
  FittedChannel f;
  const auto t = Clock::now();
  auto fit = FitChannel(analysis, samples, o.fit);
  if (!fit) return std::unexpected(fit.error());
  f.out.seconds_fit = Since(t);
  f.fit = std::move(*fit);
  if (replacing != nullptr) {
    f.fit.candidates = replacing->selected->candidates;
    f.fit.selection_reason = replacing->selected->selection_reason + "; " + replacing->note;
  }
  f.model = FittedNoiseModel(f.fit, analysis.mean);
  ChannelOutcome& out = f.out;
  out.record.analysis = analysis;
  out.record.fit = f.fit;
  const nlohmann::json fj = FitResultToJson(f.fit, analysis.mean, analysis.units);
  out.params.model = {analysis.name, signal.units, f.model, "",
                      CloseAlternatives(f.fit, f.fit.spec.ToString(), 1.0 / signal.sample_rate_hz,
                                        o.fit.identifiable_max_fraction * static_cast<double>(analysis.samples) /
                                            signal.sample_rate_hz)};
  out.params.extra["fit"] = fj["fit"];
  out.params.extra["classical"] = fj["classical"];
  out.fit_usable = f.fit.usable;
  if (!f.fit.usable) out.fit_problem = analysis.name + " (" + f.fit.termination + ": " + f.fit.message + ")";
  f.validate = f.fit.usable && HasMeasurementNoise(f.model, 1.0 / signal.sample_rate_hz);
  return f;
}

/// What the auto selection tries when its model fails its own check (in this
/// order, at most five): the two best-ranked clean runners-up of the Allan
/// criterion, then the selected model with a random walk added, with a
/// bias-instability term added, with one more GM term. A model missing a slow
/// term leaves the filter's bias too stiff (over-confident); the larger nested
/// models give it that freedom.
std::vector<ModelSpec> FallbackSpecs(const FitResult& fit, int max_gauss_markov) {
  std::vector<ModelSpec> out;
  auto add = [&](const ModelSpec& spec) {
    // A spec with tones takes its frequencies from the line search inside the
    // auto selection only; fixed, it has no start to fit from.
    if (spec.sinusoid_count > 0) return;
    if (spec == fit.spec || std::find(out.begin(), out.end(), spec) != out.end()) return;
    out.push_back(spec);
  };
  std::vector<const Candidate*> ranked;
  for (const Candidate& c : fit.candidates)
    if (c.clean && std::isfinite(c.criterion)) ranked.push_back(&c);
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const Candidate* a, const Candidate* b) { return a->criterion < b->criterion; });
  for (const Candidate* c : ranked) {
    if (out.size() >= 2) break;
    if (auto spec = ParseModelSpec(c->spec, SpecSource::kFitted)) add(*spec);
  }
  if (!fit.spec.random_walk) {
    ModelSpec larger = fit.spec;
    larger.random_walk = true;
    add(larger);
  }
  if (!fit.spec.bias_instability) {
    ModelSpec larger = fit.spec;
    larger.bias_instability = true;
    add(larger);
  }
  if (fit.spec.gauss_markov_count < max_gauss_markov) {
    ModelSpec larger = fit.spec;
    ++larger.gauss_markov_count;
    add(larger);
  }
  return out;
}

/// The auto selection's model failed its own check on the recording: each of
/// FallbackSpecs is fitted and checked in turn on the same samples (read and
/// analysed again: the check consumed them), and the first that passes
/// replaces it, the reason saying so. When none passes, the selected model
/// stays, its reason and a warning say so. Costs one read, analysis, fit and
/// check per model tried, only on a channel whose check failed.
Status TryPassingAlternatives(const PipelineOptions& o, const RecordingInfo& rec, const ChannelRef& ref,
                              WorkerBuffers& buffers, FittedChannel& fitted,
                              std::optional<ChannelValidation>& validation, ChannelAnalysis& analysis) {
  const std::string selected = fitted.fit.spec.ToString();
  const std::string why = validation->result.reasons.empty() ? "its check failed" : validation->result.reasons[0];
  std::vector<std::string> tried;
  for (const ModelSpec& spec : FallbackSpecs(fitted.fit, o.fit.max_gauss_markov)) {
    if (auto ok = ReadFiniteChannel(rec, *ref.signal, ref.axis, buffers.samples); !ok) return ok;
    auto again =
        AnalyzeChannel(buffers.samples, ref.signal->sample_rate_hz, o.analysis, buffers.scratch, buffers.threads);
    if (!again) return std::unexpected(again.error());
    again->name = analysis.name;
    again->units = analysis.units;
    again->warnings = analysis.warnings;
    PipelineOptions fixed = o;
    fixed.fit.auto_select = false;
    fixed.fit.spec = spec;
    tried.push_back(spec.ToString());
    const Replacing replacing{&fitted.fit, "'" + selected + "' failed its own check on the recording (" + why + "); '" +
                                               spec.ToString() + "' passes it and replaces it"};
    auto alternative =
        FitAnalysedChannel(fixed, *ref.signal, *again, FitSamples::InMemory(buffers.samples.span()), &replacing);
    // A model that cannot be fitted or checked here is passed over: the
    // fallback never fails a run that its selection alone completes.
    if (!alternative) {
      tried.back() += " (not fitted: " + alternative.error().message + ")";
      continue;
    }
    if (!alternative->validate) continue;
    auto checked = ValidateOneChannel(rec, ref, alternative->model, buffers, o.smoother);
    if (!checked) {
      if (checked.error().code == ErrorCode::kInput) return std::unexpected(checked.error());  // the file
      tried.back() += " (not checked: " + checked.error().message + ")";
      continue;
    }
    if (!checked->result.pass) continue;
    alternative->out.seconds_analysis = fitted.out.seconds_analysis;
    alternative->out.seconds_fit += fitted.out.seconds_fit;
    alternative->fallback = "the selected '" + selected + "' failed it and was replaced";
    fitted = std::move(*alternative);
    validation = std::move(*checked);
    analysis = std::move(*again);
    return {};
  }
  std::string list;
  for (const std::string& t : tried) list += (list.empty() ? "'" : ", '") + t + "'";
  const std::string note =
      "'" + selected + "' fails its own check on the recording (" + why + ")" +
      (tried.empty() ? std::string("; no other model to try") : "; no alternative passes either (tried " + list + ")");
  fitted.fit.selection_reason += "; " + note;
  if (fitted.out.record.fit) fitted.out.record.fit->selection_reason = fitted.fit.selection_reason;
  if (fitted.out.params.extra.contains("fit"))
    fitted.out.params.extra["fit"]["selection_reason"] = fitted.fit.selection_reason;
  fitted.out.record.analysis.warnings.push_back("model check: " + note +
                                                "; the filter parameters are not consistent with this sensor");
  fitted.fallback = tried.empty() ? "no other model to try" : "no alternative passes either";
  return {};
}

/// The units of the integral of a signal in `units`: "rad/s" -> "rad",
/// "m/s^2" -> "m/s" -> "m"; otherwise "<units>*s" (or "*s^2").
std::string IntegratedUnits(const std::string& units, int order) {
  auto ends = [&](const std::string& tail) {
    return units.size() > tail.size() && units.compare(units.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends("/s^2")) return order == 1 ? units.substr(0, units.size() - 2) : units.substr(0, units.size() - 4);
  if (ends("/s")) return order == 1 ? units.substr(0, units.size() - 2) : units.substr(0, units.size() - 2) + "*s";
  return units + (order == 1 ? "*s" : "*s^2");
}

/// The drift every channel's fitted model means (lib/drift.h) from 1 s to 1 h,
/// and the drift of the model each consumer family is given (the reduced
/// white + random walk of Kalibr, OpenVINS, VINS, PX4 and ArduPilot; Gazebo's
/// white + one GM): a gyro's angle, an accelerometer's velocity and position.
/// The bias-instability floor is taken to hold up to the longest horizon.
void AddDrift(RunResult& results, const std::vector<ExportChannel>& channels, const ExportOptions& export_options) {
  const double fs = export_options.sample_rate_hz;
  const std::vector<double> horizons = DriftHorizons(1.0, 3600.0, 4);
  auto reduced = ReduceChannels(channels, export_options);
  for (std::size_t i = 0; i < results.channels.size() && i < channels.size(); ++i) {
    ChannelRecord& record = results.channels[i];
    if (!record.fit || !record.fit->usable) continue;
    const ExportChannel& channel = channels[i];
    const std::string signal = channel.name.substr(0, channel.name.find('/'));
    const ReducedNoise* r = nullptr;
    if (reduced)
      for (const ReducedNoise& x : *reduced)
        if (x.name == channel.name) r = &x;
    std::vector<std::pair<std::string, NoiseModel>> consumers;
    if (r != nullptr && r->to_si > 0.0) {
      // Back to the channel's units: the reduction is in SI.
      NoiseModel walk;
      walk.white = Parameter{r->noise_density / r->to_si};
      if (r->random_walk > 0.0) walk.random_walk = Parameter{r->random_walk / r->to_si};
      consumers.emplace_back("white+random_walk (kalibr, openvins, vins, px4, ardupilot)", walk);
      NoiseModel gazebo;
      gazebo.white = walk.white;
      const double t = r->bias_correlation_time_s, k = r->gazebo_random_walk / r->to_si;
      if (t > 0.0 && k > 0.0) {
        gazebo.gauss_markov.push_back({Parameter{k * std::sqrt(t / 2.0)}, Parameter{t}, true});
      } else if (k > 0.0) {
        gazebo.random_walk = Parameter{k};
      }
      consumers.emplace_back("gazebo (white + one GM)", gazebo);
      const InflationOptions& io = export_options.inflation;
      for (auto [name, factor, reasoning] :
           {std::tuple{consumers[0].first, r->inflation_walk, r->inflation_walk_reasoning},
            std::tuple{consumers[1].first, r->inflation_gm, r->inflation_gm_reasoning}})
        // Without a slow GM Gazebo holds the same white + random walk: one record.
        if (factor >= 1.0 && (name == consumers[0].first || r->bias_correlation_time_s > 0.0))
          record.inflation.push_back({name, factor, reasoning, io.horizon_from_s, io.horizon_to_s, io.confidence});
    }
    const std::vector<std::pair<int, std::string>> quantities =
        signal == "accel"  ? std::vector<std::pair<int, std::string>>{{1, "velocity"}, {2, "position"}}
        : signal == "gyro" ? std::vector<std::pair<int, std::string>>{{1, "angle"}}
                           : std::vector<std::pair<int, std::string>>{{1, "integral"}};
    for (const auto& [order, quantity] : quantities) {
      auto full = PredictDrift(channel.model, fs, horizons, order);
      if (!full) continue;
      DriftRecord d;
      d.quantity = quantity;
      d.units = IntegratedUnits(channel.units, order);
      d.order = order;
      d.horizon_s = horizons;
      d.full = full->sigma;
      d.left_out = full->left_out;
      for (const auto& [name, model] : consumers)
        if (auto c = PredictDrift(model, fs, horizons, order)) d.consumers.emplace_back(name, c->sigma);
      record.drift.push_back(std::move(d));
    }
  }
}

/// The verdict, the summary line and the spec checks of a fitted channel.
Status FinishChannel(const PipelineOptions& o, const SignalInfo& signal, const ChannelAnalysis& analysis,
                     FittedChannel& f, const ChannelValidation* validation) {
  ChannelOutcome& out = f.out;
  const FitResult& fit = f.fit;
  if (validation != nullptr) {
    out.record.validation = ValidationRecordOf(*validation);
    out.pass = validation->result.pass;
    f.verdict = validation->result.pass ? "pass" : "fail";
    out.params.extra["validation"] = {{"verdict", f.verdict}, {"reasons", validation->result.reasons}};
  } else {
    out.record.validation = NotValidated(fit.usable ? "the model has no white or quantization noise, so no "
                                                      "measurement noise for the filter"
                                                    : "the fit is not usable");
  }
  const double tau0 = 1.0 / signal.sample_rate_hz;
  out.summary = Summary(EscapeControl(analysis.name), EscapeControl(signal.units), fit, tau0, f.verdict);
  if (!f.fallback.empty()) out.summary += " (" + f.fallback + ")";
  if (o.spec) {
    SpecChannelInput input{
        analysis.name, signal.units, tau0, fit.model, analysis.allan.empty() ? nullptr : &analysis.allan[0],
        fit.classical};
    auto checks = CheckAgainstSpec(*o.spec, input);
    if (!checks) return std::unexpected(checks.error());
    // A fit that is not usable decides nothing.
    if (!fit.usable)
      for (SpecCheck& c : *checks) {
        c.verdict = SpecVerdict::kInconclusive;
        c.basis = "fit not usable; " + c.basis;
      }
    if (!checks->empty()) out.summary += "; spec " + SpecChecksSummary(*checks);
    out.record.spec = std::move(*checks);
  }
  out.record.timings = ChannelTimings{out.seconds_analysis, out.seconds_fit, out.seconds_validation};
  return {};
}

/// A recording whose channels do not fit --max-memory: one streamed pass for
/// the analysis of every channel, the fits, one streamed pass for the
/// validations (workbench/streamed_channels.h).
Expected<std::vector<ChannelOutcome>> RunStreamed(const PipelineOptions& o, const RecordingInfo& rec,
                                                  const StreamPlan& plan, ChannelProgress& progress) {
  const std::vector<ChannelRef> refs = ListChannels(rec);
  Note(o.progress, "run: streamed analysis of every channel (one pass over the file)");
  auto t = Clock::now();
  auto analysis = AnalyzeRecordingStreamed(rec, o.analysis, plan, o.progress);
  if (!analysis) return std::unexpected(analysis.error());
  const double seconds_analysis = Since(t);
  std::vector<std::optional<FittedChannel>> fitted(refs.size());
  std::vector<std::optional<Error>> errors(refs.size());
  ParallelFor(refs.size(), plan.threads, [&](std::size_t c) {
    auto f = FitAnalysedChannel(o, *refs[c].signal, analysis->channels[c], FitSamples::Streamed());
    if (f) {
      fitted[c] = std::move(*f);
    } else {
      errors[c] = f.error().WithContext(o.recording + ": " + refs[c].name());
    }
  });
  for (const auto& e : errors)
    if (e) return std::unexpected(*e);
  std::vector<std::optional<NoiseModel>> models(refs.size());
  for (std::size_t c = 0; c < refs.size(); ++c)
    if (fitted[c]->validate) models[c] = fitted[c]->model;
  Note(o.progress, "run: streamed validation of every channel (a second pass)");
  t = Clock::now();
  auto validations = ValidateRecordingStreamed(rec, models, *analysis, o.analysis, plan, o.progress);
  if (!validations) return std::unexpected(validations.error());
  const double seconds_validation = Since(t);
  std::vector<ChannelOutcome> out;
  for (std::size_t c = 0; c < refs.size(); ++c) {
    FittedChannel& f = *fitted[c];
    // The passes serve every channel at once: each channel reports their whole time.
    f.out.seconds_analysis = seconds_analysis;
    if (f.validate) f.out.seconds_validation = seconds_validation;
    const ChannelValidation* v = (*validations)[c] ? &*(*validations)[c] : nullptr;
    if (v != nullptr && !v->result.pass && o.fit.auto_select && o.fallback) {
      // The alternatives need the samples in memory, which a streamed record has not.
      f.fallback = "alternatives not tried: the record was streamed; a larger --max-memory tries them";
      f.out.record.analysis.warnings.push_back("model check: the selected '" + f.fit.spec.ToString() +
                                               "' fails its own check; " + f.fallback);
    }
    if (auto ok = FinishChannel(o, *refs[c].signal, analysis->channels[c], f, v); !ok)
      return std::unexpected(ok.error().WithContext(o.recording + ": " + refs[c].name()));
    progress.Done(refs[c].name(), "done (" + f.verdict + ")");
    out.push_back(std::move(f.out));
  }
  return out;
}
}  // namespace

std::vector<std::string> PipelineOutputNames() {
  return {"results.json", "params.yaml", "kalibr_imu.yaml", "report.html", "report.md"};
}

Expected<PipelineSummary> RunPipeline(const PipelineOptions& o, OutputFolder& output) {
  const auto start = Clock::now();
  namespace fs = std::filesystem;
  const AnalysisOptions* analysis_options = &o.analysis;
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
  Expected<std::vector<ChannelOutcome>> outcomes;
  std::optional<StreamPlan> streamed;
  if (NeedsStreaming(plan)) {
    if (o.smoother)
      return UsageError(
          fmt::format("{}: a channel does not fit --max-memory {:.3g} GB, so it is streamed, and the "
                      "smoother runs backwards over the whole record: drop --smoother or raise "
                      "--max-memory",
                      o.recording, plan.memory_limit_bytes / 1e9));
    auto sp = PlanStreaming(*rec, *analysis_options, plan.memory_limit_bytes, jobs);
    if (!sp) return std::unexpected(sp.error());
    streamed = *sp;
    outcomes = RunStreamed(o, *rec, *sp, progress);
  } else {
    outcomes = ForEachChannel<ChannelOutcome>(
        *rec, plan, [&](const ChannelRef& ref, WorkerBuffers& buffers) -> Expected<ChannelOutcome> {
          const std::string name = ref.name();
          const std::string where = o.recording + ": " + name;
          Note(o.progress, "run " + name + ": analyse");
          auto t = Clock::now();
          auto analysis = AnalyzeChannel(buffers.samples, ref.signal->sample_rate_hz, *analysis_options,
                                         buffers.scratch, buffers.threads);
          if (!analysis) return std::unexpected(analysis.error().WithContext(where));
          analysis->name = name;
          analysis->units = ref.signal->units;
          if (!ref.signal->rate_note.empty()) analysis->warnings.push_back("sample rate: " + ref.signal->rate_note);
          const double seconds_analysis = Since(t);
          Note(o.progress, "run " + name + ": fit");
          auto fitted = FitAnalysedChannel(o, *ref.signal, *analysis, FitSamples::InMemory(buffers.samples.span()));
          if (!fitted) return std::unexpected(fitted.error().WithContext(where));
          fitted->out.seconds_analysis = seconds_analysis;
          std::optional<ChannelValidation> validation;
          if (fitted->validate) {
            Note(o.progress, "run " + name + ": validate");
            t = Clock::now();
            auto v = ValidateOneChannel(*rec, ref, fitted->model, buffers, o.smoother);
            if (!v) return std::unexpected(v.error().WithContext(where));
            fitted->out.seconds_validation = Since(t);
            validation = std::move(*v);
            if (!validation->result.pass && o.fit.auto_select && o.fallback) {
              Note(o.progress, "run " + name + ": the model fails its check; trying the alternatives");
              t = Clock::now();
              if (auto ok = TryPassingAlternatives(o, *rec, ref, buffers, *fitted, validation, *analysis); !ok)
                return std::unexpected(ok.error().WithContext(where));
              fitted->out.seconds_validation += Since(t);
            }
          }
          if (auto ok = FinishChannel(o, *ref.signal, *analysis, *fitted, validation ? &*validation : nullptr); !ok)
            return std::unexpected(ok.error());
          progress.Done(name, "done (" + fitted->verdict + ")");
          return std::move(fitted->out);
        });
  }
  if (!outcomes) return std::unexpected(outcomes.error());

  // Results, parameter files and exports.
  RunResult results = NewRunResult(*rec);
  if (o.simulated_input) results.recording.path = o.simulated_input->display_path;
  auto sha = digest.get();
  if (sha) results.recording.sha256 = *sha;
  ParamsDocument params;
  params.recording_path = o.simulated_input ? o.simulated_input->display_path : rec->path;
  params.sample_rate_hz = rec->signals[0].sample_rate_hz;
  params.samples = rec->signals[0].samples;
  std::vector<std::string> unusable;
  bool all_pass = true;
  for (ChannelOutcome& c : *outcomes) {
    results.channels.push_back(c.record);
    params.channels.push_back(c.params);
    if (!c.fit_usable) unusable.push_back(c.fit_problem);
    all_pass = all_pass && c.pass;
  }
  auto yaml = ParamsToYaml(params);
  if (!yaml) return std::unexpected(yaml.error());
  std::vector<ChannelModel> models;
  for (const ParamsChannel& p : params.channels) models.push_back(p.model);
  std::vector<ExportChannel> export_channels;
  for (const ChannelModel& c : models) export_channels.push_back({c.name, c.units, c.model, c.alternatives});
  ExportOptions export_options;
  for (const ChannelOutcome& c : *outcomes)
    if (!c.pass) {
      std::string reasons;
      if (c.record.validation)
        for (const std::string& r : c.record.validation->reasons) reasons += (reasons.empty() ? "" : "; ") + r;
      export_options.model_check_failures.push_back(c.params.model.name + " (" +
                                                    (reasons.empty() ? "the model check failed" : reasons) + ")");
    }
  export_options.sample_rate_hz = params.sample_rate_hz;
  export_options.source = o.outdir + "/params.yaml";
  export_options.tool_version = ToolVersion();
  AddDrift(results, export_channels, export_options);
  results.exports.emplace();
  std::string kalibr;
  if (IsInertial(models) && unusable.empty()) {
    for (ExportFormat f : {ExportFormat::kKalibr, ExportFormat::kOpenVins, ExportFormat::kPx4, ExportFormat::kArduPilot,
                           ExportFormat::kGazebo, ExportFormat::kSdf}) {
      auto doc = RenderFilterExport(f, export_channels, export_options);
      if (doc) {
        results.exports->emplace_back(ExportFormatName(f), doc->text);
        if (f == ExportFormat::kKalibr) kalibr = doc->text;
      } else {
        results.exports->emplace_back(ExportFormatName(f), "not written: " + doc.error().message);
      }
    }
  }
  bool spec_fail = false;
  std::vector<std::string> spec_failures;
  if (o.spec) {
    std::vector<std::string> signals;
    for (const SignalInfo& sig : rec->signals) signals.push_back(sig.name);
    std::string overall = "pass";
    for (const ChannelOutcome& c : *outcomes)
      for (const SpecCheck& check : c.record.spec.value_or(std::vector<SpecCheck>{})) {
        if (check.verdict == SpecVerdict::kFail) {
          overall = "fail";
          spec_failures.push_back(c.params.model.name + " " + check.key);
        } else if (check.verdict == SpecVerdict::kInconclusive && overall == "pass") {
          overall = "inconclusive";
        }
      }
    spec_fail = !spec_failures.empty();
    results.spec = SpecSummaryRecord{o.spec->path, o.spec->confidence, overall, SpecSignalsMissing(*o.spec, signals)};
  }
  ProvenanceRecord& p = results.provenance.emplace();
  p.command_line = o.command_line;
  p.analysis_options = o.analysis_description;
  p.model = o.fit.auto_select ? std::string("auto") : o.fit.spec.ToString();
  p.max_gm = o.fit.max_gauss_markov;
  p.bootstrap = o.fit.bootstrap;
  p.fit_options = o.fit_description;
  p.jobs = jobs;
  p.max_memory_gb = o.max_memory_gb;
  p.channels_at_once = streamed ? static_cast<int>(ListChannels(*rec).size()) : plan.workers;
  if (streamed) p.streamed = StreamedRecord{streamed->block, streamed->exact_limit, streamed->stride, streamed->head};
  p.threads_per_channel = plan.threads_per_channel;
  p.smoother = o.smoother;
  if (o.simulated_input) p.demo_simulation_s = o.simulated_input->seconds;
  p.total_before_report_s = Since(start);
  const fs::path dir = output.staging();
  if (auto ok = WriteRunResult(dir / "results.json", results); !ok) return std::unexpected(ok.error());
  if (auto ok = WriteFileAtomically((dir / "params.yaml").string(), *yaml); !ok) return std::unexpected(ok.error());
  if (!kalibr.empty())
    if (auto ok = WriteFileAtomically((dir / "kalibr_imu.yaml").string(), kalibr); !ok)
      return std::unexpected(ok.error());
  Note(o.progress, "run: report");
  std::error_code ec;
  auto report = report::WriteReport(results, dir);
  if (!report) return std::unexpected(report.error().WithContext(o.outdir));
  if (o.simulated_input && !o.simulated_input->keep) fs::remove(o.recording, ec);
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
