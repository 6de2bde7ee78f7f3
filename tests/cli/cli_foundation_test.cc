// The foundation commands (simulate, info, import) and their bad-input cases, run against the built executable.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lib/recording.h"
#include "tests/support/h5_fixture.h"
#include "tests/support/run_command.h"

namespace sn {
namespace {

using test::RunSensornoise;

class Cli : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::ScratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // One clear line on stderr that names the file, and the documented code.
  void ExpectInputError(const std::string& args, const std::string& file, const std::string& words) {
    const auto r = RunSensornoise(args);
    EXPECT_EQ(r.exit_code, 3) << args << "\n" << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(words), std::string::npos) << r.err;
  }
  std::filesystem::path dir_;
};

TEST_F(Cli, UsageErrorsExitWithCode2) {
  for (const char* args : {"", "simulate --bogus-flag", "simulate --preset table1 -o x.h5",
                           "simulate --preset table1 --duration abc -o x.h5", "info", "frobnicate"}) {
    const auto r = RunSensornoise(args);
    EXPECT_EQ(r.exit_code, 2) << "'" << args << "': " << r.err;
    EXPECT_FALSE(r.err.empty());
  }
  const auto r = RunSensornoise("simulate --preset nosuch --duration 10 -o " + Path("x.h5"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(Path("x.h5")));
}

TEST_F(Cli, SimulatesTable1WithTruthAndModel) {
  const std::string rec = Path("t1.h5");
  const auto r = RunSensornoise("simulate --preset table1 --duration 100 --seed 7 -o " + rec);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << "no progress text on stdout";
  auto info = InspectRecording(rec);
  ASSERT_TRUE(info.has_value()) << info.error().message;
  ASSERT_EQ(info->signals.size(), 1u);
  EXPECT_EQ(info->signals[0].samples, 10000);
  EXPECT_EQ(info->signals[0].units, "rad/s");
  EXPECT_DOUBLE_EQ(info->signals[0].sample_rate_hz, 100.0);
  RecordingOptions truth;
  truth.datasets = {"/truth/gyro_bias"};
  auto t = InspectRecording(rec, truth);
  ASSERT_TRUE(t.has_value()) << t.error().message;
  EXPECT_EQ(t->signals[0].axis_count(), 3);
  // Same seed, same bytes of data; another seed, other data.
  const std::string again = Path("t1b.h5"), other = Path("t1c.h5");
  ASSERT_EQ(RunSensornoise("simulate --preset table1 --duration 100 --seed 7 --jobs 1 -o " + again).exit_code, 0);
  ASSERT_EQ(RunSensornoise("simulate --preset table1 --duration 100 --seed 8 -o " + other).exit_code, 0);
  SampleBuffer a, b, c;
  auto i2 = InspectRecording(again), i3 = InspectRecording(other);
  ASSERT_TRUE(ReadChannel(*info, info->signals[0], 2, a).has_value());
  ASSERT_TRUE(ReadChannel(*i2, i2->signals[0], 2, b).has_value());
  ASSERT_TRUE(ReadChannel(*i3, i3->signals[0], 2, c).has_value());
  for (std::size_t i = 0; i < a.size(); ++i) ASSERT_EQ(a[i], b[i]) << i;
  EXPECT_NE(a[100], c[100]);
  // The output is never overwritten unless asked.
  ExpectInputError("simulate --preset table1 --duration 100 -o " + rec, rec, "--force");
  EXPECT_EQ(RunSensornoise("simulate --preset table1 --duration 100 --force -o " + rec).exit_code, 0);
}

TEST_F(Cli, SimulatesFromAModelFileWithSeveralSignals) {
  const std::string model = Path("model.yaml");
  std::ofstream(model)
      << "sample_rate_hz: 50\n"
         "channels:\n"
         "  gyro/x: {units: rad/s, white: {density: 0.001}, bias: {value: 0.5}}\n"
         "  gyro/y: {units: rad/s, white: {density: 0.001}, gauss_markov: [{sigma: 0.01, tau_c_s: 5}]}\n"
         "  accel/z: {units: m/s^2, white: {density: 0.002}, random_walk: {density: 0.0001}}\n";
  const std::string rec = Path("m.h5");
  const auto r = RunSensornoise("simulate --model " + model + " --duration 20 -o " + rec);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto info = InspectRecording(rec);
  ASSERT_TRUE(info.has_value());
  ASSERT_EQ(info->signals.size(), 2u);
  EXPECT_EQ(info->signals[0].ChannelName(1), "gyro/y");
  EXPECT_EQ(info->signals[1].ChannelName(0), "accel/z");
  EXPECT_EQ(info->signals[1].units, "m/s^2");
  EXPECT_EQ(info->signals[0].samples, 1000);
  std::ofstream(Path("bad.yaml")) << "channels:\n  gyro/x: {white: {density: -1}}\n";
  ExpectInputError("simulate --model " + Path("bad.yaml") + " --duration 20 -o " + Path("b.h5"), "white", ">= 0");
  std::ofstream(Path("bad2.yaml")) << "channels:\n  gyro/x: {whit: {density: 1}}\n";
  ExpectInputError("simulate --model " + Path("bad2.yaml") + " --duration 20 -o " + Path("b.h5"), "bad2.yaml",
                   "unknown key");
}

TEST_F(Cli, InfoDescribesSignalsInTextAndJson) {
  const std::string rec = Path("t1.h5");
  ASSERT_EQ(RunSensornoise("simulate --preset table1 --duration 50 -o " + rec).exit_code, 0);
  const auto text = RunSensornoise("info " + rec);
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("/gyro"), std::string::npos);
  EXPECT_NE(text.out.find("rad/s"), std::string::npos);
  EXPECT_NE(text.out.find("5000 per axis"), std::string::npos) << text.out;
  const auto json = RunSensornoise("info --json " + rec);
  ASSERT_EQ(json.exit_code, 0);
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["signals"][0]["samples"], 5000);
  EXPECT_EQ(j["signals"][0]["axes"][2], "z");
  EXPECT_DOUBLE_EQ(j["signals"][0]["duration_s"].get<double>(), 50.0);
}

TEST_F(Cli, InfoReportsNonFiniteSamplesAndTimestampQuality) {
  const std::string rec = Path("nan.h5");
  {
    test::H5Fixture f(rec);
    f.Doubles("/gyro", {5}, {0.0, NAN, 1.0, NAN, INFINITY});
    f.Doubles("/time", {5}, {0.0, 0.01, 0.02, 0.03, 0.04});
  }
  const auto r = RunSensornoise("info --json " + rec);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["signals"][0]["non_finite"][0]["nan"], 2);
  EXPECT_EQ(j["signals"][0]["non_finite"][0]["first_nan"], 1);
  EXPECT_EQ(j["signals"][0]["non_finite"][0]["inf"], 1);
  EXPECT_NEAR(j["signals"][0]["sample_rate_hz"].get<double>(), 100.0, 1e-9);
  const std::string gaps = Path("gaps.h5");
  {
    test::H5Fixture f(gaps);
    f.Doubles("/gyro", {5}, {0.0, 1.0, 2.0, 3.0, 4.0});
    f.Doubles("/time", {5}, {0.0, 0.01, 0.05, 0.06, 0.07});
  }
  const auto g = RunSensornoise("info " + gaps);
  EXPECT_EQ(g.exit_code, 3);
  EXPECT_NE(g.out.find("1 gaps"), std::string::npos) << g.out;  // the facts are shown first
  EXPECT_NE(g.err.find("first at index 2"), std::string::npos) << g.err;
  EXPECT_EQ(RunSensornoise("info --allow-gaps " + gaps).exit_code, 0);
}

TEST_F(Cli, EveryBadInputOfTheListIsExitCode3WithOneLine) {
  ExpectInputError("info " + Path("missing.h5"), "missing.h5", "no such file");
  std::ofstream(Path("text.h5")) << "not hdf5\n";
  ExpectInputError("info " + Path("text.h5"), "text.h5", "not an HDF5 file");
  {
    test::H5Fixture f(Path("strings.h5"));
    f.Strings("/gyro", 3);
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  ExpectInputError("info " + Path("strings.h5"), "/gyro", "string");
  {
    test::H5Fixture f(Path("rank3.h5"));
    f.Doubles("/gyro", {2, 2, 2}, std::vector<double>(8, 0.0));
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  ExpectInputError("info " + Path("rank3.h5"), "/gyro", "rank 3");
  {
    test::H5Fixture f(Path("zero.h5"));
    f.Doubles("/gyro", {0}, {});
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  ExpectInputError("info " + Path("zero.h5"), "/gyro", "zero samples");
  {
    test::H5Fixture f(Path("noscale.h5"));
    f.Int16("/gyro", {3}, {1, 2, 3});
    f.Attribute("/", "sample_rate_hz", 1.0);
  }
  ExpectInputError("info " + Path("noscale.h5"), "/gyro", "scale_factor");
  {
    test::H5Fixture f(Path("norate.h5"));
    f.Doubles("/gyro", {3}, {1, 2, 3});
  }
  ExpectInputError("info " + Path("norate.h5"), "/gyro", "no sample rate");
  EXPECT_EQ(RunSensornoise("info --rate 10 " + Path("norate.h5")).exit_code, 0);
  {
    test::H5Fixture f(Path("backwards.h5"));
    f.Doubles("/gyro", {3}, {1, 2, 3});
    f.Doubles("/time", {3}, {0.0, 0.2, 0.1});
  }
  ExpectInputError("info " + Path("backwards.h5"), "/time", "not increasing");
  ExpectInputError("info --dataset /imu/gyro " + Path("norate.h5"), "norate.h5", "no dataset /imu/gyro");
  // A real recording cut short.
  const std::string good = Path("good.h5");
  ASSERT_EQ(RunSensornoise("simulate --preset table1 --duration 200 -o " + good).exit_code, 0);
  const std::string cut = Path("cut.h5");
  std::filesystem::copy_file(good, cut);
  std::filesystem::resize_file(cut, std::filesystem::file_size(good) / 2);
  const auto r = RunSensornoise("info " + cut);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("cut.h5"), std::string::npos) << r.err;
}

TEST_F(Cli, ImportsDelimitedLogsWithEveryDelimiter) {
  struct Case {
    const char* name;
    const char* text;
  };
  const Case cases[] = {
      {"comma.csv", "time,gx,gy\n0.00,1,2\n0.01,3,4\n0.02,5,6\n"},
      {"semi.csv", "time;gx;gy\n0.00;1;2\n0.01;3;4\n0.02;5;6\n"},
      {"tab.tsv", "time\tgx\tgy\n0.00\t1\t2\n0.01\t3\t4\n0.02\t5\t6\n"},
      {"space.txt", "time   gx  gy\n0.00 1 2\n0.01  3 4\n0.02 5   6\n"},
  };
  for (const Case& c : cases) {
    const std::string csv = Path(c.name), rec = Path(std::string(c.name) + ".h5");
    std::ofstream(csv) << c.text;
    const auto r = RunSensornoise("import " + csv + " --units rad/s -o " + rec);
    ASSERT_EQ(r.exit_code, 0) << c.name << ": " << r.err;
    auto info = InspectRecording(rec);
    ASSERT_TRUE(info.has_value()) << info.error().message;
    const SignalInfo& s = info->signals[0];
    EXPECT_EQ(s.path, "/gyro");
    EXPECT_EQ(s.ChannelName(1), "gyro/gy");
    EXPECT_NEAR(s.sample_rate_hz, 100.0, 1e-6) << c.name;
    SampleBuffer buf;
    ASSERT_TRUE(ReadChannel(*info, s, 1, buf).has_value());
    EXPECT_EQ(buf.size(), 3u);
    EXPECT_DOUBLE_EQ(buf[2], 6.0);
  }
}

TEST_F(Cli, ImportSelectsColumnsUsesRateAndRejectsBadRows) {
  const std::string csv = Path("log.csv");
  std::ofstream(csv) << "ax,ay,az,temp\n0.1,0.2,9.8,25\n0.1,0.2,9.7,25\n";
  const std::string rec = Path("log.h5");
  const auto r = RunSensornoise("import " + csv + " --rate 200 --columns ax,az --units m/s^2 -o " + rec);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto info = InspectRecording(rec);
  ASSERT_TRUE(info.has_value());
  EXPECT_EQ(info->signals[0].path, "/accel");
  EXPECT_EQ(info->signals[0].axis_count(), 2);
  EXPECT_DOUBLE_EQ(info->signals[0].sample_rate_hz, 200.0);
  std::ofstream(Path("bad.csv")) << "gx,gy\n1,2\n3,oops\n";
  ExpectInputError("import " + Path("bad.csv") + " --rate 10 -o " + Path("bad.h5"), "bad.csv", "line 3");
  EXPECT_FALSE(std::filesystem::exists(Path("bad.h5"))) << "no half-written output";
  std::ofstream(Path("short.csv")) << "gx,gy\n1,2\n3\n";
  ExpectInputError("import " + Path("short.csv") + " --rate 10 -o " + Path("s.h5"), "short.csv", "line 3 has 1 fields");
  ExpectInputError("import " + Path("short.csv") + " -o " + Path("s.h5"), "short.csv", "--rate");
}

}  // namespace
}  // namespace sn
