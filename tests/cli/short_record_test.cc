// Short records degrade, they do not fail: every stage of analyze, fit,
// validate and run does what 100, 1 000 and 10 000 samples allow and says what
// it skipped (a PSD or line search too short for its segment, whiteness lags
// beyond half the record, a channel whose model has no measurement noise).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

class ShortRecord : public ::testing::TestWithParam<int> {};

TEST_P(ShortRecord, EveryCommandDeliversWhatTheDataAllow) {
  const int n = GetParam();
  const fs::path dir = fs::temp_directory_path() / ("sn-short-" + std::to_string(n) + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string rec = (dir / "rec.h5").string();
  const auto sim = test::RunSensornoise("simulate --preset table1 --rate 100 --duration " + std::to_string(n / 100.0) +
                                        " --seed 3 -o " + rec);
  ASSERT_EQ(sim.exit_code, 0) << sim.err;
  const auto analyze = test::RunSensornoise("analyze " + rec + " --quiet -o " + (dir / "a.json").string());
  EXPECT_EQ(analyze.exit_code, 0) << analyze.err;
  const auto fit = test::RunSensornoise("fit " + rec + " --quiet -o " + (dir / "p.yaml").string());
  EXPECT_EQ(fit.exit_code, 0) << fit.err;
  const auto fit_json =
      test::RunSensornoise("fit " + (dir / "a.json").string() + " --quiet -o " + (dir / "pa.yaml").string());
  EXPECT_EQ(fit_json.exit_code, 0) << fit_json.err;
  const auto validate = test::RunSensornoise("validate " + rec + " --quiet --params " + (dir / "p.yaml").string() +
                                             " -o " + (dir / "v.json").string());
  EXPECT_EQ(validate.exit_code, 0) << validate.err;
  const auto run = test::RunSensornoise("run " + rec + " --quiet -o " + (dir / "out").string());
  EXPECT_EQ(run.exit_code, 0) << run.err;
  if (n < 10000) {
    // What was skipped is said in the channel's notes.
    const nlohmann::json a = nlohmann::json::parse(test::Slurp(dir / "a.json"), nullptr, false);
    ASSERT_TRUE(a.is_object());
    const std::string notes = a["channels"][0]["notes"].dump();
    EXPECT_NE(notes.find("skipped"), std::string::npos) << notes;
  }
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Samples, ShortRecord, ::testing::Values(100, 1000, 10000));

}  // namespace
}  // namespace sn
