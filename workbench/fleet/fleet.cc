#include "workbench/fleet/fleet.h"
#include "lib/text_file.h"

#include <fcntl.h>
#include <glob.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "fitters/classical_figures.h"
#include "lib/atomic_file.h"
#include "lib/message_text.h"
#include "lib/parallel.h"
#include "lib/units.h"
#include "workbench/params_yaml.h"
#include "workbench/result/run_result_json.h"

namespace sn {
namespace fs = std::filesystem;

bool IsUnitRecord(const nlohmann::json& r) {
  auto is = [](const nlohmann::json& object, const char* key, auto test) {
    const auto it = object.find(key);
    return it == object.end() || test(*it);
  };
  const auto string = [](const nlohmann::json& v) { return v.is_string(); };
  const auto integer = [](const nlohmann::json& v) { return v.is_number_integer(); };
  const auto number = [](const nlohmann::json& v) { return v.is_number() || v.is_null(); };
  if (!r.is_object() || !r.contains("status") || !r["status"].is_string()) return false;
  if (!is(r, "unit", string) || !is(r, "reason", string) || !is(r, "spec_verdict", string) ||
      !is(r, "exit_code", integer) || !is(r, "seconds", number) || !is(r, "recording_size", integer) ||
      !is(r, "recording_mtime_ns", integer))
    return false;
  if (!r.contains("channels") || !r["channels"].is_array()) return false;
  for (const nlohmann::json& c : r["channels"]) {
    if (!c.is_object() || !is(c, "name", string) || !is(c, "model", string) || !is(c, "verdict", string) ||
        !is(c, "usable", [](const nlohmann::json& v) { return v.is_boolean(); }))
      return false;
    if (c.contains("figures")) {
      if (!c["figures"].is_object()) return false;
      for (const auto& [key, f] : c["figures"].items())
        if (!f.is_object() || !is(f, "unit", string) || !is(f, "value", number)) return false;
    }
    if (c.contains("spec")) {
      if (!c["spec"].is_array()) return false;
      for (const nlohmann::json& check : c["spec"])
        if (!check.is_object() || !is(check, "figure", string) || !is(check, "verdict", string) ||
            !is(check, "value", number) || !is(check, "max", number))
          return false;
    }
  }
  return true;
}

namespace {

bool IsPattern(const std::string& s) { return s.find_first_of("*?[") != std::string::npos; }

Status AddFile(const fs::path& path, std::vector<fs::path>& out) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return InputError(path.string() + ": no such recording");
  out.push_back(path);
  return {};
}

Status ExpandInput(const std::string& input, std::vector<fs::path>& out) {
  std::error_code ec;
  if (IsPattern(input) && !fs::exists(input, ec)) {
    glob_t g{};
    const int rc = glob(input.c_str(), 0, nullptr, &g);
    std::vector<fs::path> found;
    if (rc == 0)
      for (std::size_t i = 0; i < g.gl_pathc; ++i) found.emplace_back(g.gl_pathv[i]);
    globfree(&g);
    if (found.empty()) return InputError(Clip(input) + ": the pattern matches no file");
    std::sort(found.begin(), found.end());
    for (const fs::path& p : found)
      if (fs::is_regular_file(p, ec)) out.push_back(p);
    return {};
  }
  if (fs::is_directory(input, ec)) {
    std::vector<fs::path> found;
    for (const auto& e : fs::directory_iterator(input, ec)) {
      if (e.path().extension() != ".h5") continue;
      // An entry whose status cannot be taken (a symbolic-link loop, a
      // dangling link) is named, not thrown: it was meant as a unit.
      std::error_code status;
      const bool regular = e.is_regular_file(status);
      if (status) return InputError(e.path().string() + ": " + status.message());
      if (regular) found.push_back(e.path());
    }
    if (ec) return InputError(input + ": cannot list the folder: " + ec.message());
    if (found.empty()) return InputError(input + ": the folder holds no .h5 recording");
    std::sort(found.begin(), found.end());
    out.insert(out.end(), found.begin(), found.end());
    return {};
  }
  if (!fs::exists(input, ec)) return InputError(Clip(input) + ": no such file, folder or pattern");
  if (fs::path(input).extension() == ".h5") return AddFile(input, out);
  // A list file: one recording per line.
  auto list = ReadTextFile(input, kMaxSmallTextBytes, "list file");
  if (!list) return std::unexpected(list.error());
  std::istringstream in(*list);
  const fs::path base = fs::path(input).parent_path();
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    line = line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
    const fs::path p = fs::path(line).is_absolute() ? fs::path(line) : base / line;
    if (auto ok = AddFile(p, out); !ok)
      return std::unexpected(ok.error().WithContext(input + ": line " + std::to_string(number)));
  }
  return {};
}

struct RecordingIdentity {
  long long size = -1;
  long long mtime_ns = -1;
};

RecordingIdentity Identify(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  return {static_cast<long long>(st.st_size),
          static_cast<long long>(st.st_mtim.tv_sec) * 1'000'000'000LL + st.st_mtim.tv_nsec};
}

fs::path UnitFolder(const FleetOptions& o, const FleetUnit& u) { return o.outdir / "units" / u.name; }

Expected<nlohmann::json> ReadJson(const fs::path& path) {
  auto text = ReadTextFile(path, kMaxSmallTextBytes, "unit record");
  if (!text) return std::unexpected(text.error());
  try {
    return nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    return InputError(path.string() + ": not valid JSON: " + Clip(e.what()));
  }
}

nlohmann::json Figure(double value_si, double conventional, const std::string& unit) {
  return {{"si", value_si}, {"value", conventional}, {"unit", unit}};
}

/// The figures of each channel of a finished unit, in SI and conventional units
/// (IEEE Std 952-1997 Annex C): N (the effective white level above a front end),
/// B (the fitted flicker term, else the ADEV read-off), K, and the first slow GM.
Expected<nlohmann::json> UnitChannels(const fs::path& folder) {
  auto results = ReadRunResult(folder / "results.json");
  if (!results) return std::unexpected(results.error());
  auto params = ReadModelFile((folder / "params.yaml").string());
  if (!params) return std::unexpected(params.error());
  nlohmann::json out = nlohmann::json::array();
  const double rate = params->sample_rate_hz.value_or(0.0);
  const double tau0 = rate > 0.0 ? 1.0 / rate : 0.0;
  for (const ChannelModel& c : params->channels) {
    const ChannelRecord* r = nullptr;
    for (const ChannelRecord& ch : results->channels)
      if (ch.analysis.name == c.name) r = &ch;
    if (!r) return InputError((folder / "results.json").string() + ": no channel " + Quote(c.name));
    const UnitScale scale = ClassifyUnits(c.units);
    const SensorKind kind = scale.quantity == Quantity::kAngularRate    ? SensorKind::kGyro
                            : scale.quantity == Quantity::kAcceleration ? SensorKind::kAccelerometer
                                                                        : SensorKind::kOther;
    nlohmann::json ch = {{"name", c.name}, {"units", c.units}};
    ch["model"] = r->fit ? r->fit->spec.ToString() : std::string();
    ch["usable"] = r->fit && r->fit->usable;
    ch["verdict"] = r->validation ? r->validation->verdict : std::string();
    if (r->spec) ch["spec"] = SpecChecksToJson(*r->spec);
    nlohmann::json figures = nlohmann::json::object();
    const NoiseModel& m = c.model;
    std::optional<double> n, b, k;
    if (const double eff = EffectiveWhiteDensity(m, tau0); eff > 0.0) n = eff * scale.to_si;
    if (m.bias_instability && m.bias_instability->value > 0.0) {
      b = m.bias_instability->value * scale.to_si;
    } else if (r->fit && r->fit->classical.bias_instability) {
      b = *r->fit->classical.bias_instability * scale.to_si;
    }
    if (m.random_walk && m.random_walk->value > 0.0) k = m.random_walk->value * scale.to_si;
    const auto conventional = ToConventionalUnits(n, b, k, kind);
    auto put = [&](const char* key, std::optional<double> si, const std::vector<std::string>& names) {
      if (!si) return;
      for (const ConventionalFigure& f : conventional)
        if (std::find(names.begin(), names.end(), f.name) != names.end()) {
          figures[key] = Figure(*si, f.value, f.unit);
          return;
        }
      figures[key] = Figure(*si, *si, kind == SensorKind::kOther ? c.units : "SI");
    };
    put("N", n, {"ARW", "noise density"});
    put("B", b, {"bias instability"});
    put("K", k, {"RRW", "acceleration random walk", "random walk"});
    std::string gm_name;
    for (std::size_t i = 0; i < m.gauss_markov.size(); ++i) {
      const GaussMarkovTerm& gm = m.gauss_markov[i];
      if (IsFrontEnd(gm, tau0)) continue;
      const auto g = ToConventionalUnits(std::nullopt, gm.sigma.value * scale.to_si, std::nullopt, kind);
      figures["GM_sigma"] = Figure(gm.sigma.value * scale.to_si, g.empty() ? gm.sigma.value : g[0].value,
                                   g.empty() ? c.units : g[0].unit);
      figures["GM_T"] = Figure(gm.correlation_time_s.value, gm.correlation_time_s.value, "s");
      gm_name = "gauss_markov[" + std::to_string(i) + "]";
      break;
    }
    // The Cramér-Rao bound of each figure for this unit's record, relative
    // (fitters/cramer_rao.h): the fleet's spread is read against it. N is the
    // white density's bound (the effective level above a front end has none of
    // its own); B only when it is the fitted term, not the read-off.
    if (r->fit && r->fit->precision) {
      const PrecisionSummary& p = *r->fit->precision;
      auto bound = [&](const char* key, const std::string& name) {
        const ParameterBound* pb = p.Find(name);
        if (!figures.contains(key) || pb == nullptr || !(pb->crb > 0.0) || !std::isfinite(pb->crb)) return;
        figures[key]["relative_crb"] = pb->relative();
        figures[key]["determined"] = pb->determined();
      };
      bound("N", "white.density");
      if (m.bias_instability && m.bias_instability->value > 0.0) bound("B", "bias_instability.b");
      bound("K", "random_walk.density");
      if (!gm_name.empty()) {
        bound("GM_sigma", gm_name + ".sigma");
        bound("GM_T", gm_name + ".tau_c_s");
      }
    }
    ch["figures"] = figures;
    out.push_back(ch);
  }
  return out;
}

}  // namespace

std::vector<std::string> FleetOutputNames() {
  return {"fleet.json", "fleet.csv", "fleet_report.html", "fleet_report.md"};
}

Expected<std::vector<FleetUnit>> ListFleetUnits(const std::vector<std::string>& inputs) {
  if (inputs.empty()) return UsageError("give the recordings: a folder, a glob pattern, a list file or .h5 files");
  std::vector<fs::path> paths;
  for (const std::string& input : inputs)
    if (auto ok = ExpandInput(input, paths); !ok) return std::unexpected(ok.error());
  if (paths.empty()) return InputError("no recordings in " + Clip(inputs.front()));
  std::set<fs::path> seen;
  std::map<std::string, int> stems;
  for (const fs::path& p : paths) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(p, ec);
    if (!seen.insert(canonical).second) return InputError(p.string() + ": listed twice");
    ++stems[p.stem().string()];
  }
  std::vector<FleetUnit> units;
  std::set<std::string> names;
  for (const fs::path& p : paths) {
    std::string name = p.stem().string();
    if (stems[name] > 1) name = fs::weakly_canonical(p).parent_path().filename().string() + "_" + name;
    for (char& ch : name)
      if (ch == '/' || static_cast<unsigned char>(ch) < 0x20) ch = '_';
    if (name.empty() || name == "." || name == "..") return InputError(p.string() + ": no usable unit name");
    if (!names.insert(name).second)
      return InputError(p.string() + ": a second unit named " + Quote(name) + " (rename one recording)");
    units.push_back({name, p.string()});
  }
  return units;
}

Expected<FleetLock> FleetLock::Take(const fs::path& outdir) {
  std::error_code ec;
  fs::create_directories(outdir, ec);
  if (ec) return InputError(outdir.string() + ": cannot create the folder: " + ec.message());
  const fs::path path = outdir / ".sensornoise-fleet.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return InputError(path.string() + ": cannot open the lock file");
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    return InputError(outdir.string() + ": in use by another fleet job");
  }
  return FleetLock(fd);
}

FleetLock::~FleetLock() {
  if (fd_ >= 0) ::close(fd_);
}

Status PrepareFleetFolder(const FleetOptions& o, const std::vector<FleetUnit>& units) {
  std::error_code ec;
  if (fs::exists(o.outdir, ec) && !fs::is_directory(o.outdir, ec))
    return InputError(o.outdir.string() + ": exists and is not a folder");
  const bool holds_fleet = fs::exists(o.outdir / "fleet.json", ec) || fs::exists(o.outdir / "units", ec);
  if (holds_fleet && !o.resume && !o.force)
    return InputError(o.outdir.string() + ": holds a fleet already (--resume continues it, --force starts over)");
  for (const FleetUnit& u : units) {
    const fs::path folder = UnitFolder(o, u);
    if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
      return InputError(folder.string() + ": exists and is not a folder");
    for (const std::string& name : FleetOutputNames())
      if (SameFile(o.outdir / name, u.recording))
        return InputError(u.recording + ": is an output of the fleet (" + name + ")");
  }
  fs::create_directories(o.outdir / "units", ec);
  if (ec) return InputError((o.outdir / "units").string() + ": cannot create: " + ec.message());
  return {};
}

std::optional<FleetUnitRecord> FinishedUnit(const FleetOptions& o, const FleetUnit& unit) {
  if (!o.resume) return std::nullopt;
  auto json = ReadJson(UnitFolder(o, unit) / "unit.json");
  // A unit.json of another shape is not one this tool finished: redo the unit.
  if (!json || !IsUnitRecord(*json)) return std::nullopt;
  const RecordingIdentity id = Identify(unit.recording);
  const nlohmann::json& r = *json;
  if (r.value("recording_size", -2LL) != id.size || r.value("recording_mtime_ns", -2LL) != id.mtime_ns)
    return std::nullopt;
  FleetUnitRecord rec;
  rec.name = unit.name;
  rec.recording = unit.recording;
  rec.status = r.value("status", "failed");
  rec.exit_code = r.value("exit_code", 3);
  rec.reason = r.value("reason", "");
  rec.seconds = r.value("seconds", 0.0);
  rec.resumed = true;
  rec.json = r;
  return rec;
}

FleetUnitRecord RunFleetUnit(const FleetOptions& o, const FleetUnit& unit) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path folder = UnitFolder(o, unit);
  const RecordingIdentity id = Identify(unit.recording);
  FleetUnitRecord rec;
  rec.name = unit.name;
  rec.recording = unit.recording;
  PipelineOptions p = o.unit;
  p.recording = unit.recording;
  p.outdir = folder.string();
  p.jobs = 1;  // one thread per unit: the same results on threads or ranks
  p.progress = {};
  Status status = [&]() -> Status {
    OutputFolderOptions folder_options;
    folder_options.force = true;  // a unit not finished (or started over) is redone
    folder_options.names = PipelineOutputNames();
    folder_options.inputs.push_back(unit.recording);
    auto output = OutputFolder::Open(folder, folder_options);
    if (!output) return std::unexpected(output.error());
    auto summary = RunPipeline(p, *output);
    if (!summary) return std::unexpected(summary.error());
    return PipelineStatus(*summary, unit.recording, false);
  }();
  rec.exit_code = status ? 0 : static_cast<int>(status.error().code);
  if (!status) rec.reason = status.error().message;
  nlohmann::json channels = nlohmann::json::array();
  // Exit 4 and 6 are characterised units (their files are written); 2 and 3 are not.
  const bool characterised = rec.exit_code == 0 || rec.exit_code == 4 || rec.exit_code == 6;
  if (characterised) {
    auto c = UnitChannels(folder);
    if (c) {
      channels = std::move(*c);
    } else {
      rec.exit_code = static_cast<int>(ErrorCode::kInput);
      rec.reason = c.error().message;
    }
  }
  rec.status = rec.exit_code == 0 || rec.exit_code == 4 || rec.exit_code == 6 ? "done" : "failed";
  rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  rec.json = {{"unit", rec.name},          {"recording", rec.recording},
              {"recording_size", id.size}, {"recording_mtime_ns", id.mtime_ns},
              {"status", rec.status},      {"exit_code", rec.exit_code},
              {"reason", rec.reason},      {"seconds", rec.seconds},
              {"channels", channels}};
  std::error_code ec;
  fs::create_directories(folder, ec);
  // A unit.json that cannot be written leaves the unit unfinished: a resumed job redoes it.
  (void)WriteFileAtomically(folder / "unit.json", rec.json.dump(1) + "\n");
  return rec;
}

std::vector<FleetUnitRecord> RunFleetUnits(const FleetOptions& o, const std::vector<FleetUnit>& units,
                                           const FleetQueue& queue) {
  std::vector<FleetUnitRecord> out;
  std::mutex mutex;
  // No more workers than units: an idle thread costs a stack and nothing else.
  const int jobs = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(o.jobs > 0 ? o.jobs : DefaultJobs()),
                                                          std::max<std::size_t>(1, units.size())));
  std::atomic<int> finished{0};
  ParallelFor(static_cast<std::size_t>(std::max(1, jobs)), jobs, [&](std::size_t) {
    while (true) {
      std::optional<std::size_t> next;
      {
        std::lock_guard lock(mutex);  // the MPI queue is called from one thread at a time
        next = queue();
      }
      if (!next || *next >= units.size()) return;
      const FleetUnit& unit = units[*next];
      std::optional<FleetUnitRecord> rec = FinishedUnit(o, unit);
      if (!rec) rec = RunFleetUnit(o, unit);
      std::lock_guard lock(mutex);
      ++finished;
      Note(o.progress, fmt::format("fleet: {} {} ({}{:.1f} s)", EscapeControl(unit.name),
                                   rec->status == "done" ? "done" : "FAILED: " + EscapeControl(rec->reason),
                                   rec->resumed ? "resumed, " : "", rec->seconds));
      out.push_back(std::move(*rec));
    }
  });
  return out;
}

}  // namespace sn
