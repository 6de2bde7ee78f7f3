// The spec screening (workbench/spec_screening.h): the file's checks, the
// unit conversions against the definitions (1 deg = pi/180 rad, 1 h = 3600 s,
// 1 ug = 9.80665e-6 m/s^2), and the verdict rule on constructed intervals.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "tests/support/run_command.h"
#include "workbench/spec_screening.h"

namespace sn {
namespace {

SpecFile Parse(const std::string& text) {
  auto spec = ParseSpecYaml(text, "spec.yaml");
  EXPECT_TRUE(spec) << (spec ? "" : spec.error().message);
  return spec ? *spec : SpecFile{};
}

std::string ParseError(const std::string& text) {
  auto spec = ParseSpecYaml(text, "spec.yaml");
  EXPECT_FALSE(spec);
  return spec ? "" : spec.error().message;
}

TEST(SpecFile, ConvertsEveryConventionalUnitToSi) {
  const SpecFile spec = Parse(
      "confidence: 0.9\n"
      "gyro:\n  arw: {max: 0.3, unit: deg/sqrt(h)}\n  bias_instability: {max: 10, unit: deg/h}\n"
      "  rrw: {max: 2, unit: deg/h/sqrt(h)}\n"
      "accel:\n  noise_density: {max: 100, unit: ug/sqrt(Hz)}\n  bias_instability: {max: 50, unit: µg}\n");
  ASSERT_EQ(spec.limits.size(), 5u);
  EXPECT_DOUBLE_EQ(spec.confidence, 0.9);
  const double deg = std::numbers::pi / 180.0;
  EXPECT_NEAR(spec.limits[0].value * spec.limits[0].to_si, 0.3 * deg / 60.0, 1e-18);  // deg/sqrt(h) -> rad/sqrt(s)
  EXPECT_NEAR(spec.limits[1].value * spec.limits[1].to_si, 10.0 * deg / 3600.0, 1e-18);
  EXPECT_NEAR(spec.limits[2].value * spec.limits[2].to_si, 2.0 * deg / (3600.0 * 60.0), 1e-20);
  EXPECT_NEAR(spec.limits[3].value * spec.limits[3].to_si, 100.0 * 9.80665e-6, 1e-15);
  EXPECT_NEAR(spec.limits[4].value * spec.limits[4].to_si, 50.0 * 9.80665e-6, 1e-15);
  EXPECT_EQ(spec.limits[4].quantity, Quantity::kAcceleration);
}

TEST(SpecFile, RefusesWhatItCannotMean) {
  EXPECT_NE(ParseError("gyro:\n  arw: {max: 0.3, unit: deg/h}\n").find("is not one of white"), std::string::npos);
  EXPECT_NE(ParseError("gyro:\n  arw: {max: -1, unit: deg/sqrt(h)}\n").find("positive"), std::string::npos);
  EXPECT_NE(ParseError("gyro:\n  arw: {max: .nan, unit: deg/sqrt(h)}\n").find("positive"), std::string::npos);
  EXPECT_NE(ParseError("gyro:\n  awr: {max: 1, unit: deg/sqrt(h)}\n").find("unknown figure"), std::string::npos);
  EXPECT_NE(ParseError("gyro:\n  arw: {max: 1}\n").find("needs both"), std::string::npos);
  EXPECT_NE(ParseError("gyro:\n  arw: {max: 1, unit: deg/sqrt(h), typo: 1}\n").find("unknown key"), std::string::npos);
  EXPECT_NE(ParseError("gyro:\n  arw: {max: 1, unit: deg/sqrt(h)}\ngyro:\n  rrw: {max: 1, unit: deg/h/sqrt(h)}\n")
                .find("duplicate"),
            std::string::npos);
  EXPECT_NE(ParseError("gyro:\n  arw: {max: 1, unit: deg/sqrt(h)}\n  white: {max: 1, unit: deg/sqrt(h)}\n")
                .find("a second limit"),
            std::string::npos);
  EXPECT_NE(ParseError("confidence: 1.5\ngyro:\n  arw: {max: 1, unit: deg/sqrt(h)}\n").find("(0, 1)"),
            std::string::npos);
  EXPECT_NE(ParseError("[1, 2]").find("expected a mapping"), std::string::npos);
  EXPECT_NE(ParseError("gyro: {arw: {max: 1, unit: deg/sqrt(h)}").find("YAML"), std::string::npos);
}

/// A gyro channel in rad/s at 100 Hz with a white term of 1e-4 +- se.
SpecChannelInput Gyro(double white, double stderr_) {
  SpecChannelInput c;
  c.name = "gyro/x";
  c.units = "rad/s";
  c.tau0_s = 0.01;
  c.model.white = Parameter{white, stderr_};
  return c;
}

double ArwOf(double n) { return n * 180.0 / std::numbers::pi * 60.0; }  // rad/sqrt(s) -> deg/sqrt(h)

TEST(SpecScreening, PassFailAndInconclusiveFollowTheInterval) {
  const double n = 1e-4, se = 1e-6;
  const double z = 1.959963984540054;  // Phi^-1(0.975)
  auto verdict = [&](double limit_deg) {
    const SpecFile spec = Parse("gyro:\n  arw: {max: " + std::to_string(limit_deg) + ", unit: deg/sqrt(h)}\n");
    auto checks = CheckAgainstSpec(spec, Gyro(n, se));
    EXPECT_TRUE(checks);
    EXPECT_EQ(checks->size(), 1u);
    return (*checks)[0];
  };
  const double value = ArwOf(n), half = ArwOf(z * se);
  const SpecCheck above = verdict(value + 1.01 * half);
  EXPECT_EQ(above.verdict, SpecVerdict::kPass);
  EXPECT_NEAR(*above.value, value, 1e-12);
  EXPECT_NEAR(above.high - above.low, 2.0 * half, 1e-9);
  EXPECT_EQ(verdict(value - 1.01 * half).verdict, SpecVerdict::kFail);
  EXPECT_EQ(verdict(value + 0.5 * half).verdict, SpecVerdict::kInconclusive);
  EXPECT_EQ(verdict(value - 0.5 * half).verdict, SpecVerdict::kInconclusive);
}

TEST(SpecScreening, AnAbsentTermIsBoundedByTheCurveAndNeverFails) {
  // A white-noise-only Allan curve: ADEV = N / sqrt(tau) with a known EDF. A
  // random-walk limit far above sqrt(3/tau) ADEV passes; one far below cannot
  // fail (the term is not in the model) and is inconclusive.
  AllanCurve curve;
  const double n = 1e-4;
  for (double tau : {0.01, 0.1, 1.0, 10.0, 100.0}) {
    curve.tau_s.push_back(tau);
    curve.deviation.push_back(n / std::sqrt(tau));
    curve.edf.push_back(50.0);
  }
  SpecChannelInput c = Gyro(n, 1e-6);
  c.allan = &curve;
  const double bound_k = std::sqrt(3.0 / 100.0) * n / std::sqrt(100.0);  // tightest point, before the chi-square margin
  const double per_deg = 180.0 / std::numbers::pi * 3600.0 * 60.0;
  auto check = [&](double limit) {
    const SpecFile spec = Parse("gyro:\n  rrw: {max: " + std::to_string(limit) + ", unit: deg/h/sqrt(h)}\n");
    auto checks = CheckAgainstSpec(spec, c);
    EXPECT_TRUE(checks);
    return (*checks)[0];
  };
  const SpecCheck loose = check(10.0 * bound_k * per_deg);
  EXPECT_EQ(loose.verdict, SpecVerdict::kPass);
  EXPECT_FALSE(loose.value);
  EXPECT_GT(loose.high, bound_k * per_deg);        // the chi-square upper limit is above the point
  EXPECT_LT(loose.high, 1.5 * bound_k * per_deg);  // EDF 50 at 95 %: a factor ~1.2 in deviation
  EXPECT_EQ(check(0.1 * bound_k * per_deg).verdict, SpecVerdict::kInconclusive);
}

TEST(SpecScreening, RefusesALimitTheChannelCannotMeasure) {
  const SpecFile spec = Parse("gyro:\n  bias_instability: {max: 10, unit: ug}\n");
  auto checks = CheckAgainstSpec(spec, Gyro(1e-4, 1e-6));
  ASSERT_FALSE(checks);
  EXPECT_NE(checks.error().message.find("do not measure"), std::string::npos);
  // Other signals are not checked: an accel limit on a gyro channel is no check.
  const SpecFile accel = Parse("accel:\n  bias_instability: {max: 10, unit: ug}\n");
  auto none = CheckAgainstSpec(accel, Gyro(1e-4, 1e-6));
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->empty());
  EXPECT_EQ(SpecSignalsMissing(accel, {"gyro"}), std::vector<std::string>{"accel"});
}

TEST(SpecScreening, ChannelUnitsOtherThanSiAreConverted) {
  // The same white level in deg/s gives the same verdict and value.
  const SpecFile spec = Parse("gyro:\n  arw: {max: 1, unit: deg/sqrt(h)}\n");
  SpecChannelInput rad = Gyro(1e-4, 1e-6);
  SpecChannelInput deg = Gyro(1e-4 * 180.0 / std::numbers::pi, 1e-6 * 180.0 / std::numbers::pi);
  deg.units = "deg/s";
  auto a = CheckAgainstSpec(spec, rad);
  auto b = CheckAgainstSpec(spec, deg);
  ASSERT_TRUE(a && b);
  EXPECT_NEAR(*(*a)[0].value, *(*b)[0].value, 1e-12);
  EXPECT_NEAR(*(*a)[0].value, ArwOf(1e-4), 1e-12);
}

TEST(RunSpec, ExitsSixOnAFailZeroOnAPassAndThreeOnAUnitThatCannotApply) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("sn-run-spec-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string rec = (dir / "rec.h5").string();
  // table1: N = 0.01 rad/s/sqrt(Hz) = 34.4 deg/sqrt(h) on every axis.
  ASSERT_EQ(test::RunSensornoise("simulate --preset table1 --duration 200 --seed 2 --quiet -o " + rec).exit_code, 0);
  auto run = [&](const std::string& name, const std::string& spec) {
    std::ofstream(dir / (name + ".yaml")) << spec;
    return test::RunSensornoise("run " + rec + " --quiet --model white+gm --spec " + (dir / (name + ".yaml")).string() +
                                " -o " + (dir / name).string());
  };
  const auto loose = run("loose", "gyro:\n  arw: {max: 40, unit: deg/sqrt(h)}\n");
  EXPECT_EQ(loose.exit_code, 0) << loose.err;
  EXPECT_NE(loose.out.find("spec arw pass"), std::string::npos) << loose.out;
  const auto tight = run("tight", "gyro:\n  arw: {max: 30, unit: deg/sqrt(h)}\n");
  EXPECT_EQ(tight.exit_code, 6) << tight.err;
  EXPECT_NE(tight.err.find("outside the spec: gyro/x arw"), std::string::npos) << tight.err;
  EXPECT_TRUE(fs::exists(dir / "tight" / "results.json"));  // the files are written before the exit 6
  const auto wrong = run("wrong", "gyro:\n  bias_instability: {max: 30, unit: ug}\n");
  EXPECT_EQ(wrong.exit_code, 3) << wrong.err;
  EXPECT_NE(wrong.err.find("do not measure"), std::string::npos) << wrong.err;
  EXPECT_FALSE(fs::exists(dir / "wrong" / "results.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace sn
