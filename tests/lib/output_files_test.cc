// Output files (lib/atomic_file.h, lib/output_folder.h): never replaced unless
// asked, never an input, one winner of two writers, one owner of a folder.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "lib/atomic_file.h"
#include "lib/output_folder.h"

namespace sn {
namespace {
namespace fs = std::filesystem;

class OutputFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sn-output-files-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  static std::string Read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  static std::vector<std::string> Names(const fs::path& d) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(d)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path dir_;
};

TEST_F(OutputFiles, NoReplaceRefusesAnExistingNameAndKeepsIt) {
  const fs::path p = dir_ / "a.json";
  ASSERT_TRUE(WriteFileAtomically(p, "first", Replace::kNo));
  const Status second = WriteFileAtomically(p, "second", Replace::kNo);
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().code, ErrorCode::kInput);
  EXPECT_EQ(Read(p), "first");
  EXPECT_EQ(Names(dir_), std::vector<std::string>{"a.json"});  // no temporary left
  ASSERT_TRUE(WriteFileAtomically(p, "third", Replace::kYes));
  EXPECT_EQ(Read(p), "third");
}

TEST_F(OutputFiles, OfManyWritersOfOneNewNameExactlyOneWins) {
  const fs::path p = dir_ / "race.txt";
  constexpr int kWriters = 8;
  std::vector<int> won(kWriters, 0);
  {
    std::vector<std::jthread> writers;
    for (int i = 0; i < kWriters; ++i)
      writers.emplace_back([&, i] {
        won[static_cast<std::size_t>(i)] = WriteFileAtomically(p, std::to_string(i), Replace::kNo) ? 1 : 0;
      });
  }
  int winners = 0, winner = -1;
  for (int i = 0; i < kWriters; ++i) {
    winners += won[static_cast<std::size_t>(i)];
    if (won[static_cast<std::size_t>(i)]) winner = i;
  }
  EXPECT_EQ(winners, 1);
  EXPECT_EQ(Read(p), std::to_string(winner));
  EXPECT_EQ(Names(dir_).size(), 1u);
}

TEST_F(OutputFiles, TemporaryNamesStayBelowNameMaxForLongTargets) {
  const std::string long_name(250, 'n');
  const fs::path tmp = TemporarySibling(dir_ / long_name);
  EXPECT_LT(tmp.filename().string().size(), 100u);
  ASSERT_TRUE(WriteFileAtomically(dir_ / long_name, "x", Replace::kNo));
  EXPECT_EQ(Read(dir_ / long_name), "x");
}

TEST_F(OutputFiles, AnInputIsRecognisedUnderEverySpelling) {
  const fs::path input = dir_ / "rec.h5";
  std::ofstream(input) << "data";
  fs::create_hard_link(input, dir_ / "hard.h5");
  fs::create_symlink(input, dir_ / "soft.h5");
  const fs::path dotted = dir_ / "." / "rec.h5";
  for (const fs::path& out : {input, dotted, dir_ / "hard.h5", dir_ / "soft.h5"}) {
    const Status s = CheckOutputPath(out, /*force=*/true, {input});
    ASSERT_FALSE(s) << out;
    EXPECT_EQ(s.error().code, ErrorCode::kInput);
    EXPECT_NE(s.error().message.find("is the input"), std::string::npos) << s.error().message;
  }
  EXPECT_TRUE(CheckOutputPath(dir_ / "other.json", false, {input}));
  EXPECT_FALSE(CheckOutputPath(dir_ / "hard.h5", false, {}));  // exists, no --force
  const Status empty = CheckOutputPath("", true, {input});
  ASSERT_FALSE(empty);
  EXPECT_EQ(empty.error().code, ErrorCode::kUsage);
  EXPECT_EQ(Read(input), "data");
}

TEST_F(OutputFiles, AFolderHasOneOwnerAtATime) {
  const fs::path out = dir_ / "out";
  auto first = OutputFolder::Open(out, {});
  ASSERT_TRUE(first) << first.error().message;
  auto second = OutputFolder::Open(out, {});
  ASSERT_FALSE(second);
  EXPECT_NE(second.error().message.find("in use by another sensornoise process"), std::string::npos);
}

TEST_F(OutputFiles, PublishMovesEverythingAtOnceAndLeavesNoStaging) {
  const fs::path out = dir_ / "out";
  OutputFolderOptions options;
  options.names = {"results.json", "params.yaml"};
  {
    auto folder = OutputFolder::Open(out, options);
    ASSERT_TRUE(folder) << folder.error().message;
    ASSERT_TRUE(WriteFileAtomically(folder->staging() / "results.json", "{}"));
    ASSERT_TRUE(WriteFileAtomically(folder->staging() / "params.yaml", "p"));
    fs::create_directories(folder->staging() / "figures");
    ASSERT_TRUE(WriteFileAtomically(folder->staging() / "figures" / "a.svg", "<svg/>"));
    // Nothing is visible before Publish.
    EXPECT_FALSE(fs::exists(out / "results.json"));
    ASSERT_TRUE(folder->Publish());
  }
  EXPECT_EQ(Names(out), (std::vector<std::string>{".sensornoise.lock", "figures", "params.yaml", "results.json"}));
  EXPECT_EQ(Read(out / "figures" / "a.svg"), "<svg/>");
  // A second run without force is refused before any work; with force it replaces.
  auto again = OutputFolder::Open(out, options);
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().message.find("holds"), std::string::npos);
  options.force = true;
  auto forced = OutputFolder::Open(out, options);
  ASSERT_TRUE(forced);
  ASSERT_TRUE(WriteFileAtomically(forced->staging() / "results.json", "{\"new\": 1}"));
  ASSERT_TRUE(forced->Publish());
  EXPECT_EQ(Read(out / "results.json"), "{\"new\": 1}");
}

TEST_F(OutputFiles, AUsersOwnFileIsNeverReplacedWithoutForce) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "report.html") << "mine";
  OutputFolderOptions options;
  options.names = {"results.json", "report.html"};
  auto folder = OutputFolder::Open(out, options);
  ASSERT_FALSE(folder);
  EXPECT_EQ(Read(out / "report.html"), "mine");
}

TEST_F(OutputFiles, AnUnpublishedFolderThatWeCreatedIsRemovedAndStaleStagingIsCleaned) {
  const fs::path out = dir_ / "out";
  {
    auto folder = OutputFolder::Open(out, {});
    ASSERT_TRUE(folder);
    ASSERT_TRUE(WriteFileAtomically(folder->staging() / "results.json", "{}"));
  }  // failed before Publish
  EXPECT_FALSE(fs::exists(out));
  // A killed process's staging folder in an existing OUTDIR goes with the next open.
  fs::create_directories(out / ".staging-abc123");
  std::ofstream(out / ".staging-abc123" / "results.json") << "{}";
  std::ofstream(out / "notes.txt") << "user";
  {
    auto folder = OutputFolder::Open(out, {});
    ASSERT_TRUE(folder);
  }
  EXPECT_FALSE(fs::exists(out / ".staging-abc123"));
  EXPECT_EQ(Read(out / "notes.txt"), "user");
}

TEST_F(OutputFiles, AnInterruptedPublicationMayBeReplacedWithoutForce) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out);
  std::ofstream(out / "params.yaml") << "from the interrupted run";
  std::ofstream(out / ".sensornoise-publishing") << "params.yaml\nresults.json\n";
  OutputFolderOptions options;
  options.names = {"results.json", "params.yaml"};
  auto folder = OutputFolder::Open(out, options);
  ASSERT_TRUE(folder) << folder.error().message;
  ASSERT_TRUE(WriteFileAtomically(folder->staging() / "params.yaml", "new"));
  ASSERT_TRUE(folder->Publish());
  EXPECT_EQ(Read(out / "params.yaml"), "new");
  EXPECT_FALSE(fs::exists(out / ".sensornoise-publishing"));
}

}  // namespace
}  // namespace sn
