#include "lib/bag/bag_import.h"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "lib/atomic_file.h"
#include "lib/bag/imu_recording_sink.h"
#include "lib/bag/mcap_bag_reader.h"
#include "lib/bag/ros1_bag_reader.h"
#include "lib/bag/ros2_sqlite_reader.h"
#include "lib/message_text.h"
#include "lib/text_file.h"

namespace sn {
namespace {

namespace fs = std::filesystem;

// Leading bytes of each storage: the ROS 1 bag format 2.0 version line, the
// SQLite database header string, the MCAP magic (MCAP specification, "Magic").
constexpr std::string_view kRos1Magic = "#ROSBAG V2.0\n";
constexpr std::string_view kRos1AnyVersion = "#ROSBAG V";
constexpr std::string_view kSqliteMagic{"SQLite format 3\0", 16};
constexpr std::string_view kMcapMagic = "\x89MCAP0\r\n";

constexpr std::size_t kHeadBytes = 16;

// The format told by a file's first kHeadBytes bytes (fewer for a short file).
Expected<std::optional<BagFormat>> FormatOfHead(std::string_view got, const std::string& path) {
  if (got.starts_with(kRos1Magic)) return BagFormat::kRos1;
  if (got.starts_with(kRos1AnyVersion))
    return InputError(EscapeControl(path) + ": a ROS 1 bag of format " +
                      Quote(got.substr(kRos1AnyVersion.size(), got.find('\n') - kRos1AnyVersion.size())) +
                      "; only format 2.0 (ROS Groovy and later) is read (rosbag reindex/fix can convert it)");
  if (got.starts_with(kSqliteMagic)) return BagFormat::kRos2Sqlite;
  if (got.starts_with(kMcapMagic)) return BagFormat::kMcap;
  return std::optional<BagFormat>{};
}

Expected<std::optional<BagFormat>> DetectFileFormat(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InputError(EscapeControl(path) + ": cannot open");
  std::array<char, kHeadBytes> head{};
  in.read(head.data(), head.size());
  return FormatOfHead(std::string_view(head.data(), static_cast<std::size_t>(in.gcount())), path);
}

// A stream that gives `prefix` (bytes already read from `rest`) and then the
// rest of `rest`: a pipe's first bytes, read to tell its format, are not lost.
class PrefixedBuffer final : public std::streambuf {
 public:
  PrefixedBuffer(std::string prefix, std::streambuf* rest) : prefix_(std::move(prefix)), rest_(rest) {
    setg(prefix_.data(), prefix_.data(), prefix_.data() + prefix_.size());
  }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    const std::streamsize n = rest_->sgetn(block_.data(), static_cast<std::streamsize>(block_.size()));
    if (n <= 0) return traits_type::eof();
    setg(block_.data(), block_.data(), block_.data() + n);
    return traits_type::to_int_type(*gptr());
  }

 private:
  std::string prefix_;
  std::streambuf* rest_;
  std::array<char, 1 << 16> block_{};
};

bool IsStorageFile(const fs::path& p) { return p.extension() == ".db3" || p.extension() == ".mcap"; }

// The storage file a bag folder's metadata.yaml names. Bags of format version
// 1 to 3 name their files with the folder in front, later ones without it: the
// file is taken by its last component, in the folder, as rosbag2 reads both.
Expected<std::string> StorageFileFromMetadata(const std::string& folder, const fs::path& metadata) {
  const std::string where = EscapeControl(metadata.string());
  auto text = ReadTextFile(metadata, kMaxSmallTextBytes, "bag metadata");
  if (!text) return std::unexpected(text.error());
  std::vector<std::string> names;
  try {
    const YAML::Node files = YAML::Load(*text)["rosbag2_bagfile_information"]["relative_file_paths"];
    if (!files || !files.IsSequence())
      return InputError(where +
                        ": no rosbag2_bagfile_information.relative_file_paths list (not a ROS 2 bag's metadata)");
    for (const YAML::Node& f : files) names.push_back(f.as<std::string>());
  } catch (const YAML::Exception& e) {
    return InputError(where + ": not a ROS 2 bag's metadata (" + EscapeControl(e.what()) + ")");
  }
  if (names.empty()) return InputError(where + ": names no storage file (relative_file_paths is empty)");
  if (names.size() > 1)
    return InputError(EscapeControl(folder) + ": a split bag of " + std::to_string(names.size()) + " storage files (" +
                      Quote(names.front()) + ", ...); import them one at a time");
  const fs::path name = fs::path(names.front()).filename();
  const fs::path file = fs::path(folder) / name;
  std::error_code ec;
  if (name.empty() || !fs::is_regular_file(file, ec))
    return InputError(where + ": names the storage file " + Quote(names.front()) + ", which is not in the folder");
  return file.string();
}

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
  // A ROS 2 bag folder: metadata.yaml, when there is one, names the storage
  // files (rosbag2_bagfile_information.relative_file_paths); a folder without
  // it is read by the one storage file it holds.
  const fs::path metadata = fs::path(path) / "metadata.yaml";
  if (fs::exists(metadata, ec)) return StorageFileFromMetadata(path, metadata);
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

ImportInput::ImportInput(ImportInput&&) noexcept = default;
ImportInput::~ImportInput() = default;

Expected<ImportInput> ImportInput::Open(const std::string& path, const fs::path& spool_parent) {
  ImportInput in;
  in.name_ = in.path_ = path;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::is_fifo(status) && !fs::is_character_file(status) && !fs::is_socket(status)) {
    auto format = DetectBagFormat(path);
    if (!format) return std::unexpected(format.error());
    in.format_ = *format;
    return in;
  }
  auto file = std::make_unique<std::ifstream>(path, std::ios::binary);
  if (!*file) return InputError(EscapeControl(path) + ": cannot open");
  std::string head(kHeadBytes, '\0');
  file->read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(file->gcount()));
  auto format = FormatOfHead(head, path);
  if (!format) return std::unexpected(format.error());
  in.format_ = *format;
  if (!*format) {
    in.prefixed_ = std::make_unique<PrefixedBuffer>(std::move(head), file->rdbuf());
    in.stream_ = std::make_unique<std::istream>(in.prefixed_.get());
    in.file_ = std::move(file);
    return in;
  }
  auto spool = TemporaryFolder::Create(spool_parent, "import-spool");
  if (!spool) return std::unexpected(spool.error());
  const fs::path copy = spool->path() / "bag";
  std::ofstream out(copy, std::ios::binary);
  out.write(head.data(), static_cast<std::streamsize>(head.size()));
  std::vector<char> block(1 << 20);
  while (out && *file) {
    file->read(block.data(), static_cast<std::streamsize>(block.size()));
    out.write(block.data(), file->gcount());
  }
  if (file->bad()) return InputError(EscapeControl(path) + ": read failed");
  out.close();
  if (!out)
    return InputError(EscapeControl(spool_parent.string()) + ": cannot copy the piped bag there (" +
                      std::strerror(errno) + "); give the bag as a file");
  in.spool_.emplace(std::move(*spool));
  in.path_ = copy.string();
  return in;
}

Error ImportInput::Named(Error error) const {
  if (!spool_) return error;
  const std::string from = EscapeControl(path_), to = EscapeControl(name_);
  for (std::size_t at = error.message.find(from); at != std::string::npos;
       at = error.message.find(from, at + to.size()))
    error.message.replace(at, from.size(), to);
  return error;
}

Status ImportBag(const std::string& input, const std::string& output, bool overwrite, const BagImportOptions& options) {
  const Ros1StructureMemo checked_once;  // the topics are listed, then one is read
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
  ImuRecordingSink sink(options.source.empty() ? *file : options.source, output, overwrite, topic, options.stamps);
  if (Status read = ReadBagImu(**format, *file, topic, sink); !read) return read;
  return sink.Commit();
}

}  // namespace sn
