// The bounded text reader (lib/text_file.h): the whole file up to the limit,
// nothing beyond it grown into memory, a folder or a missing file one error.
#include "lib/text_file.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace sn {
namespace {

namespace fs = std::filesystem;

TEST(ReadTextFile, ReadsUpToTheLimitAndRefusesOneByteMore) {
  const fs::path dir = fs::temp_directory_path() / ("sn-text-file-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path at = dir / "at.txt", over = dir / "over.txt";
  std::ofstream(at) << std::string(100000, 'a');
  std::ofstream(over) << std::string(100001, 'a');
  auto ok = ReadTextFile(at, 100000, "test file");
  ASSERT_TRUE(ok.has_value()) << ok.error().message;
  EXPECT_EQ(ok->size(), 100000u);
  auto refused = ReadTextFile(over, 100000, "test file");
  ASSERT_FALSE(refused.has_value());
  EXPECT_NE(refused.error().message.find("over.txt: the test file is larger than"), std::string::npos)
      << refused.error().message;
  auto folder = ReadTextFile(dir, 100000, "test file");
  ASSERT_FALSE(folder.has_value());
  EXPECT_NE(folder.error().message.find("not a file"), std::string::npos);
  auto missing = ReadTextFile(dir / "missing", 100000, "test file");
  ASSERT_FALSE(missing.has_value());
  EXPECT_NE(missing.error().message.find("cannot open the test file"), std::string::npos);
  fs::remove_all(dir);
}

TEST(ReadTextFile, AnEndlessDeviceIsRefusedAtTheLimit) {
  auto zero = ReadTextFile("/dev/zero", 1 << 20, "spec file");
  ASSERT_FALSE(zero.has_value());
  EXPECT_NE(zero.error().message.find("/dev/zero: the spec file is larger than 1 MiB"), std::string::npos)
      << zero.error().message;
}

}  // namespace
}  // namespace sn
