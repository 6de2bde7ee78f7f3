// `export` through the command line: the flags the consumers need
// (--accel-from, --strict, --rotors-fork, --link-name, the per-consumer filter
// rate named in the file), a model that failed its check named in every file,
// one-line errors, and nothing written on refusal.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/h5_fixture.h"
#include "tests/support/run_command.h"

namespace sn {
namespace {

using test::RunSensornoise;
using test::Slurp;

class Export : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir(std::string("export-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    // Hand-written models: a gyro-only file and an accelerometer-only file (SI units).
    Write("gyro.yaml",
          "recording: {sample_rate_hz: 200}\nchannels:\n"
          "  gyro/x: {units: rad/s, white: {density: 1.0e-3}, random_walk: {density: 1.0e-5}}\n");
    Write("accel.yaml",
          "recording: {sample_rate_hz: 200}\nchannels:\n"
          "  accel/x: {units: m/s^2, white: {density: 2.0e-3}, random_walk: {density: 3.0e-4}}\n");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  std::filesystem::path dir_;
};

TEST_F(Export, AGyroOnlyModelIsRefusedForKalibrUnlessAccelFromCompletesIt) {
  auto r = RunSensornoise("export " + Path("gyro.yaml") + " --format kalibr -o " + Path("imu.yaml"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("--accel-from"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(Path("imu.yaml")));
  r = RunSensornoise("export " + Path("gyro.yaml") + " --format kalibr --accel-from " + Path("accel.yaml") + " -o " +
                     Path("imu.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = Slurp(Path("imu.yaml"));
  EXPECT_NE(text.find("accelerometer_noise_density: 0.002 "), std::string::npos) << text;
  EXPECT_NE(text.find("gyroscope_random_walk: 1.0e-05 "), std::string::npos) << text;
  // --accel-from on a model that has an accelerometer already: a usage error.
  r = RunSensornoise("export " + Path("accel.yaml") + " --format kalibr --accel-from " + Path("accel.yaml"));
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(Export, StrictRefusesAValueOutsideTheDocumentedRange) {
  // K = 1e-5 rad/s^2/sqrt(Hz) at EKF3's 83.3 Hz: 9.1e-5, inside EK3_GBIAS_P_NSE's 1e-5..1e-3;
  // N = 1e-3 -> 0.0091 rad/s inside EK3_GYRO_P_NSE's 1e-4..0.1. No warning:
  auto r = RunSensornoise("export " + Path("gyro.yaml") + " --format ardupilot --strict");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("EKF_TARGET_DT = 0.012 s"), std::string::npos);
  // A random walk 100x larger: 9.1e-3 rad/s^2, above the 1e-3 maximum.
  Write("drifty.yaml",
        "recording: {sample_rate_hz: 200}\nchannels:\n"
        "  gyro/x: {units: rad/s, white: {density: 1.0e-3}, random_walk: {density: 1.0e-3}}\n");
  r = RunSensornoise("export " + Path("drifty.yaml") + " --format ardupilot -o " + Path("ap.param"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("warning: EK3_GBIAS_P_NSE", 0), 0u) << r.err;
  EXPECT_NE(Slurp(Path("ap.param")).find("# WARNING: EK3_GBIAS_P_NSE"), std::string::npos);
  r = RunSensornoise("export " + Path("drifty.yaml") + " --format ardupilot --strict -o " + Path("strict.param"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("--strict"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(Path("strict.param")));
  // An explicit --filter-rate is named as such; 400 Hz: sqrt(400) = 20 -> 1e-3 * 20 = 0.02.
  r = RunSensornoise("export " + Path("gyro.yaml") + " --format px4 --filter-rate 400");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\nEKF2_GYR_NOISE 0.02\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("from --filter-rate"), std::string::npos);
}

TEST_F(Export, AModelThatFailedItsCheckIsNamedInEveryFileAndStrictExits5) {
  // params.yaml's validation block as `run` writes it: a fail is a WARNING
  // line in each format's file (JSON: "warnings") and on stderr; --strict
  // refuses with exit 5 and writes nothing; a pass adds nothing.
  const std::string failed =
      Write("failed.yaml",
            "recording: {sample_rate_hz: 200}\nchannels:\n"
            "  gyro/x: {units: rad/s, white: {density: 1.0e-3}, random_walk: {density: 1.0e-5},\n"
            "           validation: {verdict: fail, reasons: [\"the filter is over-confident\"]}}\n"
            "  accel/x: {units: m/s^2, white: {density: 2.0e-3}, random_walk: {density: 3.0e-4},\n"
            "            validation: {verdict: pass, reasons: []}}\n");
  for (const char* format :
       {"kalibr", "openvins", "vins", "px4", "px4-qgc", "ardupilot", "gtsam", "gazebo", "sdf", "json"}) {
    auto r = RunSensornoise("export " + failed + " --format " + format);
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
    EXPECT_NE(r.out.find("gyro/x (the filter is over-confident): this model FAILS its own check"), std::string::npos)
        << format << "\n"
        << r.out;
    EXPECT_EQ(r.out.find("accel/x (the"), std::string::npos) << format;
    EXPECT_EQ(r.ErrLines(), 1) << format << ": " << r.err;
    EXPECT_EQ(r.err.rfind("warning: gyro/x", 0), 0u) << r.err;
  }
  auto r = RunSensornoise("export " + failed + " --format px4 --strict -o " + Path("strict.params"));
  EXPECT_EQ(r.exit_code, 5) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(Path("strict.params")));
  // A verdict that is neither pass nor fail is an input error naming its place.
  const std::string odd = Write("odd.yaml",
                                "recording: {sample_rate_hz: 200}\nchannels:\n"
                                "  gyro/x: {units: rad/s, white: {density: 1.0e-3}, validation: {verdict: maybe}}\n");
  r = RunSensornoise("export " + odd + " --format px4");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("validation.verdict"), std::string::npos) << r.err;
}

// Value of a JSON number field after `"key": ` at or after `from`; NaN when absent.
double JsonNumber(const std::string& text, const std::string& key, std::size_t from = 0) {
  const std::size_t at = text.find("\"" + key + "\": ", from);
  return at == std::string::npos ? std::nan("") : std::strtod(text.c_str() + at + key.size() + 4, nullptr);
}

TEST_F(Export, EveryFileStatesThePrincipledFactorAndInflateAppliesIt) {
  // White + bias instability with standard errors, and a close alternative:
  // the consumer's white + random walk needs a factor > 1.
  const std::string model =
      Write("bi.yaml",
            "recording: {sample_rate_hz: 100}\nchannels:\n"
            "  gyro/x: {units: rad/s, white: {density: 1.5e-4, density_stderr: 2e-7},\n"
            "           bias_instability: {b: 3e-5, b_stderr: 3e-6},\n"
            "           alternatives: [{spec: white+random_walk, delta_criterion: 1.5, white: {density: 1.5e-4},\n"
            "                           random_walk: {density: 4e-6}}]}\n"
            "  accel/x: {units: m/s^2, white: {density: 1e-3, density_stderr: 1e-6},\n"
            "            random_walk: {density: 3e-5, density_stderr: 3e-6}}\n");
  for (const char* format :
       {"kalibr", "openvins", "vins", "px4", "px4-qgc", "ardupilot", "gtsam", "gazebo", "sdf", "json"}) {
    auto r = RunSensornoise("export " + model + " --format " + format);
    ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
    EXPECT_NE(r.out.find("Inflation: none"), std::string::npos) << format << "\n" << r.out;
    // (XML comments cannot hold "--": the gazebo and sdf files write "- -".)
    EXPECT_NE(r.out.find("inflate none); the principled factor: x"), std::string::npos) << format;
  }
  auto none = RunSensornoise("export " + model + " --format json --axis-policy per_axis");
  auto autoed = RunSensornoise("export " + model + " --format json --axis-policy per_axis --inflate auto");
  auto twice = RunSensornoise("export " + model + " --format json --axis-policy per_axis --inflate 2");
  ASSERT_EQ(none.exit_code, 0) << none.err;
  ASSERT_EQ(autoed.exit_code, 0) << autoed.err;
  ASSERT_EQ(twice.exit_code, 0) << twice.err;
  const double factor = JsonNumber(autoed.out, "inflation_applied");
  EXPECT_GT(factor, 1.0);
  EXPECT_DOUBLE_EQ(JsonNumber(none.out, "inflation_applied"), 1.0);
  EXPECT_NEAR(JsonNumber(none.out, "inflation_principled"), factor, 1e-5 * factor);
  for (const char* key : {"noise_density", "random_walk"}) {
    EXPECT_NEAR(JsonNumber(autoed.out, key), factor * JsonNumber(none.out, key), 1e-5 * JsonNumber(autoed.out, key));
    EXPECT_NEAR(JsonNumber(twice.out, key), 2.0 * JsonNumber(none.out, key), 1e-5 * JsonNumber(twice.out, key));
  }
  EXPECT_NE(autoed.out.find("inflated x"), std::string::npos);
  // A longer horizon asks more of a random walk that stands for a flicker floor.
  auto longer = RunSensornoise("export " + model + " --format json --axis-policy per_axis --horizon 1:3600");
  ASSERT_EQ(longer.exit_code, 0) << longer.err;
  EXPECT_NE(JsonNumber(longer.out, "inflation_principled"), JsonNumber(none.out, "inflation_principled"));
  for (const char* flags : {"--inflate bogus", "--inflate 0", "--inflate -1", "--horizon 600:1", "--horizon 10",
                            "--inflation-confidence 1.5"}) {
    auto r = RunSensornoise("export " + model + " --format px4 " + flags + " -o " + Path("refused.params"));
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << flags << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(Path("refused.params"))) << flags;
  }
}

// Text written outside comments (the topic, the link, the namespace) with a
// control character or invalid UTF-8 once gave files OpenCV misread and PyYAML
// could not read: refused (exit 2), nothing written. An empty namespace is one
// RotorS takes, not the placeholder.
TEST_F(Export, TextTheConsumerWouldMisreadIsRefusedAndAnEmptyNamespaceIsKept) {
  Write("both.yaml",
        "recording: {sample_rate_hz: 200}\nchannels:\n"
        "  gyro/x: {units: rad/s, white: {density: 1.0e-3}, random_walk: {density: 1.0e-5}}\n"
        "  accel/x: {units: m/s^2, white: {density: 2.0e-3}, random_walk: {density: 3.0e-4}}\n");
  // std::system runs /bin/sh: printf's octal escapes make the bytes.
  for (const std::string flags :
       {"--format openvins --rostopic \"$(printf 'imu\\001')\"", "--format kalibr --rostopic \"$(printf 'a\\nb')\"",
        "--format kalibr --rostopic \"$(printf '\\377')\"", "--format gazebo --link-name \"$(printf 'l\\033[2J')\"",
        "--format gazebo --robot-namespace \"$(printf 'n\\177')\""}) {
    auto r = RunSensornoise("export " + Path("both.yaml") + " " + flags + " -o " + Path("refused.txt"));
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(Path("refused.txt"))) << flags;
  }
  auto r = RunSensornoise("export " + Path("both.yaml") + " --format gazebo --robot-namespace ''");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("<robotNamespace></robotNamespace>"), std::string::npos) << r.out;
  r = RunSensornoise("export " + Path("both.yaml") + " --format gazebo");
  EXPECT_NE(r.out.find("<robotNamespace>FILL_IN_robot_namespace</robotNamespace>"), std::string::npos) << r.out;
}

TEST_F(Export, GazeboNamesFollowTheForkAndTheLinkIsFilled) {
  auto r = RunSensornoise("export " + Path("gyro.yaml") +
                          " --format gazebo --rotors-fork px4 --link-name base_imu "
                          "--robot-namespace 'uav<1>'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("<gyroscopeRandomWalk>1.0e-05</gyroscopeRandomWalk>"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("<linkName>base_imu</linkName>"), std::string::npos);
  EXPECT_NE(r.out.find("<robotNamespace>uav&lt;1&gt;</robotNamespace>"), std::string::npos);
  r = RunSensornoise("export " + Path("gyro.yaml") + " --format gazebo --rotors-fork nosuch");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
}

}  // namespace
}  // namespace sn
