// Hostile input through the command line: data problems exit 3 (never 2,
// which is for flags), in one short line naming the file; NaN and inf flags
// exit 2; exports refuse a singular filter and stay parseable whatever the
// channel names hold.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "tests/support/h5_fixture.h"
#include "tests/support/run_command.h"

namespace sn {
namespace {

using test::RunSensornoise;
using test::Slurp;

class Hostile : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::ScratchDir(::testing::UnitTest::GetInstance()->current_test_info()->name()); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  // The code, one line of at most ~300 characters, and the words.
  static void Expect(const test::CommandResult& r, int code, std::initializer_list<std::string> words,
                     const std::string& args) {
    EXPECT_EQ(r.exit_code, code) << args << "\n" << r.err;
    if (code != 0) {
      EXPECT_EQ(r.ErrLines(), 1) << args << "\n" << r.err;
      EXPECT_LT(r.err.size(), 400u) << args << "\n" << r.err;
    }
    for (const std::string& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' in " << r.err;
  }
  void ExpectCode(const std::string& args, int code, std::initializer_list<std::string> words = {}) {
    Expect(RunSensornoise(args), code, words, args);
  }
  // A short simulated recording of two gyro axes (white + GM).
  std::string Recording() {
    const std::string model =
        Write("truth.yaml",
              "sample_rate_hz: 100\nchannels:\n"
              "  gyro/x: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.05, tau_c_s: 10}]}\n"
              "  gyro/y: {units: rad/s, white: {density: 0.01}}\n");
    const std::string rec = Path("rec.h5");
    const auto r = RunSensornoise("simulate --quiet --model " + model + " --duration 300 --seed 3 -o " + rec);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return rec;
  }
  std::filesystem::path dir_;
};

TEST_F(Hostile, SamplesNearTheDoubleRangeAreAnInputError) {
  std::mt19937_64 rng(1);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<double> y(4000);
  for (double& v : y) v = 1e300 * n(rng);
  {
    test::H5Fixture f(Path("huge.h5"));
    f.Doubles("/gyro", {y.size()}, y);
    f.Attribute("/", "sample_rate_hz", 100.0);
  }
  for (const std::string cmd : {"analyze", "fit"}) {
    const std::string out = Path(cmd == "fit" ? "h.yaml" : "h.json");
    ExpectCode(cmd + " --quiet " + Path("huge.h5") + " -o " + out, 3, {"huge.h5", "not finite"});
  }
}

// Samples of 1e-152 (their squares ~1e-304, the AV's variance below the
// double range) once crashed Ceres' covariance SVD at the default --jobs; and
// 1e70 overflows the fit's variances. The fit refuses both before any solver
// runs; nothing is written; the analysis of such a record still works.
TEST_F(Hostile, SamplesTooSmallOrLargeForTheFitAreExit3WithNothingWritten) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  for (const double scale : {1e-152, 1e-65, 1e65}) {
    std::vector<double> y(20000);
    for (double& v : y) v = scale * n(rng);
    const std::string rec = Path("scaled.h5");
    std::filesystem::remove(rec);
    {
      test::H5Fixture f(rec);
      f.Doubles("/gyro", {y.size(), 2}, [&] {
        std::vector<double> two;
        for (double v : y) two.insert(two.end(), {v, -v});
        return two;
      }());
      f.Attribute("/gyro", "units", std::string("rad/s"));
      f.Attribute("/", "sample_rate_hz", 100.0);
    }
    const std::string params = Path("p.yaml"), out = Path("out");
    ExpectCode("fit --quiet " + rec + " -o " + params, 3, {"outside 1e-60..1e60", "another unit"});
    EXPECT_FALSE(std::filesystem::exists(params));
    ExpectCode("run --quiet " + rec + " -o " + out, 3, {"outside 1e-60..1e60"});
    EXPECT_FALSE(std::filesystem::exists(out));
    ExpectCode("analyze --quiet " + rec + " -o " + Path("a.json") + " --force", 0);
  }
}

// A budget that leaves less than a sample per channel once looped forever (the
// streaming plan's stride doubled past 2^63 to 0): a usage error at once.
TEST_F(Hostile, AMemoryBudgetTooSmallForAnyPlanIsAUsageError) {
  const std::string rec = Recording();
  for (const std::string cmd : {"analyze", "run"})
    ExpectCode(cmd + " --quiet " + rec + " --max-memory 1e-25 -o " + Path(cmd + ".out"), 2,
               {"--max-memory", "less than one sample"});
  // fleet records it as each unit's failure (fleet.csv) and ends.
  ExpectCode("fleet --quiet " + Path("") + " --max-memory 1e-25 -o " + Path("fleet.out"), 3, {"could not be"});
  EXPECT_NE(Slurp(Path("fleet.out/fleet.csv")).find("less than one sample"), std::string::npos);
}

// Every text file is read with a bound: an endless one (a device, a pipe that
// never ends) is one input error, not memory grown until the limit.
TEST_F(Hostile, EndlessTextFilesAreRefusedAtTheirBound) {
  const std::string rec = Recording();
  ExpectCode("run --quiet " + rec + " --spec /dev/zero -o " + Path("out"), 3, {"/dev/zero", "larger than 16 MiB"});
  EXPECT_FALSE(std::filesystem::exists(Path("out")));
  ExpectCode("export /dev/zero --format px4", 3, {"model file is larger than"});
  ExpectCode("validate " + rec + " --params /dev/zero", 3, {"larger than"});
  ExpectCode("fleet /dev/zero -o " + Path("fleet"), 3, {"list file is larger than"});
  ExpectCode("export " + dir_.string() + " --format px4", 3, {"not a file"});
}

TEST_F(Hostile, ABadSampleRateInAModelFileIsExit3NamingTheKeyNotTheFlag) {
  for (const std::string rate : {"0", "-100", ".nan", "1e400"}) {
    const std::string model =
        Write("m.yaml", "sample_rate_hz: " + rate + "\nchannels:\n  gyro/x: {units: rad/s, white: {density: 0.01}}\n");
    const auto r = RunSensornoise("simulate --model " + model + " --duration 10 -o " + Path("s.h5"));
    Expect(r, 3, {"m.yaml", "sample_rate_hz"}, rate);
    EXPECT_EQ(r.err.find("--rate"), std::string::npos) << r.err;
  }
}

TEST_F(Hostile, ParamsFilesWithBadValuesDuplicatesOrTyposAreExit3ForValidateAndExport) {
  const std::string rec = Recording();
  struct Case {
    std::string text;
    std::vector<std::string> words;
  };
  const std::vector<Case> cases = {
      {"channels:\n  gyro/x: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.05, tau_c_s: 1e308}]}\n",
       {"tau_c_s", "gyro/x", "1e+12"}},
      {"channels:\n  gyro/x:\n    units: rad/s\n    white: {density: 0.01}\n    white: {density: 0.02}\n",
       {"duplicate key 'white'", "line 5"}},
      {"channels:\n  gyro/x: {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.05, tua_c_s: 10}]}\n",
       {"unknown key 'tua_c_s'", "channel gyro/x", "known:"}},
  };
  for (const Case& c : cases) {
    const std::string p = Write("p.yaml", c.text);
    for (const std::string& args :
         {"validate " + rec + " --params " + p, "export " + p + " --rate 100 --format kalibr"}) {
      const auto r = RunSensornoise(args);
      Expect(r, 3, {"p.yaml"}, args);
      for (const std::string& w : c.words) EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' in " << r.err;
      EXPECT_EQ(r.err.find("17976931348623157"), std::string::npos) << r.err;
    }
  }
}

TEST_F(Hostile, ExportRefusesAZeroWhiteNoiseInEveryFormat) {
  for (const std::string white : {"white: {density: 0}, ", ""}) {
    const std::string p = Write("p.yaml",
                                "recording: {sample_rate_hz: 100}\nchannels:\n"
                                "  gyro/x: {units: rad/s, white: {density: 0.01}}\n"
                                "  gyro/y: {units: rad/s, " +
                                    white + "random_walk: {density: 1e-4}}\n");
    for (const char* format : {"kalibr", "px4", "ardupilot", "gazebo", "json"})
      ExpectCode("export " + p + " --format " + format, 3, {"p.yaml", "gyro/y", "singular"});
  }
}

// R = 0 is no filter: the channel is reported, not run.
TEST_F(Hostile, ValidateDoesNotRunAFilterWithZeroWhiteNoise) {
  const std::string rec = Recording();
  const std::string p =
      Write("p.yaml", "channels:\n  gyro/x: {units: rad/s, white: {density: 0}, random_walk: {density: 1e-4}}\n");
  const auto r = RunSensornoise("validate --quiet " + rec + " --params " + p + " -o " + Path("v.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json v = nlohmann::json::parse(Slurp(Path("v.json")));
  EXPECT_EQ(v["channels"][0]["validation"]["verdict"], "not validated") << v.dump();
  EXPECT_NE(v["channels"][0]["validation"]["reasons"][0].get<std::string>().find("non-zero"), std::string::npos);
}

// A channel name with a newline, ": " and "#" must not leak into the file's syntax.
TEST_F(Hostile, ExportsStayParseableWhateverTheChannelNamesHold) {
  auto params = [&](const std::string& name) {
    return Write("p.yaml",
                 "recording: {sample_rate_hz: 100}\nchannels:\n"
                 "  \"" +
                     name +
                     "\": {units: rad/s, white: {density: 0.01}, random_walk: {density: 1e-4}}\n"
                     "  accel/z: {units: m/s^2, white: {density: 0.002}, random_walk: {density: 1e-4}}\n");
  };
  std::map<std::string, std::string> reference;
  for (const std::string& name : {std::string("gyro/x"), std::string("gyro/x\\n: evil # -- \\x01 \\\"q\\\"")}) {
    const std::string p = params(name);
    for (const char* format : {"kalibr", "openvins", "px4", "ardupilot", "gazebo", "sdf", "json"}) {
      const auto r = RunSensornoise("export " + p + " --rostopic '/imu0: #x' --format " + format);
      ASSERT_EQ(r.exit_code, 0) << format << ": " << r.err;
      // Every line is a comment, or the format's own syntax.
      std::istringstream lines(r.out);
      for (std::string line; std::getline(lines, line);) {
        if (std::string(format) == "px4" || std::string(format) == "ardupilot") {
          EXPECT_TRUE(line.rfind("#", 0) == 0 || line.rfind("EKF2_", 0) == 0 || line.rfind("EK3_", 0) == 0) << line;
        }
      }
      if (std::string(format) == "gazebo" || std::string(format) == "sdf") {
        // XML: no "--" inside a comment, and every comment closed.
        for (std::size_t open = r.out.find("<!--"); open != std::string::npos; open = r.out.find("<!--", open + 4)) {
          const std::size_t close = r.out.find("-->", open + 4);
          ASSERT_NE(close, std::string::npos) << r.out.substr(open);
          EXPECT_EQ(r.out.substr(open + 4, close - open - 4).find("--"), std::string::npos)
              << r.out.substr(open, close - open);
        }
      }
      std::string values;
      if (std::string(format) == "openvins") {
        EXPECT_EQ(r.out.rfind("%YAML:1.0\n", 0), 0u);
        values = r.out.substr(r.out.find("\nimu0:"));
      } else if (std::string(format) == "kalibr") {
        YAML::Node doc;
        ASSERT_NO_THROW(doc = YAML::Load(r.out)) << r.out;
        EXPECT_EQ(doc["rostopic"].as<std::string>(), "/imu0: #x");
        for (const char* key :
             {"gyroscope_noise_density", "gyroscope_random_walk", "accelerometer_noise_density", "update_rate"})
          values += std::to_string(doc[key].as<double>()) + " ";
      } else if (std::string(format) == "json") {
        nlohmann::json j;
        ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
        for (const auto& s : j["sensors"]) values += s["noise_density"].dump() + " " + s["random_walk"].dump() + " ";
      } else {
        std::istringstream in(r.out);
        for (std::string line; std::getline(in, line);)
          if (line.rfind("#", 0) != 0 && line.rfind("<!--", 0) != 0 && line.find("<!--") == std::string::npos)
            values += line + "\n";
      }
      if (name == "gyro/x") {
        reference[format] = values;
      } else {
        EXPECT_EQ(values, reference[format]) << format;
      }
    }
  }
}

// `run` on a recording whose axis name holds a newline: its kalibr_imu.yaml
// and params.yaml parse, and every file it writes reads back.
TEST_F(Hostile, EveryFileRunAndFitWriteReadsBack) {
  const std::string model =
      Write("truth.yaml",
            "sample_rate_hz: 100\nchannels:\n"
            "  \"gyro/x\\n: #1\": {units: rad/s, white: {density: 0.01}, gauss_markov: [{sigma: 0.05, tau_c_s: 10}]}\n"
            "  accel/z: {units: m/s^2, white: {density: 0.002}}\n");
  const std::string rec = Path("rec.h5");
  auto r = RunSensornoise("simulate --quiet --model " + model + " --duration 300 --seed 3 -o " + rec);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunSensornoise("run --quiet " + rec + " -o " + Path("out"));
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 5) << r.err;
  // kalibr_imu.yaml only when Kalibr would take it: the accelerometer's fit may find no random walk.
  if (std::filesystem::exists(Path("out/kalibr_imu.yaml"))) {
    EXPECT_NO_THROW(YAML::Load(Slurp(Path("out/kalibr_imu.yaml"))));
  }
  EXPECT_NO_THROW(YAML::Load(Slurp(Path("out/params.yaml"))));
  ExpectCode("validate --quiet " + rec + " --params " + Path("out/params.yaml") + " -o " + Path("v.json"), 0);
  ExpectCode("export " + Path("out/params.yaml") + " --format json -o " + Path("e.json"), 0);
  ExpectCode("analyze --quiet " + rec + " -o " + Path("a.json"), 0);
  ExpectCode("fit --quiet " + Path("a.json") + " -o " + Path("fa.yaml"), 0);
  ExpectCode("fit --quiet " + rec + " --bootstrap 2 -o " + Path("fr.yaml"), 0);
  for (const char* p : {"fa.yaml", "fr.yaml"}) {
    ExpectCode("validate --quiet " + rec + " --params " + Path(p), 0);
    const auto k = RunSensornoise("export " + Path(p) + " --format kalibr -o " + Path(std::string(p) + ".kalibr"));
    if (k.exit_code == 0) {
      EXPECT_NO_THROW(YAML::Load(Slurp(Path(std::string(p) + ".kalibr"))));
    } else {
      EXPECT_EQ(k.exit_code, 3);
      EXPECT_NE(k.err.find("random walk is 0"), std::string::npos) << k.err;
    }
  }
}

TEST_F(Hostile, AnalysisJsonWithAReversedTauOrAStringIsExit3NamingTheChannel) {
  const std::string rec = Recording();
  ASSERT_EQ(RunSensornoise("analyze --quiet " + rec + " -o " + Path("a.json")).exit_code, 0);
  nlohmann::json good = nlohmann::json::parse(Slurp(Path("a.json")));
  auto with = [&](auto change) {
    nlohmann::json j = good;
    change(j["channels"][0]["allan"]);
    std::ofstream(Path("bad.json")) << j.dump();
    return "fit --quiet " + Path("bad.json") + " -o " + Path("p.yaml") + " --force";
  };
  const std::string name = good["channels"][0]["name"];
  ExpectCode(with([](nlohmann::json& a) { std::reverse(a["tau_s"].begin(), a["tau_s"].end()); }), 3,
             {"bad.json", name, "tau_s", "not increasing"});
  ExpectCode(with([](nlohmann::json& a) { a["tau_s"] = "abc"; }), 3, {"bad.json", name, "tau_s"});
  ExpectCode(with([](nlohmann::json& a) { a["tau_s"][1] = "x"; }), 3, {"bad.json", name, "tau_s[1]"});
  ExpectCode(with([](nlohmann::json& a) { a["adev"][0] = -1.0; }), 3, {"bad.json", name, "adev[0]"});
  ExpectCode(with([](nlohmann::json& a) { a["statistic"] = 7; }), 3, {"bad.json", name});
  ExpectCode(with([](nlohmann::json& a) { a["adev"].erase(0); }), 3, {"bad.json", name, "'adev' has"});
}

TEST_F(Hostile, NaNAndInfFlagsAreUsageErrorsWithShortMessages) {
  const std::string rec = Recording();
  const std::string p = Write(
      "p.yaml", "recording: {sample_rate_hz: 100}\nchannels:\n  gyro/x: {units: rad/s, white: {density: 0.01}}\n");
  for (const std::string bad : {"nan", "inf", "-inf", "0", "-1", "1e400", "abc"}) {
    ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --max-memory " + bad, 2, {"--max-memory"});
    ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --rate " + bad, 2, {"--rate"});
    ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --confidence " + bad, 2, {"--confidence"});
    ExpectCode("export " + p + " --format px4 --filter-rate " + bad, 2, {"--filter-rate"});
    ExpectCode("export " + p + " --format px4 --rate " + bad, 2, {"--rate"});
  }
  for (const std::string bad : {"nan", "inf", "-1", "abc"}) {
    ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --skip-start " + bad, 2, {"--skip-start"});
    ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --psd-overlap " + bad, 2, {"--psd-overlap"});
    ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --psd-segment " + bad, 2, {"--psd-segment"});
    ExpectCode("fit " + rec + " -o " + Path("f.yaml") + " --jobs " + bad, 2, {"--jobs"});
    ExpectCode("fit " + rec + " -o " + Path("f.yaml") + " --bootstrap " + bad, 2, {"--bootstrap"});
  }
  const auto r = RunSensornoise("fit " + rec + " -o " + Path("f.yaml") + " --jobs -5");
  EXPECT_EQ(r.err.find("17976931348623157"), std::string::npos) << r.err;
  // Quoted flag text is cut: the message stays one short line.
  const std::string long_text(500, 'w');
  ExpectCode("fit " + rec + " -o " + Path("f.yaml") + " --model " + long_text, 2, {"--model", "..."});
  ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --taus " + long_text, 2, {"--taus", "..."});
  ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --stats " + long_text, 2, {"--stats", "..."});
  ExpectCode("analyze " + rec + " -o " + Path("a.json") + " --psd-window " + long_text, 2, {"--psd-window", "..."});
  ExpectCode("export " + p + " --format " + long_text, 2, {"--format", "..."});
}

}  // namespace
}  // namespace sn
