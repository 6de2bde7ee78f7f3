// sensornoise fleet (FOLDER | 'GLOB' | LIST.txt | REC.h5...) -o OUTDIR [--resume] [--spec SPEC.yaml] [--jobs N]
// mpirun -n K sensornoise fleet ...            (built with -DSN_MPI=ON)
//
// Every unit characterised as `run` does, then the fleet summary
// (workbench/fleet/fleet.h; docs/fleet.md). Under an MPI launcher the units are
// shared among the ranks by a dynamic queue (workbench/fleet/mpi_fleet.h).
#include <cstdio>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/analysis_flags.h"
#include "cli/command.h"
#include "cli/fit_options.h"
#include "cli/flag_checks.h"
#include "cli/progress.h"
#include "lib/parallel.h"
#include "workbench/fleet/fleet.h"
#ifdef SN_WITH_MPI
#include "workbench/fleet/mpi_fleet.h"
#endif

namespace sn::cli {
namespace {

struct FleetFlags {
  std::vector<std::string> inputs;
  std::string outdir;
  std::string spec_path;
  bool resume = false;
  bool force = false;
  bool smoother = false;
  int jobs = 0;
  double max_memory_gb = 2.0;
  RecordingFlags recording;
  AnalysisFlags analysis;
  FitFlags fit;
};

Expected<FleetOptions> ToOptions(const FleetFlags& f, const CommonFlags& common) {
  if (f.resume && f.force) return UsageError("--resume keeps finished units, --force redoes them: give one");
  if (f.outdir.empty()) return UsageError("-o: the output folder name is empty");
  FleetOptions o;
  o.outdir = f.outdir;
  o.resume = f.resume;
  o.force = f.force;
  o.jobs = f.jobs > 0 ? f.jobs : DefaultJobs();
  o.progress = TerminalNotes(!common.quiet);
  auto analysis = f.analysis.ToOptions();
  if (!analysis) return std::unexpected(analysis.error());
  auto fit = f.fit.ToOptions();
  if (!fit) return std::unexpected(fit.error());
  PipelineOptions& p = o.unit;
  p.recording_options = f.recording.ToOptions();
  p.analysis = *analysis;
  p.analysis_description = f.analysis.Describe();
  p.fit = *fit;
  p.fit_description = f.fit.Describe();
  p.smoother = f.smoother;
  // The budget is the process's: each of the units at once gets its share.
  p.max_memory_gb = f.max_memory_gb / o.jobs;
  p.command_line = CommandLine();
  if (!f.spec_path.empty()) {
    auto spec = ReadSpecFile(f.spec_path);
    if (!spec) return std::unexpected(spec.error());
    p.spec = std::move(*spec);
  }
  return o;
}

Status Outcome(const FleetSummary& s, const FleetOptions& o) {
  std::string text = fmt::format("fleet: {} units, {} characterised, {} failed", s.units, s.done, s.failed);
  if (o.unit.spec) text += fmt::format(", {} outside the spec", s.spec_failed);
  if (!s.outliers.empty()) text += fmt::format(", {} figures stand out", s.outliers.size());
  text += fmt::format("\nwrote {}/fleet_report.html\n", o.outdir.string());
  std::fwrite(text.data(), 1, text.size(), stdout);
  std::fflush(stdout);
  if (s.exit_code == static_cast<int>(ErrorCode::kSpecFail))
    return std::unexpected(Error{ErrorCode::kSpecFail, fmt::format("{}: {} of {} units outside the spec",
                                                                   o.outdir.string(), s.spec_failed, s.units)});
  if (s.exit_code != 0)
    return InputError(fmt::format("{}: {} of {} units could not be characterised (fleet.csv gives the reasons)",
                                  o.outdir.string(), s.failed, s.units));
  return {};
}

Status RunInProcess(const FleetOptions& o, const std::vector<FleetUnit>& units) {
  auto lock = FleetLock::Take(o.outdir);
  if (!lock) return std::unexpected(lock.error());
  if (auto ok = PrepareFleetFolder(o, units); !ok) return ok;
  std::atomic<std::size_t> next{0};
  RunFleetUnits(o, units, [&]() -> std::optional<std::size_t> {
    const std::size_t i = next++;
    if (i >= units.size()) return std::nullopt;
    return i;
  });
  auto summary = WriteFleetSummary(o, units);
  if (!summary) return std::unexpected(summary.error());
  return Outcome(*summary, o);
}

#ifdef SN_WITH_MPI
/// Ranks other than 0 end with rank 0's exit code and print nothing (an Error
/// with an empty message), so mpirun shows one line and one status.
Status RunOnRanks(const FleetOptions& options, const std::vector<FleetUnit>& units) {
  auto session = mpi::Session::Start();
  if (!session) return std::unexpected(session.error());
  FleetOptions o = options;
  if (session->rank() != 0) o.progress = {};
  std::optional<FleetLock> lock;
  std::string problem;
  if (session->rank() == 0) {
    auto taken = FleetLock::Take(o.outdir);
    if (!taken) {
      problem = taken.error().message;
    } else {
      lock.emplace(std::move(*taken));
      if (auto ok = PrepareFleetFolder(o, units); !ok) problem = ok.error().message;
    }
  }
  problem = session->Broadcast(problem);
  if (!problem.empty()) return InputError(session->rank() == 0 ? problem : "");
  mpi::RunFleetOnRanks(*session, o, units);
  int code = 0;
  Status status;
  if (session->rank() == 0) {
    auto summary = WriteFleetSummary(o, units);
    status = summary ? Outcome(*summary, o) : Status(std::unexpected(summary.error()));
    code = status ? 0 : static_cast<int>(status.error().code);
  }
  code = session->Broadcast(code);
  if (session->rank() == 0) return status;
  if (code == 0) return {};
  return std::unexpected(Error{static_cast<ErrorCode>(code), ""});
}
#endif

Status Run(const FleetFlags& flags, const CommonFlags& common) {
  auto options = ToOptions(flags, common);
  if (!options) return std::unexpected(options.error());
  auto units = ListFleetUnits(flags.inputs);
  if (!units) return std::unexpected(units.error());
#ifdef SN_WITH_MPI
  if (mpi::LaunchedByMpi()) return RunOnRanks(*options, *units);
#endif
  return RunInProcess(*options, *units);
}

}  // namespace

void RegisterFleetCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto flags = std::make_shared<FleetFlags>();
  CLI::App* app = root.add_subcommand("fleet",
                                      "characterise many units of one type: per-unit results, the spread "
                                      "across the batch, spec screening (MPI with mpirun)");
  app->add_option("inputs", flags->inputs, "recordings: a folder (its *.h5), a quoted glob, a list file or .h5 files")
      ->required();
  app->add_option("-o,--output", flags->outdir, "output folder (units/<unit>/ and the fleet summary)")->required();
  app->add_flag("--resume", flags->resume, "keep the units a killed job finished (same recording size and time)");
  app->add_flag("--force", flags->force, "start over in an OUTDIR that holds a fleet");
  app->add_option("--spec", flags->spec_path, "datasheet limits (docs/fleet.md, Spec files); exit 6 when a unit fails")
      ->check(CLI::ExistingFile);
  app->add_flag("--smoother", flags->smoother, "also run the RTS smoother in each unit's validation");
  app->add_option("--jobs", flags->jobs, "units at once in this process (default: all cores; one thread each)")
      ->check(NonNegativeInteger());
  app->add_option("--max-memory", flags->max_memory_gb,
                  "GB of channel buffers for this process, shared by the "
                  "units at once")
      ->check(FiniteNumber(FlagBound::kPositive))
      ->capture_default_str();
  flags->recording.Add(*app);
  flags->analysis.Add(*app);
  flags->fit.Add(*app);
  commands.push_back({app, [flags, &common] { return Run(*flags, common); }});
}

}  // namespace sn::cli
