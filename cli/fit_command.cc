// sensornoise fit (REC.h5 | analysis.json) [--model auto|SPEC] -o params.yaml
//
// Fits the composite noise model to each channel's Allan curve (and its PSD),
// refines white+GM[+RW] and white+RW fits by the exact likelihood of the samples, writes params.yaml with the model,
// uncertainties, identifiability, the fit summary and the Kalman configuration; exit 4 when a fit is not usable (the
// file still says which and why).
#include <cstdio>

#include "cli/analysis_flags.h"
#include "cli/command.h"
#include "cli/fit_options.h"
#include "cli/progress.h"
#include "cli/resource_flags.h"
#include "lib/atomic_file.h"
#include "lib/message_text.h"
#include "workbench/channel_fit.h"
#include "workbench/channel_runner.h"
#include "workbench/params_writer.h"
#include "workbench/result/fit_json.h"
#include "workbench/result/results_json.h"

namespace sn::cli {
namespace {

struct FitCommandOptions {
  std::string input;
  std::string output;
  bool force = false;
  ResourceFlags resources;
  RecordingFlags recording;
  AnalysisFlags analysis;
  FitFlags fit;
};

bool IsJson(const std::string& path) { return path.size() >= 5 && path.substr(path.size() - 5) == ".json"; }

struct FittedChannel {
  ChannelAnalysis analysis;
  FitResult fit;
};

// From analysis.json: the curves only, so no likelihood refinement (noted per channel).
Expected<std::vector<FittedChannel>> FitAnalysisFile(const FitCommandOptions& o, const FitOptions& fit_options,
                                                     const CommonFlags& common, ParamsDocument& doc) {
  auto j = ReadJsonFile(o.input);
  if (!j) return std::unexpected(j.error());
  if (!j->contains("channels") || !(*j)["channels"].is_array() || (*j)["channels"].empty())
    return InputError(o.input + ": no 'channels' array (expected the output of sensornoise analyze)");
  std::vector<FittedChannel> out;
  for (const auto& c : (*j)["channels"]) {
    auto a = ChannelAnalysisFromJson(c, o.input);
    if (!a) return std::unexpected(a.error());
    Progress::Note(!common.quiet, "fit " + a->name);
    auto fit = FitChannel(*a, FitSamples::FromAnalysisFile(), fit_options);
    if (!fit) return std::unexpected(fit.error().WithContext(o.input + ": " + Clip(a->name)));
    out.push_back({std::move(*a), std::move(*fit)});
  }
  // Informational only: a missing or mistyped path leaves it empty.
  if (const auto rec = j->find("recording"); rec != j->end() && rec->is_object())
    if (const auto path = rec->find("path"); path != rec->end() && path->is_string())
      doc.recording_path = path->get<std::string>();
  doc.sample_rate_hz = out[0].analysis.sample_rate_hz;
  doc.samples = out[0].analysis.samples;
  return out;
}

// From the recording: each channel read once, analysed and fitted while its
// samples are in memory (the likelihood refinement needs them), `jobs` at a time.
Expected<std::vector<FittedChannel>> FitRecording(const FitCommandOptions& o, const FitOptions& fit_options,
                                                  const CommonFlags& common, ParamsDocument& doc) {
  auto options = o.analysis.ToOptions();
  if (!options) return std::unexpected(options.error());
  // The lines seed the fit's tones, as in `run` (from the PSD already computed: no extra pass).
  auto rec = InspectRecording(o.input, o.recording.ToOptions());
  if (!rec) return std::unexpected(rec.error());
  doc.recording_path = rec->path;
  doc.sample_rate_hz = rec->signals[0].sample_rate_hz;
  doc.samples = rec->signals[0].samples;
  return ForEachChannel<FittedChannel>(
      *rec, o.resources.Plan(*rec), [&](const ChannelRef& ref, WorkerBuffers& buffers) -> Expected<FittedChannel> {
        const std::string where = rec->path + ": " + Clip(ref.name());
        Progress::Note(!common.quiet, "fit " + ref.name() + ": analyse");
        auto a =
            AnalyzeChannel(buffers.samples, ref.signal->sample_rate_hz, *options, buffers.scratch, buffers.threads);
        if (!a) return std::unexpected(a.error().WithContext(where));
        a->name = ref.name();
        a->units = ref.signal->units;
        Progress::Note(!common.quiet, "fit " + ref.name() + ": fit");
        auto fit = FitChannel(*a, FitSamples::InMemory(buffers.samples.span()), fit_options);
        if (!fit) return std::unexpected(fit.error().WithContext(where));
        return FittedChannel{std::move(*a), std::move(*fit)};
      });
}

Status Run(const FitCommandOptions& o, const CommonFlags& common) {
  auto fit_options = o.fit.ToOptions();
  if (!fit_options) return std::unexpected(fit_options.error());
  if (auto ok = CheckOutputPath(o.output, o.force, {o.input}); !ok) return ok;
  ParamsDocument doc;
  auto fitted =
      IsJson(o.input) ? FitAnalysisFile(o, *fit_options, common, doc) : FitRecording(o, *fit_options, common, doc);
  if (!fitted) return std::unexpected(fitted.error());
  std::vector<std::string> unusable;
  for (const FittedChannel& c : *fitted) {
    const ChannelAnalysis& a = c.analysis;
    const FitResult& fit = c.fit;
    ParamsChannel pc;
    pc.model.name = a.name;
    pc.model.units = a.units;
    pc.model.model = FittedNoiseModel(fit, a.mean);
    pc.model.alternatives =
        CloseAlternatives(fit, fit.spec.ToString(), 1.0 / a.sample_rate_hz,
                          fit_options->identifiable_max_fraction * static_cast<double>(a.samples) / a.sample_rate_hz);
    const nlohmann::json j = FitResultToJson(fit, a.mean, a.units);
    pc.extra["fit"] = j["fit"];
    pc.extra["classical"] = j["classical"];
    if (!fit.usable) unusable.push_back(a.name + " (" + fit.termination + ": " + fit.message + ")");
    doc.channels.push_back(std::move(pc));
  }
  auto yaml = ParamsToYaml(doc);
  if (!yaml) return std::unexpected(yaml.error());
  if (auto ok = WriteFileAtomically(o.output, *yaml, o.force ? Replace::kYes : Replace::kNo); !ok) return ok;
  if (!unusable.empty()) {
    std::string list;
    for (const auto& u : unusable) list += (list.empty() ? "" : "; ") + u;
    return NumericalError(o.input + ": fit not usable for " + list + " (written to " + o.output +
                          " with usable: false)");
  }
  return {};
}

}  // namespace

void RegisterFitCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto options = std::make_shared<FitCommandOptions>();
  CLI::App* app = root.add_subcommand("fit", "fit the noise model (Ceres) to the Allan curve and PSD of each channel");
  app->add_option("input", options->input, "recording (.h5) or analysis.json from sensornoise analyze")->required();
  app->add_option("-o,--output", options->output, "params.yaml")->required();
  app->add_flag("--force", options->force, "replace an existing output file");
  options->resources.Add(*app);
  options->recording.Add(*app);
  options->analysis.Add(*app);
  options->fit.Add(*app);
  commands.push_back({app, [options, &common] { return Run(*options, common); }});
}

}  // namespace sn::cli
