// The one results.json codec (workbench/result/run_result_json.h): what `run`
// writes reads back into a RunResult that writes the same bytes, on the demo
// (with a spec and the smoother, so every optional block is present) and on a
// streamed run; `analyze`'s file reads too; a damaged file is one input error
// naming the JSON path. The real-recording run is checked the same way in
// tests/cli/real_sensor_test.cc.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"
#include "workbench/result/run_result_json.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

class RunResultCodec : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("sn-run-result-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  // The demo with a spec and the smoother, run by the one test that needs it (ctest
  // runs each test in its own process, so a suite-wide set-up would run it per test).
  static fs::path Demo() {
    std::ofstream(dir_ / "spec.yaml")
        << "gyro:\n  arw: {max: 40, unit: deg/sqrt(h)}\n  rrw: {max: 1e6, unit: deg/h/sqrt(h)}\n";
    const auto demo = test::RunSensornoise("run --demo --smoother --quiet --force --spec " +
                                           (dir_ / "spec.yaml").string() + " -o " + (dir_ / "demo").string());
    EXPECT_EQ(demo.exit_code, 0) << demo.err;
    return dir_ / "demo" / "results.json";
  }
  static fs::path dir_;
};
fs::path RunResultCodec::dir_;

// Parses `text` and writes it again.
std::string Rewritten(const std::string& text, const std::string& source) {
  auto r = ParseRunResult(text, source);
  EXPECT_TRUE(r.has_value()) << r.error().message;
  return r ? RunResultText(*r) : std::string();
}

TEST_F(RunResultCodec, TheDemoWithSpecAndSmootherReadsBackByteForByte) {
  const fs::path demo = Demo();
  const std::string text = test::Slurp(demo);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(Rewritten(text, "results.json"), text);
  auto r = ReadRunResult(demo);
  ASSERT_TRUE(r.has_value()) << r.error().message;
  // Every optional block was there to be read: the test is not vacuous.
  ASSERT_EQ(r->channels.size(), 3u);
  const ChannelRecord& c = r->channels[0];
  ASSERT_TRUE(c.fit && c.validation && c.spec && c.timings);
  EXPECT_TRUE(c.validation->validated);
  EXPECT_TRUE(c.validation->truth.has_value());
  EXPECT_TRUE(c.validation->smoother_truth.has_value());
  EXPECT_FALSE(c.spec->empty());
  EXPECT_GT(c.analysis.allan[0].tau_s.size(), 10u);
  EXPECT_FALSE(c.fit->model.gauss_markov.empty());
  ASSERT_TRUE(r->spec && r->provenance && r->exports);
  EXPECT_FALSE(r->exports->empty());
  EXPECT_TRUE(r->recording.sha256.has_value());
}

TEST_F(RunResultCodec, AStreamedRunAndAnAnalysisReadBackByteForByte) {
  const std::string rec = (dir_ / "mems.h5").string();
  ASSERT_EQ(
      test::RunSensornoise("simulate --preset mems --duration 2000 --rate 100 --seed 3 --quiet -o " + rec).exit_code,
      0);
  const auto streamed =
      test::RunSensornoise("run " + rec + " --quiet --max-memory 0.0005 -o " + (dir_ / "streamed").string());
  ASSERT_NE(streamed.exit_code, 2) << streamed.err;
  const std::string text = test::Slurp(dir_ / "streamed" / "results.json");
  EXPECT_EQ(Rewritten(text, "results.json"), text);
  auto r = ParseRunResult(text, "results.json");
  ASSERT_TRUE(r && r->provenance);
  EXPECT_TRUE(r->provenance->streamed.has_value());

  const auto analyzed = test::RunSensornoise("analyze " + rec + " --quiet -o " + (dir_ / "analysis.json").string());
  ASSERT_EQ(analyzed.exit_code, 0) << analyzed.err;
  const std::string analysis = test::Slurp(dir_ / "analysis.json");
  auto a = ParseRunResult(analysis, "analysis.json");
  ASSERT_TRUE(a.has_value()) << a.error().message;
  EXPECT_EQ(a->channels.size(), 6u);
  EXPECT_FALSE(a->channels[0].fit.has_value());
  EXPECT_FALSE(a->provenance.has_value());
}

TEST_F(RunResultCodec, ADamagedFileIsOneInputErrorNamingThePath) {
  const std::string rec = (dir_ / "short.h5").string();
  ASSERT_EQ(
      test::RunSensornoise("simulate --preset mems --duration 300 --rate 100 --seed 5 --quiet -o " + rec).exit_code, 0);
  const auto run = test::RunSensornoise("run " + rec + " --quiet -o " + (dir_ / "short").string());
  ASSERT_NE(run.exit_code, 2) << run.err;
  const std::string text = test::Slurp(dir_ / "short" / "results.json");
  ASSERT_FALSE(text.empty());
  nlohmann::json j = nlohmann::json::parse(text);
  {
    nlohmann::json bad = j;
    bad["channels"][1]["validation"]["nis_mean"] = "high";
    auto r = RunResultFromJson(bad, "results.json");
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().code, ErrorCode::kInput);
    EXPECT_NE(r.error().message.find("results.json: channels[1].validation.nis_mean: expected a number"),
              std::string::npos)
        << r.error().message;
  }
  {
    nlohmann::json bad = j;
    bad["channels"][0]["fit"]["quality"]["inside"].erase(0);
    auto r = RunResultFromJson(bad, "results.json");
    ASSERT_FALSE(r.has_value());
    EXPECT_NE(r.error().message.find("channels[0].fit.quality.inside"), std::string::npos) << r.error().message;
  }
  {
    nlohmann::json bad = j;
    bad["channels"][2].erase("units");
    auto r = RunResultFromJson(bad, "results.json");
    ASSERT_FALSE(r.has_value());
    EXPECT_NE(r.error().message.find("channels[2].units: missing"), std::string::npos) << r.error().message;
  }
  auto truncated = ParseRunResult(text.substr(0, text.size() / 2), "results.json");
  ASSERT_FALSE(truncated.has_value());
  EXPECT_NE(truncated.error().message.find("not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace sn
