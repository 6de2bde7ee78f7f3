// sensornoise run REC.h5 -o OUTDIR [--model auto|SPEC] [--jobs N]
// sensornoise run --demo -o OUTDIR
//
// The whole job in one command (workbench/pipeline.h). --demo first simulates the
// seed paper's Table 1 sensor (2e5 s at 100 Hz) into OUTDIR and fits the
// paper's model (white + gm) unless --model says otherwise.
#include <cstdio>

#include <fmt/format.h>

#include "cli/analysis_flags.h"
#include "cli/command.h"
#include "cli/fit_options.h"
#include "cli/flag_checks.h"
#include "cli/progress.h"
#include "cli/resource_flags.h"
#include "lib/output_folder.h"
#include "workbench/demo.h"
#include "workbench/pipeline.h"

namespace sn::cli {
namespace {

struct RunOptions {
  PipelineOptions pipeline;
  RecordingFlags recording_flags;
  AnalysisFlags analysis;
  FitFlags fit;
  ResourceFlags resources;  ///< --jobs, --max-memory
  bool strict = false;      ///< exit 5 when a verdict is fail
  bool demo = false;
  bool force = false;
  bool keep_recording = false;
  bool model_given = false;  ///< --model on the command line
  std::string spec_path;     ///< --spec SPEC.yaml
  double demo_duration_s = 200000.0;
  std::uint64_t seed = 1;
};

Status Run(RunOptions o, const CommonFlags& common, const std::string& command_line) {
  PipelineOptions& p = o.pipeline;
  p.progress = TerminalNotes(!common.quiet);
  p.command_line = command_line;
  if (o.demo == !p.recording.empty()) return UsageError("give a recording, or --demo");
  if (p.outdir.empty()) return UsageError("-o: the output folder name is empty");
  OutputFolderOptions folder_options;
  folder_options.force = o.force;
  folder_options.names = PipelineOutputNames();
  if (o.demo && o.keep_recording) folder_options.names.push_back(kDemoRecordingName);
  if (!o.demo) folder_options.inputs.push_back(p.recording);
  if (!o.spec_path.empty()) {
    folder_options.inputs.push_back(o.spec_path);
    auto spec = ReadSpecFile(o.spec_path);
    if (!spec) return std::unexpected(spec.error());
    p.spec = std::move(*spec);
  }
  auto output = OutputFolder::Open(p.outdir, folder_options);
  if (!output) return std::unexpected(output.error());
  if (o.demo) {
    DemoOptions demo;
    demo.duration_s = o.demo_duration_s;
    demo.seed = o.seed;
    demo.keep_recording = o.keep_recording;
    demo.jobs = o.resources.Jobs();
    Note(p.progress, "run: simulating the Table 1 sensor");
    if (auto ok = PrepareDemo(demo, *output, p); !ok) return ok;
    // The paper's model structure (wide-band noise + one first-order GM) unless the
    // user asks otherwise: on 20 correlation times the automatic selection prefers
    // the random-walk approximation of the GM by BIC (both pass validation).
    if (!o.model_given) o.fit.model = "white+gm";
  }
  auto analysis = o.analysis.ToOptions();
  if (!analysis) return std::unexpected(analysis.error());
  auto fit = o.fit.ToOptions();
  if (!fit) return std::unexpected(fit.error());
  p.recording_options = o.recording_flags.ToOptions();
  p.analysis = *analysis;
  p.analysis_description = o.analysis.Describe();
  p.fit = *fit;
  p.fit_description = o.fit.Describe();
  p.jobs = o.resources.Jobs();
  p.max_memory_gb = o.resources.max_memory_gb;
  const std::string shown_recording = p.recording;
  auto summary = RunPipeline(p, *output);
  if (!summary) return std::unexpected(summary.error());
  std::string text;
  for (const std::string& line : summary->channel_lines) text += line + "\n";
  text += fmt::format("wrote {}/report.html in {:.1f} s\n", p.outdir, summary->seconds);
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
  return PipelineStatus(*summary, shown_recording, o.strict);
}

}  // namespace

void RegisterRunCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* app = root.add_subcommand("run", "the whole job: analyse, fit, validate, export and report");
  app->add_option("input", options->pipeline.recording, "recording (.h5)");
  app->add_flag("--demo", options->demo, "simulate the seed paper's Table 1 sensor (2e5 s, 100 Hz) and run on it");
  app->add_option("-o,--output", options->pipeline.outdir, "output folder")->required();
  app->add_flag("--force", options->force, "replace the files of an earlier run in OUTDIR");
  options->resources.Add(*app);
  app->add_flag("--smoother", options->pipeline.smoother, "also run the RTS smoother");
  app->add_flag(
      "--no-fallback", [options](std::int64_t) { options->pipeline.fallback = false; },
      "--model auto: keep the selected model when it fails its own check (default: fit and check the "
      "runners-up and the larger nested models, and keep the first that passes)");
  app->add_flag("--strict", options->strict, "exit 5 when the verdict of any channel is fail");
  app->add_option("--spec", options->spec_path,
                  "datasheet limits (docs/fleet.md, Spec files); exit 6 when a figure fails")
      ->check(CLI::ExistingFile);
  app->add_flag("--keep-recording", options->keep_recording, "--demo: keep the simulated recording in OUTDIR");
  app->add_option("--demo-duration", options->demo_duration_s, "--demo: simulated duration [s]")
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--demo-seed", options->seed, "--demo: simulation seed");
  options->recording_flags.Add(*app);
  options->analysis.Add(*app);
  options->fit.Add(*app);
  commands.push_back({app, [options, &common, app] {
                        options->model_given = app->get_option("--model")->count() > 0;
                        return Run(*options, common, CommandLine());
                      }});
}

}  // namespace sn::cli
