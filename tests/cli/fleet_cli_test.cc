// `sensornoise fleet` end to end on a simulated fleet (`simulate --fleet`):
// per-unit results, resume after a kill, a bad recording failing only its unit,
// the summary files, spec verdicts against each unit's truth, and (built with
// -DSN_MPI=ON) the same per-unit results from `mpirun -n 2`.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"

namespace sn {
namespace {

namespace fs = std::filesystem;
constexpr int kUnits = 20;
// The gyro ARW limit [deg/sqrt(h)]: the preset's x axis is 1.5e-4 rad/s/sqrt(Hz)
// = 0.516 deg/sqrt(h), y 0.567, z 0.619; with a spread of 0.3 units fall on both sides.
constexpr double kArwLimit = 0.56;

class Fleet : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::temp_directory_path() / ("sn-fleet-" + std::to_string(::getpid())));
    fs::create_directories(*dir_);
    const auto sim = test::RunSensornoise("simulate --preset mems --duration 500 --fleet " + std::to_string(kUnits) +
                                          " --spread 0.3 --seed 11 --quiet -o " + (*dir_ / "units").string());
    ASSERT_EQ(sim.exit_code, 0) << sim.err;
    std::ofstream(*dir_ / "spec.yaml") << "confidence: 0.95\ngyro:\n  arw: {max: " << kArwLimit
                                       << ", unit: deg/sqrt(h)}\n  bias_instability: {max: 20, unit: deg/h}\n"
                                       << "accel:\n  noise_density: {max: 150, unit: ug/sqrt(Hz)}\n";
    reference_ = new test::CommandResult(test::RunSensornoise("fleet " + (*dir_ / "units").string() + " --spec " +
                                                              (*dir_ / "spec.yaml").string() + " --jobs 2 --quiet -o " +
                                                              (*dir_ / "ref").string()));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete reference_;
  }
  static nlohmann::json Json(const fs::path& p) { return nlohmann::json::parse(test::Slurp(p)); }
  /// A unit's results without what depends on where and how fast it ran (the
  /// exports and the provenance name the output folder; timings).
  static std::string Comparable(const fs::path& unit) {
    nlohmann::json r = Json(unit / "results.json");
    for (nlohmann::json& c : r["channels"]) c.erase("timings_s");
    const std::string params = test::Slurp(unit / "params.yaml");
    return r["channels"].dump() + r["spec"].dump() + params.substr(params.find("\nchannels:"));
  }
  static fs::path* dir_;
  static test::CommandResult* reference_;
};
fs::path* Fleet::dir_ = nullptr;
test::CommandResult* Fleet::reference_ = nullptr;

TEST_F(Fleet, WritesEveryUnitAndTheSummary) {
  // Some unit fails the ARW limit, so the job exits 6 (docs/commands.md).
  EXPECT_EQ(reference_->exit_code, 6) << reference_->err;
  const fs::path out = *dir_ / "ref";
  for (const char* name : {"fleet.json", "fleet.csv", "fleet_report.html", "fleet_report.md"})
    EXPECT_TRUE(fs::exists(out / name)) << name;
  EXPECT_TRUE(fs::exists(out / "fleet_figures" / "gyro_N.svg"));
  const nlohmann::json fleet = Json(out / "fleet.json");
  EXPECT_EQ(fleet["counts"]["units"], kUnits);
  EXPECT_EQ(fleet["counts"]["done"], kUnits);
  EXPECT_EQ(fleet["units"].size(), static_cast<std::size_t>(kUnits));
  // Distributions per channel with the median inside [min, max].
  for (const char* channel : {"gyro/x", "gyro/y", "gyro/z", "accel/x", "accel/y", "accel/z"}) {
    const nlohmann::json& n = fleet["distributions"][channel]["N"];
    ASSERT_TRUE(n.is_object()) << channel;
    EXPECT_EQ(n["units"], kUnits);
    EXPECT_LE(n["min"].get<double>(), n["median"].get<double>());
    EXPECT_LE(n["median"].get<double>(), n["max"].get<double>());
    // The units' own bound on N: white noise alone gives 1/sqrt(2 n) relative
    // (n = 5e4 samples: 0.32 %); the other terms only raise it.
    const double white_only = 1.0 / std::sqrt(2.0 * 500.0 * 100.0);
    ASSERT_TRUE(n.contains("median_relative_crb")) << channel;
    EXPECT_GE(n["median_relative_crb"].get<double>(), 0.95 * white_only) << channel;
    EXPECT_LE(n["median_relative_crb"].get<double>(), 3.0 * white_only) << channel;
    EXPECT_GT(n["relative_spread"].get<double>(), 0.0) << channel;
  }
  for (const nlohmann::json& unit : fleet["units"])
    for (const nlohmann::json& c : unit["channels"]) EXPECT_TRUE(c["figures"]["N"].contains("relative_crb"));
  // The CSV: a header and one row per unit and channel.
  std::istringstream csv(test::Slurp(out / "fleet.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 1 + kUnits * 6);
  EXPECT_NE(test::Slurp(out / "fleet_report.html").find("<svg"), std::string::npos);
}

TEST_F(Fleet, SpecVerdictsMatchEachUnitsTruth) {
  // Each unit's true white density is in fleet_truth.json. A unit whose truth is
  // above the limit by more than 3 interval half-widths must fail, one below by
  // as much must pass (at 95 %, a calibrated interval misses either way with
  // probability Phi(-3.92) = 4e-5 per check); and no verdict may contradict a
  // truth beyond one half-width.
  const nlohmann::json truth = Json(*dir_ / "units" / "fleet_truth.json");
  int fails = 0, passes = 0;
  for (const nlohmann::json& u : truth["units"]) {
    const std::string name = fs::path(u["file"].get<std::string>()).stem().string();
    const nlohmann::json unit = Json(*dir_ / "ref" / "units" / name / "unit.json");
    for (const nlohmann::json& c : unit["channels"]) {
      const std::string channel = c["name"];
      if (channel.rfind("gyro/", 0) != 0) continue;
      const double n = u["model"]["channels"][channel]["white"]["density"];
      const double arw = n * 180.0 / std::numbers::pi * 60.0;
      const nlohmann::json* check = nullptr;
      for (const nlohmann::json& k : c["spec"])
        if (k["figure"] == "arw") check = &k;
      ASSERT_NE(check, nullptr) << name << " " << channel;
      const double half = 0.5 * ((*check)["high"].get<double>() - (*check)["low"].get<double>());
      ASSERT_GT(half, 0.0);
      const std::string verdict = (*check)["verdict"];
      if (arw > kArwLimit + 3.0 * half) {
        EXPECT_EQ(verdict, "fail") << name << " " << channel << " truth " << arw;
        ++fails;
      }
      if (arw < kArwLimit - 3.0 * half) {
        EXPECT_EQ(verdict, "pass") << name << " " << channel << " truth " << arw;
        ++passes;
      }
      if (arw > kArwLimit + half) {
        EXPECT_NE(verdict, "pass") << name << " " << channel;
      }
      if (arw < kArwLimit - half) {
        EXPECT_NE(verdict, "fail") << name << " " << channel;
      }
    }
  }
  // The test can fail: both sides are populated.
  EXPECT_GE(fails, 5);
  EXPECT_GE(passes, 5);
}

TEST_F(Fleet, ResumesAKilledJobWithoutRedoingFinishedUnits) {
  const fs::path out = *dir_ / "killed";
  const std::string args = "fleet " + (*dir_ / "units").string() + " --spec " + (*dir_ / "spec.yaml").string() +
                           " --jobs 2 --quiet -o " + out.string();
  // SIGKILL part-way, as soon as the first unit is finished (however loaded
  // the machine): no handler runs, the units finished so far stay.
  const std::string cmd = std::string(SN_EXECUTABLE) + " " + args + " >/dev/null 2>&1 & pid=$!; " +
                          "for i in $(seq 6000); do ls " + out.string() + "/units/*/unit.json >/dev/null 2>&1 && " +
                          "break; sleep 0.1; done; kill -KILL $pid; wait $pid";
  ASSERT_NE(std::system(cmd.c_str()), -1);
  std::map<std::string, fs::file_time_type> finished;
  for (const auto& e : fs::directory_iterator(out / "units"))
    if (fs::exists(e.path() / "unit.json")) finished[e.path().filename()] = fs::last_write_time(e.path() / "unit.json");
  ASSERT_GT(finished.size(), 0u) << "no unit finished in 600 s";
  ASSERT_LT(finished.size(), static_cast<std::size_t>(kUnits)) << "the job finished before it was killed";
  // Without --resume the folder is refused; with it the job completes.
  const auto refused = test::RunSensornoise(args);
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_NE(refused.err.find("--resume"), std::string::npos) << refused.err;
  const auto resumed = test::RunSensornoise(args + " --resume");
  EXPECT_EQ(resumed.exit_code, 6) << resumed.err;
  for (const auto& [name, time] : finished)
    EXPECT_EQ(fs::last_write_time(out / "units" / name / "unit.json"), time) << name << " was redone";
  // Every unit's results are those of the uninterrupted job.
  for (int u = 1; u <= kUnits; ++u) {
    char name[32];
    std::snprintf(name, sizeof name, "unit-%03d", u);
    EXPECT_EQ(Comparable(out / "units" / name), Comparable(*dir_ / "ref" / "units" / name)) << name;
  }
}

TEST_F(Fleet, ABadRecordingFailsItsUnitNotTheJob) {
  const fs::path in = *dir_ / "mixed";
  fs::create_directories(in);
  fs::copy_file(*dir_ / "units" / "unit-001.h5", in / "good.h5");
  std::ofstream(in / "broken.h5") << "not a recording";
  std::ofstream(*dir_ / "list.txt") << "# two units\nmixed/good.h5\n\nmixed/broken.h5\n";
  const auto r =
      test::RunSensornoise("fleet " + (*dir_ / "list.txt").string() + " --quiet -o " + (*dir_ / "mixed-out").string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const nlohmann::json fleet = Json(*dir_ / "mixed-out" / "fleet.json");
  EXPECT_EQ(fleet["counts"]["done"], 1);
  EXPECT_EQ(fleet["counts"]["failed"], 1);
  for (const nlohmann::json& u : fleet["units"])
    if (u["unit"] == "broken") {
      EXPECT_NE(u["reason"].get<std::string>().find("HDF5"), std::string::npos) << u.dump();
    }
  // Inputs that are no fleet are refused before any work.
  EXPECT_EQ(
      test::RunSensornoise("fleet " + (*dir_ / "nothing-*.h5").string() + " -o " + (*dir_ / "x").string()).exit_code,
      3);
  EXPECT_EQ(test::RunSensornoise("fleet " + in.string() + " --resume --force -o " + (*dir_ / "x").string()).exit_code,
            2);
}

// The fields of one CSV record (RFC 4180: quoted fields, "" inside them).
std::vector<std::string> CsvFields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// A failed unit's row has the header's 18 fields like every other; a unit
// name that starts like a spreadsheet formula is written as text, and a pipe
// in it does not break the report's table.
TEST_F(Fleet, EveryCsvRowHasTheHeadersFieldsAndNoCellIsAFormula) {
  const fs::path in = *dir_ / "named";
  fs::create_directories(in);
  fs::copy_file(*dir_ / "units" / "unit-002.h5", in / "=HYPERLINK(1)|a.h5");
  std::ofstream(in / "-broken.h5") << "not a recording";
  const fs::path out = *dir_ / "named-out";
  const auto r = test::RunSensornoise("fleet " + in.string() + " --quiet -o " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  std::istringstream csv(test::Slurp(out / "fleet.csv"));
  std::string line;
  std::getline(csv, line);
  const std::size_t columns = CsvFields(line).size();
  EXPECT_EQ(columns, 18u) << line;
  int rows = 0;
  bool failed_row = false;
  while (std::getline(csv, line)) {
    const std::vector<std::string> fields = CsvFields(line);
    EXPECT_EQ(fields.size(), columns) << line;
    for (const std::string& f : fields)
      EXPECT_TRUE(f.empty() || std::string("=+@").find(f.front()) == std::string::npos ||
                  (f.front() == '-' && f.size() > 1 && std::isdigit(static_cast<unsigned char>(f[1]))))
          << "'" << f << "' in " << line;
    if (fields[0] == "'-broken") failed_row = true;
    ++rows;
  }
  EXPECT_GT(rows, 1);
  EXPECT_TRUE(failed_row);
  const std::string md = test::Slurp(out / "fleet_report.md");
  EXPECT_NE(md.find("=HYPERLINK(1)\\|a"), std::string::npos) << md;
}

// What once ended as exit 1 "internal error": a symbolic-link loop in the
// units folder (exit 3 naming it), a unit.json of other types on --resume (the
// unit is redone), and more --jobs than the system gives threads.
TEST_F(Fleet, AFolderLoopAForeignUnitRecordAndHugeJobsAreNoInternalError) {
  const fs::path in = *dir_ / "odd";
  fs::create_directories(in);
  fs::copy_file(*dir_ / "units" / "unit-003.h5", in / "u.h5");
  fs::create_symlink("loop.h5", in / "loop.h5");
  const fs::path out = *dir_ / "odd-out";
  auto r = test::RunSensornoise("fleet " + in.string() + " --quiet -o " + out.string());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("loop.h5"), std::string::npos) << r.err;
  fs::remove(in / "loop.h5");
  r = test::RunSensornoise("fleet " + in.string() + " --quiet --jobs 100000 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path unit_json = out / "units" / "u" / "unit.json";
  nlohmann::json j = Json(unit_json);
  j["status"] = 5;
  j["channels"] = {{{"name", 3}}};
  std::ofstream(unit_json) << j.dump();
  r = test::RunSensornoise("fleet " + in.string() + " --quiet --resume -o " + out.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(Json(unit_json)["status"], "done");
}

TEST_F(Fleet, MpiRanksGiveTheSameUnitResults) {
#ifndef SN_MPIEXEC
  GTEST_SKIP() << "built without -DSN_MPI=ON: no MPI fleet runner to test";
#else
  const fs::path out = *dir_ / "mpi";
  // -q: Open MPI's launcher adds a notice of its own for any non-zero exit
  // (docs/fleet.md, "On MPI ranks"); with it the failure is our one line.
  const std::string cmd = std::string(SN_MPIEXEC) + " -q --allow-run-as-root --oversubscribe -n 2 " + SN_EXECUTABLE +
                          " fleet " + (*dir_ / "units").string() + " --spec " + (*dir_ / "spec.yaml").string() +
                          " --jobs 1 --quiet -o " + out.string() + " >" + (*dir_ / "mpi.out").string() + " 2>" +
                          (*dir_ / "mpi.err").string() + " </dev/null";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 6) << test::Slurp(*dir_ / "mpi.err");
  for (int u = 1; u <= kUnits; ++u) {
    char name[32];
    std::snprintf(name, sizeof name, "unit-%03d", u);
    EXPECT_EQ(Comparable(out / "units" / name), Comparable(*dir_ / "ref" / "units" / name)) << name;
  }
  const nlohmann::json a = Json(out / "fleet.json"), b = Json(*dir_ / "ref" / "fleet.json");
  EXPECT_EQ(a["distributions"], b["distributions"]);
  EXPECT_EQ(a["counts"], b["counts"]);
  // One summary line from rank 0 only, and one error line.
  EXPECT_EQ(test::Slurp(*dir_ / "mpi.out").find("fleet:"), test::Slurp(*dir_ / "mpi.out").rfind("fleet:"));
  const std::string err = test::Slurp(*dir_ / "mpi.err");
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(err.rfind("sensornoise fleet: ", 0), 0u) << err;
#endif
}

}  // namespace
}  // namespace sn
