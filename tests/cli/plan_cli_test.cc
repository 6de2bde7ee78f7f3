// `sensornoise plan` through the command line: datasheet figures and a
// params.yaml give the same bound for the same model, the answers agree with
// the exact Gaussian figures quoted independently for a MEMS rate random walk
// (crossover at 1000 s: about +/-35 % from 3 h, +/-12 % from 24 h), a length
// from --precision gives that precision back through --duration, and bad
// requests exit 2 with one line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

// N = 0.3 deg/sqrt(h) = 0.005 deg/sqrt(s); the random walk whose Allan line
// crosses the white one at 1000 s: K = sqrt(3) N / 1000 s = 8.660e-6 deg/s/sqrt(s)
// = 1.8706 deg/h/sqrt(h).
// (Quoted: the command runs through the shell.)
const std::string kFigures = "--arw '0.3deg/sqrt(h)' --rrw '1.8706deg/h/sqrt(h)' --rate 100";

nlohmann::json Json(const std::string& args) {
  const auto r = test::RunSensornoise("plan " + args + " --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out, nullptr, false);
}

double RelativeK(const nlohmann::json& plan) {
  for (const auto& p : plan["channels"][0]["parameters"])
    if (p["symbol"] == "K") return p["relative"].get<double>();
  return NAN;
}

TEST(PlanCli, DatasheetFiguresGiveTheKnownRandomWalkPrecision) {
  const nlohmann::json three = Json(kFigures + " --duration 3h");
  const nlohmann::json day = Json(kFigures + " --duration 24h");
  ASSERT_TRUE(three.is_object() && day.is_object());
  EXPECT_NEAR(RelativeK(three), 0.35, 0.035);
  EXPECT_NEAR(RelativeK(day), 0.12, 0.012);
  EXPECT_FALSE(three["channels"][0]["parameters"][1]["determined"].get<bool>());
  EXPECT_EQ(three["channels"][0]["units"], "rad/s");
}

TEST(PlanCli, TheLengthForATargetGivesTheTargetBack) {
  const nlohmann::json need = Json(kFigures + " --precision K=15%");
  ASSERT_TRUE(need.is_object());
  const nlohmann::json& k = need["channels"][0]["parameters"][1];
  ASSERT_EQ(k["symbol"], "K");
  const double length = k["length_s"].get<double>();
  EXPECT_GT(length, 3 * 3600.0);
  EXPECT_LT(length, 24 * 3600.0);
  // N was not asked for: no length for it.
  EXPECT_FALSE(need["channels"][0]["parameters"][0].contains("length_s"));
  const nlohmann::json back = Json(kFigures + " --duration " + std::to_string(length));
  EXPECT_NEAR(RelativeK(back), 0.15, 1e-3);
}

TEST(PlanCli, AParamsFileOfTheSameModelGivesTheSameAnswer) {
  const fs::path file = fs::temp_directory_path() / ("sn-plan-" + std::to_string(::getpid()) + ".yaml");
  // The datasheet figures in rad/s: N = 0.005 deg/sqrt(s), K = 8.660e-6 deg/s/sqrt(s).
  const double rad = M_PI / 180.0;
  std::ofstream(file) << "recording: {sample_rate_hz: 100}\nchannels:\n  gyro/x:\n    units: rad/s\n"
                      << "    white: {density: " << 0.005 * rad << "}\n"
                      << "    random_walk: {density: " << 1.8706 / (3600.0 * 60.0) * rad << "}\n";
  const nlohmann::json from_file = Json(file.string() + " --duration 3h");
  const nlohmann::json from_figures = Json(kFigures + " --duration 3h");
  EXPECT_NEAR(RelativeK(from_file) / RelativeK(from_figures), 1.0, 1e-6);
  EXPECT_EQ(from_file["channels"][0]["name"], "gyro/x");
  fs::remove(file);
}

TEST(PlanCli, BadRequestsAreUsageErrors) {
  for (const std::string& args :
       {std::string("--rate 100"), std::string("--arw 0.3 --rate 100"), std::string("--arw 0.3deg/h --rate 100"),
        std::string("--arw '0.3deg/sqrt(h)'"), kFigures + " --precision X=10%", kFigures + " --precision K=150%",
        kFigures + " --precision K", kFigures + " --duration '3 weeks'", kFigures + " --duration -1h",
        std::string("--arw '0.3deg/sqrt(h)' --rrw '1m/s/h/sqrt(h)' --rate 100")}) {
    const auto r = test::RunSensornoise("plan " + args);
    EXPECT_EQ(r.exit_code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find("sensornoise plan"), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace sn
