// sensornoise simulate (--preset NAME | --model MODEL.yaml) --duration S [--rate HZ] [--seed N] -o REC.h5
// sensornoise simulate ... --fleet N [--spread P] -o FOLDER
//
// Generates in chunks (memory bounded whatever the duration), channels of a
// chunk in parallel, each channel from its own seeded stream, so the output is
// bit-for-bit reproducible for a seed and independent of --jobs
// (workbench/model_simulation.h).
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "cli/progress.h"
#include "lib/atomic_file.h"
#include "lib/parallel.h"
#include "workbench/fleet/fleet_simulation.h"
#include "workbench/model_file_json.h"
#include "workbench/model_simulation.h"
#include "workbench/presets.h"
#include "workbench/result/model_json.h"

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
  int fleet = 0;          ///< --fleet N: N units into the folder -o
  double spread = 0.1;    ///< --spread P: log-sd of the unit-to-unit scatter
  bool spread_given = false;
};

/// Writes one simulated recording with a progress line on a terminal.
Status WriteWithProgress(ModelSimulation& simulation, const std::string& path, const SimulateOptions& o,
                         const std::string& label, const CommonFlags& common) {
  Progress progress(label, simulation.samples(), !common.quiet);
  long long reported = 0;
  const int jobs = o.jobs > 0 ? o.jobs : DefaultJobs();
  if (auto ok = WriteSimulatedRecording(simulation, path, o.force, o.model_path, o.no_truth, jobs,
                                        [&](long long done, long long) {
                                          progress.Advance(done - reported);
                                          reported = done;
                                        });
      !ok)
    return ok;
  progress.Finish();
  return {};
}

/// `simulate --fleet N`: unit-001.h5 ... into the folder `o.output`, each with
/// its drawn model as its truth, and fleet_truth.json listing every unit's model.
Status RunFleet(const SimulateOptions& o, const ModelFile& nominal, const CommonFlags& common) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(o.output, ec) && !fs::is_directory(o.output, ec))
    return InputError(o.output + ": --fleet writes a folder of recordings; this is a file");
  std::vector<std::string> names;
  for (int u = 0; u < o.fleet; ++u) names.push_back(FleetUnitFileName(u, o.fleet));
  names.push_back("fleet_truth.json");
  if (!o.force)
    for (const std::string& n : names)
      if (fs::exists(fs::path(o.output) / n, ec))
        return InputError((fs::path(o.output) / n).string() + ": exists (--force replaces it)");
  fs::create_directories(o.output, ec);
  if (ec) return InputError(o.output + ": cannot create the folder: " + ec.message());
  nlohmann::json truth = {{"nominal", ModelFileToJson(nominal)},
                          {"spread", o.spread},
                          {"seed", o.seed},
                          {"units", nlohmann::json::array()}};
  for (int u = 0; u < o.fleet; ++u) {
    const std::string path = (fs::path(o.output) / FleetUnitFileName(u, o.fleet)).string();
    ModelFile unit = DrawFleetUnit(nominal, o.spread, o.seed, u);
    const std::uint64_t seed = FleetUnitSeed(o.seed, u);
    truth["units"].push_back(
        {{"file", FleetUnitFileName(u, o.fleet)}, {"seed", seed}, {"model", ModelFileToJson(unit)}});
    auto simulation = ModelSimulation::Create(std::move(unit), o.duration_s, o.rate_hz, seed, o.model_path);
    if (!simulation) return std::unexpected(simulation.error());
    if (auto ok = WriteWithProgress(*simulation, path, o, fmt::format("simulate unit {}/{}", u + 1, o.fleet), common);
        !ok)
      return ok;
  }
  return WriteFileAtomically((fs::path(o.output) / "fleet_truth.json").string(), truth.dump(1) + "\n");
}

Status Run(const SimulateOptions& o, const CommonFlags& common) {
  if (o.preset.empty() == o.model_path.empty())
    return UsageError("give exactly one of --preset NAME or --model MODEL.yaml");
  if (o.fleet == 0 && o.spread_given) return UsageError("--spread needs --fleet N");
  if (o.fleet == 0)
    if (auto ok = CheckOutputPath(o.output, o.force, {o.model_path}); !ok) return ok;
  Expected<ModelFile> model = o.preset.empty() ? ReadModelFile(o.model_path) : PresetModel(o.preset);
  if (!model) return std::unexpected(model.error());
  if (o.fleet > 0) return RunFleet(o, *model, common);
  auto simulation = ModelSimulation::Create(std::move(*model), o.duration_s, o.rate_hz, o.seed, o.model_path);
  if (!simulation) return std::unexpected(simulation.error());
  return WriteWithProgress(*simulation, o.output, o, "simulate", common);
}

}  // namespace

void RegisterSimulateCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* app = root.add_subcommand("simulate", "simulate a recording of a noise model (seeded, reproducible)");
  app->add_option("--preset", options->preset, std::string("built-in sensor: ") + PresetNames());
  app->add_option("--model", options->model_path, "noise model YAML (params.yaml schema)")->check(CLI::ExistingFile);
  app->add_option("--duration", options->duration_s, "record length [s]")
      ->required()
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--rate", options->rate_hz, "sample rate [Hz] (default: the model's, else 100)")
      ->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--seed", options->seed, "random seed (default 1)");
  app->add_option("-o,--output", options->output, "output recording (.h5)")->required();
  app->add_flag("--force", options->force, "replace an existing output file");
  app->add_option("--jobs", options->jobs, "threads (default: all cores)")->check(NonNegativeInteger());
  app->add_flag("--no-truth", options->no_truth, "do not write /truth (the simulated bias variation and model)");
  app->add_option("--fleet", options->fleet, "N units into the folder -o (unit-001.h5 ..., fleet_truth.json)")
      ->check(CLI::Range(1, 100000));
  CLI::Option* spread = app->add_option("--spread", options->spread,
                                        "--fleet: log-sd of each parameter across units (default 0.1: ~10 %)")
                            ->check(FiniteNumber(FlagBound::kNonNegative));
  commands.push_back({app, [options, &common, spread] {
                        options->spread_given = spread->count() > 0;
                        return Run(*options, common);
                      }});
}

}  // namespace sn::cli
