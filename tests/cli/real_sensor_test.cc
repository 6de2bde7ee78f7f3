// The whole job on real IMU recordings: the ADIS16405 static recordings of the
// SMAC-Group imudata package (CC BY-NC-SA 4.0, so not in this repository).
// They are found through one setting, the environment variable
// SN_REAL_DATA_DIR (CI points it at its copy of the recordings);
// without them every test here is reported as skipped, with the reason.
//
// What is checked (docs/theory.md, "Real sensors"):
//  * the fitted model lies inside the measured OADEV's 95 % interval or within
//    10 % of it, whichever is wider, at every octave tau with m <= n/4 on every
//    gyro channel; on the accel channels at every tau but the last two (the
//    longest, EDF < 5);
//  * the verdict passes on every channel;
//  * the effective white level (white + front end) agrees with independent
//    figures: the GMWM fit of the same record (SMAC-Group gmwm 3.0.0: 7.20e-4
//    rad/s/sqrt(Hz) on imu1 gyro X) and the OADEV at tau = 1 s computed by an
//    independent numpy implementation (imu1 gyro X/Y/Z: 7.14e-4, 7.51e-4,
//    6.75e-4 rad/s, where white noise dominates: N = sigma(1 s) sqrt(1 s));
//  * results.json reads back through the one codec (workbench/result) and
//    writes the same bytes;
//  * info reports the gyro's LSB, 0.05 deg/s (the ADIS16405 datasheet's
//    resolution), and a few tens of distinct values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "workbench/result/run_result_json.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

// The recording's path, or "" with the reason in `why`.
std::string Recording(const std::string& name, std::string& why) {
  const char* dir = std::getenv("SN_REAL_DATA_DIR");
  if (dir == nullptr || *dir == '\0') {
    why = "real recording " + name +
          " not found: SN_REAL_DATA_DIR is not set (the folder holding the ADIS16405 "
          "recordings, CC BY-NC-SA data, not shipped)";
    return "";
  }
  const fs::path p = fs::path(dir) / name;
  if (fs::exists(p)) return p.string();
  why = "real recording " + p.string() +
        " not found: set SN_REAL_DATA_DIR to the folder holding the ADIS16405 "
        "recordings (CC BY-NC-SA data, not shipped)";
  return "";
}

nlohmann::json RunOn(const std::string& recording) {
  const fs::path out =
      fs::temp_directory_path() / ("sn-real-" + fs::path(recording).stem().string() + "-" + std::to_string(::getpid()));
  const auto r = test::RunSensornoise("run " + recording + " -o " + out.string() + " --force --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const std::string text = test::Slurp(out / "results.json");
  // The one codec reads what the run wrote into a RunResult that writes the same bytes.
  auto record = ParseRunResult(text, "results.json");
  EXPECT_TRUE(record.has_value()) << record.error().message;
  if (record) {
    EXPECT_TRUE(RunResultText(*record) == text) << "results.json does not read back byte for byte";
  }
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  fs::remove_all(out);
  return j;
}

class RealSensor : public ::testing::TestWithParam<const char*> {};

TEST_P(RealSensor, TheModelFollowsTheCurveAndTheVerdictPasses) {
  std::string why;
  const std::string rec = Recording(GetParam(), why);
  if (rec.empty()) GTEST_SKIP() << why;
  const nlohmann::json j = RunOn(rec);
  ASSERT_TRUE(j.is_object() && j.contains("channels"));
  ASSERT_EQ(j["channels"].size(), 6u);
  for (const auto& c : j["channels"]) {
    const std::string name = c["name"];
    SCOPED_TRACE(name);
    const auto& q = c["fit"]["quality"];
    const auto& inside = q["inside"];
    ASSERT_EQ(c["fit"]["model_adev"].size(), c["allan"]["tau_s"].size());
    std::size_t judged = 0;
    for (const auto& v : inside) judged += v.is_boolean() ? 1 : 0;
    const bool gyro = name.rfind("gyro/", 0) == 0;
    std::size_t k = 0;
    for (const auto& v : inside) {
      if (!v.is_boolean()) continue;
      ++k;
      const bool among_last_two = k + 2 > judged;
      if (gyro || !among_last_two) {
        EXPECT_TRUE(v.get<bool>()) << "tau = " << c["allan"]["tau_s"][k - 1] << " s: measured/model "
                                   << q["ratio"][k - 1];
      }
    }
    EXPECT_EQ(c["validation"]["verdict"], "pass") << c["validation"]["reasons"].dump(1);
  }
}

INSTANTIATE_TEST_SUITE_P(Adis16405, RealSensor, ::testing::Values("adis16405_imu1.h5", "adis16405_imu2.h5"));

TEST(RealSensorFigures, EffectiveWhiteLevelAgreesWithIndependentFigures) {
  std::string why;
  const std::string rec = Recording("adis16405_imu1.h5", why);
  if (rec.empty()) GTEST_SKIP() << why;
  const fs::path out = fs::temp_directory_path() / ("sn-real-n-" + std::to_string(::getpid()));
  const auto r = test::RunSensornoise("run " + rec + " --dataset /gyro -o " + out.string() + " --force --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The run's summary line prints N_eff ("gyro/X: N 0.000717 rad/s/sqrt(Hz), ...").
  auto n_of = [&](const std::string& axis) {
    const std::size_t at = r.out.find("gyro/" + axis + ": N ");
    EXPECT_NE(at, std::string::npos) << r.out;
    return at == std::string::npos ? 0.0 : std::strtod(r.out.c_str() + at + 9, nullptr);
  };
  fs::remove_all(out);
  EXPECT_NEAR(n_of("X") / 7.20e-4, 1.0, 0.03);  // GMWM's WN + fast AR1 long-run level
  // The OADEV at 1 s holds ~1 % of bias power and has EDF ~ 1e4: 3 % covers both.
  EXPECT_NEAR(n_of("X") / 7.14e-4, 1.0, 0.03);
  EXPECT_NEAR(n_of("Y") / 7.51e-4, 1.0, 0.03);
  EXPECT_NEAR(n_of("Z") / 6.75e-4, 1.0, 0.03);
}

TEST(RealSensorFigures, InfoReportsTheResolutionAndTheOutliers) {
  std::string why;
  const std::string rec = Recording("adis16405_imu1.h5", why);
  if (rec.empty()) GTEST_SKIP() << why;
  const auto r = test::RunSensornoise("info " + rec + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& gyro = j["signals"][0];
  ASSERT_EQ(gyro["path"], "/gyro");
  const double lsb = 0.05 * 3.14159265358979323846 / 180.0;
  for (const auto& res : gyro["resolution"]) {
    EXPECT_TRUE(res["quantized"].get<bool>());
    EXPECT_NEAR(res["lsb"].get<double>() / lsb, 1.0, 1e-6);
    EXPECT_GE(res["distinct_values"].get<long long>(), 20);
    EXPECT_LE(res["distinct_values"].get<long long>(), 200);
  }
  for (const auto& o : gyro["outliers"]) {
    EXPECT_TRUE(o.contains("count") && o.contains("fraction") && o.contains("largest_sigma") &&
                o.contains("first_positions"));
    EXPECT_FALSE(o["far_above_gaussian"].get<bool>());  // a clean static recording
  }
}

}  // namespace
}  // namespace sn
