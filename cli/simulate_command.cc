// sensornoise simulate (--preset NAME | --model MODEL.yaml) --duration S [--rate HZ] [--seed N] -o REC.h5
//
// Generates in chunks (memory bounded whatever the duration), channels of a
// chunk in parallel, each channel from its own seeded stream, so the output is
// bit-for-bit reproducible for a seed and independent of --jobs
// (lib/workbench/model_simulation.h).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "lib/workbench/model_simulation.h"
#include "lib/workbench/presets.h"
#include "cli/progress.h"
#include "lib/atomic_file.h"
#include "lib/parallel.h"

namespace sn::cli {
namespace {

struct SimulateOptions {
  std::string preset;
  std::string model_path;
  double duration_s = 0.0;
  std::optional<double> rate_hz;
  std::uint64_t seed = 1;
  std::string output;
  bool force = false;
  int jobs = 0;
  bool no_truth = false;  ///< skip /truth (halves the bytes written)
};

Status Run(const SimulateOptions& o, const CommonFlags& common) {
  if (o.preset.empty() == o.model_path.empty()) return UsageError("give exactly one of --preset NAME or --model MODEL.yaml");
  if (auto ok = CheckOutputPath(o.output, o.force, {o.model_path}); !ok) return ok;
  Expected<ModelFile> model = o.preset.empty() ? ReadModelFile(o.model_path) : PresetModel(o.preset);
  if (!model) return std::unexpected(model.error());
  auto simulation = ModelSimulation::Create(std::move(*model), o.duration_s, o.rate_hz, o.seed, o.model_path);
  if (!simulation) return std::unexpected(simulation.error());
  Progress progress("simulate", simulation->samples(), !common.quiet);
  long long reported = 0;
  const int jobs = o.jobs > 0 ? o.jobs : DefaultJobs();
  if (auto ok = WriteSimulatedRecording(*simulation, o.output, o.force, o.model_path, o.no_truth, jobs,
                                        [&](long long done, long long) {
                                          progress.Advance(done - reported);
                                          reported = done;
                                        });
      !ok)
    return ok;
  progress.Finish();
  return {};
}

}  // namespace

void RegisterSimulateCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* app = root.add_subcommand("simulate", "simulate a recording of a noise model (seeded, reproducible)");
  app->add_option("--preset", options->preset, std::string("built-in sensor: ") + PresetNames());
  app->add_option("--model", options->model_path, "noise model YAML (params.yaml schema)")->check(CLI::ExistingFile);
  app->add_option("--duration", options->duration_s, "record length [s]")->required()->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--rate", options->rate_hz, "sample rate [Hz] (default: the model's, else 100)")->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--seed", options->seed, "random seed (default 1)");
  app->add_option("-o,--output", options->output, "output recording (.h5)")->required();
  app->add_flag("--force", options->force, "replace an existing output file");
  app->add_option("--jobs", options->jobs, "threads (default: all cores)")->check(NonNegativeInteger());
  app->add_flag("--no-truth", options->no_truth, "do not write /truth (the simulated bias variation and model)");
  commands.push_back({app, [options, &common] { return Run(*options, common); }});
}

}  // namespace sn::cli
