#include "lib/bag/bag_import.h"

#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "lib/atomic_file.h"
#include "lib/bag/imu_recording_sink.h"
#include "lib/bag/mcap_bag_reader.h"
#include "lib/bag/ros1_bag_reader.h"
#include "lib/bag/ros2_sqlite_reader.h"
#include "lib/message_text.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

// Leading bytes of each storage: the ROS 1 bag format 2.0 version line, the
// SQLite database header string, the MCAP magic (MCAP specification, "Magic").
constexpr std::string_view kRos1Magic = "#ROSBAG V2.0\n";
constexpr std::string_view kRos1AnyVersion = "#ROSBAG V";
constexpr std::string_view kSqliteMagic{"SQLite format 3\0", 16};
constexpr std::string_view kMcapMagic = "\x89MCAP0\r\n";

Expected<std::optional<BagFormat>> DetectFileFormat(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InputError(EscapeControl(path) + ": cannot open");
  std::array<char, 16> head{};
  in.read(head.data(), head.size());
  const std::string_view got(head.data(), static_cast<std::size_t>(in.gcount()));
  if (got.starts_with(kRos1Magic)) return BagFormat::kRos1;
  if (got.starts_with(kRos1AnyVersion))
    return InputError(EscapeControl(path) + ": a ROS 1 bag of format " +
                      Quote(got.substr(kRos1AnyVersion.size(), got.find('\n') - kRos1AnyVersion.size())) +
                      "; only format 2.0 (ROS Groovy and later) is read (rosbag reindex/fix can convert it)");
  if (got.starts_with(kSqliteMagic)) return BagFormat::kRos2Sqlite;
  if (got.starts_with(kMcapMagic)) return BagFormat::kMcap;
  return std::optional<BagFormat>{};
}

bool IsStorageFile(const fs::path& p) { return p.extension() == ".db3" || p.extension() == ".mcap"; }

}  // namespace

const char* BagFormatName(BagFormat format) {
  switch (format) {
    case BagFormat::kRos1:
      return "ROS 1 bag";
    case BagFormat::kRos2Sqlite:
      return "ROS 2 bag (sqlite3)";
    case BagFormat::kMcap:
      return "ROS 2 bag (MCAP)";
  }
  return "bag";
}

Expected<std::string> BagStorageFile(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  // A ROS 2 bag folder: metadata.yaml beside one storage file per split.
  std::vector<fs::path> storage;
  for (fs::directory_iterator it(path, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && IsStorageFile(it->path())) storage.push_back(it->path());
  if (ec) return InputError(EscapeControl(path) + ": cannot list the folder: " + ec.message());
  if (storage.empty())
    return InputError(EscapeControl(path) +
                      ": a folder without a .db3 or .mcap file (a ROS 2 bag folder holds "
                      "metadata.yaml and its storage file)");
  if (storage.size() > 1) {
    std::sort(storage.begin(), storage.end());
    return InputError(EscapeControl(path) + ": a split bag of " + std::to_string(storage.size()) + " storage files (" +
                      Quote(storage.front().filename().string()) + ", ...); import them one at a time");
  }
  return storage.front().string();
}

Expected<std::optional<BagFormat>> DetectBagFormat(const std::string& path) {
  auto file = BagStorageFile(path);
  if (!file) return std::unexpected(file.error());
  auto format = DetectFileFormat(*file);
  if (!format) return std::unexpected(format.error());
  std::error_code ec;
  if (!*format && fs::is_directory(path, ec))
    return InputError(EscapeControl(*file) + ": neither a sqlite3 nor an MCAP file (by its first bytes)");
  return format;
}

Expected<std::vector<BagTopic>> ListBagTopics(const std::string& path) {
  auto file = BagStorageFile(path);
  if (!file) return std::unexpected(file.error());
  auto format = DetectFileFormat(*file);
  if (!format) return std::unexpected(format.error());
  if (!*format)
    return InputError(EscapeControl(*file) +
                      ": not a ROS bag (neither ROS 1 format 2.0, sqlite3 nor MCAP by its "
                      "first bytes)");
  switch (**format) {
    case BagFormat::kRos1:
      return ListRos1Topics(*file);
    case BagFormat::kRos2Sqlite:
      return ListRos2SqliteTopics(*file);
    case BagFormat::kMcap:
      return ListMcapTopics(*file);
  }
  return InputError(EscapeControl(*file) + ": unknown bag format");
}

Status ReadBagImu(BagFormat format, const std::string& storage_file, const std::string& topic, ImuMessageSink& sink) {
  switch (format) {
    case BagFormat::kRos1:
      return ReadRos1Imu(storage_file, topic, sink);
    case BagFormat::kRos2Sqlite:
      return ReadRos2SqliteImu(storage_file, topic, sink);
    case BagFormat::kMcap:
      return ReadMcapImu(storage_file, topic, sink);
  }
  return InputError(EscapeControl(storage_file) + ": unknown bag format");
}

Status ImportBag(const std::string& input, const std::string& output, bool overwrite, const BagImportOptions& options) {
  auto file = BagStorageFile(input);
  if (!file) return std::unexpected(file.error());
  // Before reading a message: an empty name, an existing file, the bag itself.
  if (auto ok = CheckOutputPath(output, overwrite, {*file}); !ok) return ok;
  auto format = DetectFileFormat(*file);
  if (!format) return std::unexpected(format.error());
  if (!*format) return InputError(EscapeControl(*file) + ": not a ROS bag");
  std::string topic = options.topic;
  if (topic.empty()) {
    auto topics = ListBagTopics(*file);
    if (!topics) return std::unexpected(topics.error());
    std::vector<std::string> imu;
    for (const BagTopic& t : *topics)
      if (IsImuType(t.type)) imu.push_back(t.name);
    if (imu.empty())
      return InputError(EscapeControl(*file) +
                        ": no sensor_msgs/Imu topic in the bag (import --list shows its topics)");
    if (imu.size() > 1) {
      std::string names;
      for (std::size_t i = 0; i < imu.size() && i < 8; ++i) names += (i ? ", " : "") + Quote(imu[i]);
      return InputError(EscapeControl(*file) + ": " + std::to_string(imu.size()) + " sensor_msgs/Imu topics (" + names +
                        (imu.size() > 8 ? ", ..." : "") + "); choose one with --topic");
    }
    topic = imu.front();
  }
  ImuRecordingSink sink(*file, output, overwrite, topic, options.stamps);
  if (Status read = ReadBagImu(**format, *file, topic, sink); !read) return read;
  return sink.Commit();
}

}  // namespace sn
