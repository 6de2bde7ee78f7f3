// sensornoise validate REC.h5 --params params.yaml [-o validation.json] [--strict]
//
// Runs the Kalman bias estimator configured from each channel's noise model
// over the recording and judges the model (docs/results.md, the
// verdict). Prints one line per channel; --strict exits 5 when any fails.
#include <cmath>
#include <cstdio>
#include <optional>

#include "analyzers/allan_deviation.h"
#include "cli/analysis_flags.h"
#include "cli/command.h"
#include "cli/progress.h"
#include "cli/resource_flags.h"
#include "lib/atomic_file.h"
#include "lib/message_text.h"
#include "workbench/channel_runner.h"
#include "workbench/params_yaml.h"
#include "workbench/result/results_json.h"
#include "workbench/run_result_start.h"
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

  // One typed outcome per channel: the summary and the exit code are decided from
  // these values; validation.json is written from them, never read back.
  struct ValidatedChannel {
    std::string name;
    std::string units;
    std::optional<ChannelValidation> validation;  ///< empty: not validated
    std::string not_validated;                    ///< why, when empty
  };
  auto results = ForEachChannel<ValidatedChannel>(
      *rec, o.resources.Plan(*rec, RecordingHasTruth(rec->path)),
      [&](const ChannelRef& ref, WorkerBuffers& buffers) -> Expected<ValidatedChannel> {
        const ChannelModel* cm = nullptr;
        for (const ChannelModel& c : params->channels)
          if (c.name == ref.name()) cm = &c;
        ValidatedChannel out{ref.name(), ref.signal->units, std::nullopt, ""};
        if (cm == nullptr) {
          out.not_validated = "no model for this channel in " + o.params;
          return out;
        }
        if (!HasMeasurementNoise(cm->model, 1.0 / ref.signal->sample_rate_hz)) {
          out.not_validated =
              "the model has no non-zero white, front-end or quantization noise, so "
              "no measurement noise for the filter (R = 0 is singular)";
          return out;
        }
        Progress::Note(!common.quiet, "validate " + ref.name());
        auto v = ValidateOneChannel(*rec, ref, cm->model, buffers, o.smoother);
        if (!v) return std::unexpected(v.error().WithContext(o.input + ": " + Clip(ref.name())));
        out.validation = std::move(*v);
        return out;
      });
  if (!results) return std::unexpected(results.error());
  nlohmann::json doc = ResultsSkeleton(*rec);
  doc["params"] = o.params;
  bool all_pass = true;
  std::string summary;
  for (const ValidatedChannel& c : *results) {
    nlohmann::json channel = {{"name", c.name}, {"units", c.units}};
    if (!c.validation) {
      channel["validation"] = {{"verdict", "not validated"}, {"reasons", {c.not_validated}}};
      summary += c.name + ": not validated\n  - " + c.not_validated + "\n";
      doc["channels"].push_back(std::move(channel));
      continue;
    }
    const ValidationResult& r = c.validation->result;
    channel["validation"] = ValidationToJson(*c.validation);
    doc["channels"].push_back(std::move(channel));
    all_pass = all_pass && r.pass;
    summary += c.name + ": " + (r.pass ? "pass" : "fail");
    if (std::isfinite(r.nis.mean)) {
      char buf[128];
      std::snprintf(buf, sizeof buf, " (NIS mean %.5f, K %.4e)", r.nis.mean, r.steady_state.bias_gain);
      summary += buf;
    }
    summary += "\n";
    for (const std::string& reason : r.reasons) summary += "  - " + reason + "\n";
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
