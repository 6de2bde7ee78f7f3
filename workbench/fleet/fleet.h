// `sensornoise fleet` (docs/fleet.md): many recordings of units of one sensor
// type, each characterised as `run` does into OUTDIR/units/<unit>/, its record
// OUTDIR/units/<unit>/unit.json written the moment the unit is finished (a
// killed job resumes without redoing it), then the fleet summary (fleet.json,
// fleet.csv, fleet_report.html/.md). A unit that cannot be characterised fails
// alone, with its reason in the summary.
//
// Every unit runs with one thread inside, so its results are the same whether
// the fleet runs units on threads of one process or on MPI ranks
// (workbench/fleet/mpi_fleet.h): the work queue decides who does a unit, never what
// comes out.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "lib/error.h"
#include "workbench/pipeline.h"

namespace sn {

struct FleetUnit {
  std::string name;       ///< folder name under units/ (the file stem, made unique)
  std::string recording;  ///< path as listed
};

/// The units of `inputs`: each a folder (its *.h5, sorted), a glob pattern
/// (* ? [ ]; matches sorted), a recording (.h5), or a list file (one recording
/// per line, # comments, paths relative to the list's folder). Names are the
/// file stems; stems that collide take their parent folder's name in front
/// ("lab1_imu"). Input errors: nothing found, a listed file missing, two units
/// of one name, the same recording twice.
Expected<std::vector<FleetUnit>> ListFleetUnits(const std::vector<std::string>& inputs);

struct FleetOptions {
  /// What every unit's `run` uses (analysis, fit, spec, smoother, max_memory_gb);
  /// recording, outdir, jobs and progress are set per unit.
  PipelineOptions unit;
  std::filesystem::path outdir;
  bool resume = false;  ///< keep finished units (same recording size and time)
  bool force = false;   ///< start over in an OUTDIR that holds a fleet
  int jobs = 0;         ///< units at once in this process (0: all cores)
  ProgressNote progress;
};

/// One unit's outcome: what units/<unit>/unit.json holds.
struct FleetUnitRecord {
  std::string name;
  std::string recording;
  std::string status;  ///< "done" | "failed"
  int exit_code = 0;   ///< what `run` would have exited with (0, 3, 4, 5, 6)
  std::string reason;  ///< the error line of a failed unit, or the exit 4/6 reason
  double seconds = 0.0;
  bool resumed = false;  ///< finished by an earlier job (not written in unit.json)
  nlohmann::json json;   ///< the whole record
};

/// An exclusive lock on OUTDIR (OUTDIR/.sensornoise-fleet.lock, flock): a second
/// fleet job on the same folder is refused, not interleaved. Held until destroyed.
class FleetLock {
 public:
  static Expected<FleetLock> Take(const std::filesystem::path& outdir);
  FleetLock(FleetLock&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  FleetLock& operator=(FleetLock&&) = delete;
  ~FleetLock();

 private:
  explicit FleetLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

/// Checks OUTDIR before any unit runs: refuses a folder that holds a fleet
/// unless `resume` or `force`, and a unit name that is an existing file.
Status PrepareFleetFolder(const FleetOptions& options, const std::vector<FleetUnit>& units);

/// The finished record of `unit` when `resume` holds one for the same
/// recording (size and modification time), else nothing.
std::optional<FleetUnitRecord> FinishedUnit(const FleetOptions& options, const FleetUnit& unit);

/// Runs one unit (one thread) into OUTDIR/units/<unit>/ and writes its
/// unit.json atomically; never fails: a unit that cannot be characterised is
/// a record with status "failed" and the reason.
FleetUnitRecord RunFleetUnit(const FleetOptions& options, const FleetUnit& unit);

/// Hands out unit indices: in one process an atomic counter, under MPI a
/// counter shared by the ranks. Returns nothing when every unit is taken.
using FleetQueue = std::function<std::optional<std::size_t>()>;

/// Runs the units the queue hands to this process, `options.jobs` at a time
/// (finished units of a resumed job are skipped). Returns the records of the
/// units this process handled.
std::vector<FleetUnitRecord> RunFleetUnits(const FleetOptions& options, const std::vector<FleetUnit>& units,
                                           const FleetQueue& queue);

/// Reads every unit's unit.json back (they are the truth on disk, whoever
/// wrote them) and writes fleet.json, fleet.csv, fleet_report.html,
/// fleet_report.md and fleet_figures/ atomically into OUTDIR.
struct FleetSummary {
  int units = 0, done = 0, failed = 0, spec_failed = 0, resumed = 0;
  std::vector<std::string> outliers;  ///< "unit-003 gyro/x arw"
  int exit_code = 0;                  ///< 6 any spec failure, else 3 any failed unit, else 0
};
Expected<FleetSummary> WriteFleetSummary(const FleetOptions& options, const std::vector<FleetUnit>& units);

/// The names written at OUTDIR's top.
std::vector<std::string> FleetOutputNames();

/// Whether `record` has the shape a finished unit's unit.json has (the types
/// of every field the summary reads): one of another shape is not a finished
/// unit (`--resume` redoes it; the summary reports it as not readable).
bool IsUnitRecord(const nlohmann::json& record);

}  // namespace sn
