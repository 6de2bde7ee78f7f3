// `import` on hostile and plain logs, run against the built executable: a file
// without line breaks, a byte order mark, NaN/Inf text and rates, huge fields
// in messages, and a default import that the analysing commands accept.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "tests/support/h5_fixture.h"
#include "tests/support/run_command.h"

namespace sn {
namespace {

using test::RunSensornoise;

class Import : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir(std::string("import-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name), std::ios::binary) << text;
    return Path(name);
  }
  std::filesystem::path dir_;
};

TEST_F(Import, AFileWithoutLineBreaksFailsFastWithOneLine) {
  const std::string csv = Path("flat.csv");
  {
    std::ofstream out(csv, std::ios::binary);
    const std::string chunk(1 << 16, '5');
    for (int i = 0; i < 320; ++i) out << chunk;  // ~20 MB, no newline
  }
  const auto start = std::chrono::steady_clock::now();
  const auto r = RunSensornoise("import " + csv + " --rate 100 -o " + Path("flat.h5"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 3) << r.err.substr(0, 300);
  EXPECT_EQ(r.ErrLines(), 1);
  EXPECT_LT(r.err.size(), 300u) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("line 1 is longer than 1048576 bytes"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_LT(seconds, 10.0) << "reading stops at the line limit";
  EXPECT_FALSE(std::filesystem::exists(Path("flat.h5")));
}

TEST_F(Import, AByteOrderMarkIsSkipped) {
  const std::string csv = Write("bom.csv", "\xEF\xBB\xBFtime,gx\n0.00,1\n0.01,2\n0.02,3\n");
  const auto r = RunSensornoise("import " + csv + " --units rad/s -o " + Path("bom.h5"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = RunSensornoise("info " + Path("bom.h5") + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"gx\""), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("\"sample_rate_hz\": 100.0"), std::string::npos)
      << "the rate from the time column: " << info.out;
}

TEST_F(Import, NanAndInfAreInputErrorsInDataAndUsageErrorsAsRates) {
  for (const char* word : {"nan", "inf", "-Infinity"}) {
    const std::string csv = Write("n.csv", std::string("time,gx,gy\n0,1,2\n0.01,") + word + ",4\n");
    const auto r = RunSensornoise("import " + csv + " -o " + Path("n.h5"));
    EXPECT_EQ(r.exit_code, 3) << word << ": " << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_NE(r.err.find("line 3, column 2 'gx'"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(Path("n.h5")));
  }
  const std::string csv = Write("r.csv", "gx\n1\n2\n3\n");
  for (const char* rate : {"nan", "inf", "-inf", "0", "-5"}) {
    const auto r = RunSensornoise("import " + csv + " --rate " + rate + " -o " + Path("r.h5"));
    EXPECT_EQ(r.exit_code, 2) << "--rate " << rate << ": " << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(Path("r.h5")));
  }
}

TEST_F(Import, AHugeFieldIsQuotedShortOnOneLine) {
  const std::string csv = Write("huge.csv", "time,gx\n0,1\n0.01," + std::string((1 << 20) - 100, 'z') + "\n");
  const auto r = RunSensornoise("import " + csv + " -o " + Path("huge.h5"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_EQ(r.ErrLines(), 1);
  EXPECT_LT(r.err.size(), 300u) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err.substr(0, 300);
  EXPECT_NE(r.err.find("zzz...'"), std::string::npos) << r.err.substr(0, 300);
}

TEST_F(Import, APlainLogWithoutUnitsIsARecordingInfoAndAnalyzeAccept) {
  const std::string csv = Path("plain.csv");
  {
    std::ofstream out(csv);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 1e-3);
    out << "time,x,y\n";
    for (int i = 0; i < 3000; ++i) out << i * 0.01 << "," << noise(rng) << "," << noise(rng) << "\n";
  }
  const std::string rec = Path("plain.h5");
  const auto imported = RunSensornoise("import " + csv + " -o " + rec);
  ASSERT_EQ(imported.exit_code, 0) << imported.err;
  const auto info = RunSensornoise("info " + rec);
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("signal"), std::string::npos) << info.out;
  const auto analyze = RunSensornoise("analyze " + rec + " --quiet -o " + Path("a.json"));
  EXPECT_EQ(analyze.exit_code, 0) << analyze.err;
  EXPECT_TRUE(std::filesystem::exists(Path("a.json")));
}

}  // namespace
}  // namespace sn
