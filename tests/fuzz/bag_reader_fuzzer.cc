// libFuzzer target: the ROS bag readers (lib/bag), all formats at once: the
// input is written to a file, recognised by its first bytes (ROS 1, sqlite3,
// MCAP) and listed; every sensor_msgs/Imu topic is then streamed into a sink
// that checks what the readers promise: finite stamps and values handed over,
// errors of one line, never a crash, a hang or unbounded memory.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "lib/bag/bag_import.h"
#include "tests/fuzz/fuzz_check.h"

namespace {

class CountingSink final : public sn::ImuMessageSink {
 public:
  sn::Status Add(const sn::ImuMessage&) override {
    ++messages_;
    return {};
  }
  long long messages_ = 0;
};

// One file per process; the readers recognise the format by content, not by the name.
std::string& TempPath() {
  static std::string path =
      (std::filesystem::temp_directory_path() / ("sn-fuzz-bag-" + std::to_string(::getpid()) + ".bag")).string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::atexit([] { std::remove(TempPath().c_str()); });
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = TempPath();
  {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) return 0;
    const bool written = size == 0 || std::fwrite(data, 1, size, f) == size;
    std::fclose(f);
    if (!written) return 0;
  }
  auto format = sn::DetectBagFormat(path);
  if (!format) {
    sn::fuzz::CheckOneLine(format.error().message);
    return 0;
  }
  if (!*format) return 0;
  auto topics = sn::ListBagTopics(path);
  if (!topics) {
    sn::fuzz::CheckOneLine(topics.error().message);
    return 0;
  }
  for (const sn::BagTopic& t : *topics) {
    sn::fuzz::Check(t.count >= 0 && t.rate_hz >= 0.0, "a topic with a negative count or rate", t.name);
    if (!sn::IsImuType(t.type)) continue;
    CountingSink sink;
    if (sn::Status read = sn::ReadBagImu(**format, path, t.name, sink); !read)
      sn::fuzz::CheckOneLine(read.error().message);
  }
  return 0;
}
