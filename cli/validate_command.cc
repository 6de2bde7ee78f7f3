// sensornoise validate REC.h5 --params params.yaml [-o validation.json] [--strict]
//
// Runs the Kalman bias estimator configured from each channel's noise model
// over the recording and judges the model (docs/results.md, the
// verdict). Prints one line per channel; --strict exits 5 when any fails.
#include <cstdio>

#include "analyzers/allan_deviation.h"
#include "cli/analysis_flags.h"
#include "cli/command.h"
#include "cli/progress.h"
#include "cli/resource_flags.h"
#include "lib/atomic_file.h"
#include "lib/message_text.h"
#include "workbench/channel_runner.h"
#include "workbench/params_yaml.h"
#include "workbench/results_json.h"
#include "workbench/truth.h"
#include "workbench/validation_json.h"
#include "workbench/validation_step.h"

namespace sn::cli {
namespace {

struct ValidateOptions {
  std::string input;
  std::string params;
  std::string output;
  bool force = false;
  bool strict = false;
  bool smoother = false;
  ResourceFlags resources;
  RecordingFlags recording;
};

Status Run(const ValidateOptions& o, const CommonFlags& common) {
  if (!o.output.empty())
    if (auto ok = CheckOutputPath(o.output, o.force, {o.input, o.params}); !ok) return ok;
  auto params = ReadModelFile(o.params);
  if (!params) return std::unexpected(params.error());
  auto rec = InspectRecording(o.input, o.recording.ToOptions());
  if (!rec) return std::unexpected(rec.error());
  const ChannelModel* any = nullptr;
  for (const ChannelRef& ref : ListChannels(*rec))
    for (const ChannelModel& cm : params->channels)
      if (cm.name == ref.name()) any = &cm;
  if (any == nullptr)
    return InputError(o.params + ": no channel of " + o.input + " has a model here (names are <signal>/<axis>)");

  auto results = ForEachChannel<nlohmann::json>(
      *rec, o.resources.Plan(*rec, RecordingHasTruth(rec->path)),
      [&](const ChannelRef& ref, WorkerBuffers& buffers) -> Expected<nlohmann::json> {
        const ChannelModel* cm = nullptr;
        for (const ChannelModel& c : params->channels)
          if (c.name == ref.name()) cm = &c;
        nlohmann::json out = {{"name", ref.name()}, {"units", ref.signal->units}};
        if (cm == nullptr) {
          out["validation"] = {{"verdict", "not validated"}, {"reasons", {"no model for this channel in " + o.params}}};
          return out;
        }
        if (!HasMeasurementNoise(cm->model, 1.0 / ref.signal->sample_rate_hz)) {
          out["validation"] = {{"verdict", "not validated"},
                               {"reasons",
                                {"the model has no non-zero white, front-end or quantization noise, so "
                                 "no measurement noise for the filter (R = 0 is singular)"}}};
          return out;
        }
        Progress::Note(!common.quiet, "validate " + ref.name());
        auto v = ValidateOneChannel(*rec, ref, cm->model, buffers, o.smoother);
        if (!v) return std::unexpected(v.error().WithContext(o.input + ": " + Clip(ref.name())));
        out["validation"] = ValidationToJson(*v);
        return out;
      });
  if (!results) return std::unexpected(results.error());
  nlohmann::json doc = ResultsSkeleton(*rec);
  doc["params"] = o.params;
  bool all_pass = true;
  std::string summary;
  for (const nlohmann::json& c : *results) {
    doc["channels"].push_back(c);
    const std::string verdict = c["validation"]["verdict"];
    if (verdict == "fail") all_pass = false;
    summary += c["name"].get<std::string>() + ": " + verdict;
    if (c["validation"].contains("nis_mean") && c["validation"]["nis_mean"].is_number()) {
      char buf[128];
      std::snprintf(buf, sizeof buf, " (NIS mean %.5f, K %.4e)", c["validation"]["nis_mean"].get<double>(),
                    c["validation"]["steady_state"]["bias_gain"].get<double>());
      summary += buf;
    }
    summary += "\n";
    for (const auto& reason : c["validation"]["reasons"]) summary += "  - " + reason.get<std::string>() + "\n";
  }
  std::fwrite(summary.data(), 1, summary.size(), stdout);
  std::fflush(stdout);
  if (!o.output.empty())
    if (auto ok = WriteFileAtomically(o.output, doc.dump(1) + "\n", o.force ? Replace::kYes : Replace::kNo); !ok)
      return ok;
  if (o.strict && !all_pass)
    return std::unexpected(
        Error{ErrorCode::kVerdictFail, o.input + ": the model fails validation on at least one channel (--strict)"});
  return {};
}

}  // namespace

void RegisterValidateCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* app =
      root.add_subcommand("validate", "run the Kalman bias estimator configured from params.yaml and judge the model");
  app->add_option("input", options->input, "recording (.h5)")->required();
  app->add_option("--params", options->params, "params.yaml (from sensornoise fit, or edited by hand)")->required();
  app->add_option("-o,--output", options->output, "validation.json");
  app->add_flag("--force", options->force, "replace an existing output file");
  app->add_flag("--strict", options->strict, "exit 5 when the verdict of any channel is fail");
  app->add_flag("--smoother", options->smoother, "also run the RTS smoother (batch bias estimate)");
  options->resources.Add(*app);
  options->recording.Add(*app);
  commands.push_back({app, [options, &common] { return Run(*options, common); }});
}

}  // namespace sn::cli
