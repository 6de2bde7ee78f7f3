// sensornoise analyze REC.h5 [--dataset PATH]... [--taus octave|decade|all|K] [--psd-segment S] -o analysis.json
//
// The `allan` and `psd` parts of results.json (docs/results.md), the
// other Allan-family statistics asked for with --stats, and the FFT lines.
#include <cstdio>
#include <sstream>

#include "cli/analysis_flags.h"
#include "cli/command.h"
#include "cli/progress.h"
#include "cli/resource_flags.h"
#include "lib/atomic_file.h"
#include "workbench/channel_runner.h"
#include "workbench/result/results_json.h"
#include "workbench/run_result_start.h"

namespace sn::cli {
namespace {

struct AnalyzeOptions {
  std::string input;
  std::string output;
  bool force = false;
  ResourceFlags resources;
  RecordingFlags recording;
  AnalysisFlags analysis;
};

Status Run(const AnalyzeOptions& o, const CommonFlags& common) {
  auto analysis_options = o.analysis.ToOptions();
  if (!analysis_options) return std::unexpected(analysis_options.error());
  if (auto ok = CheckOutputPath(o.output, o.force, {o.input}); !ok) return ok;
  auto rec = InspectRecording(o.input, o.recording.ToOptions());
  if (!rec) return std::unexpected(rec.error());
  auto results = AnalyzeRecording(*rec, *analysis_options, o.resources.Plan(*rec), TerminalNotes(!common.quiet));
  if (!results) return std::unexpected(results.error());
  nlohmann::json out = ResultsSkeleton(*rec);
  for (const ChannelAnalysis& a : *results) {
    out["channels"].push_back(ChannelAnalysisToJson(a));
    for (const std::string& w : a.warnings)
      if (!common.quiet) std::fprintf(stderr, "sensornoise analyze: warning: %s: %s\n", a.name.c_str(), w.c_str());
  }
  out["options"] = o.analysis.Describe();
  return WriteFileAtomically(o.output, out.dump(1) + "\n", o.force ? Replace::kYes : Replace::kNo);
}

}  // namespace

void RegisterAnalyzeCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto options = std::make_shared<AnalyzeOptions>();
  CLI::App* app =
      root.add_subcommand("analyze", "Allan deviation (with confidence intervals), Welch PSD and FFT lines");
  app->add_option("input", options->input, "recording (.h5)")->required();
  app->add_option("-o,--output", options->output, "analysis.json")->required();
  app->add_flag("--force", options->force, "replace an existing output file");
  options->resources.Add(*app);
  options->recording.Add(*app);
  options->analysis.Add(*app);
  commands.push_back({app, [options, &common] { return Run(*options, common); }});
}

}  // namespace sn::cli
