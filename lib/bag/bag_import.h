// `sensornoise import` for robot recordings: ROS 1 bags, ROS 2 bags (sqlite3
// `.db3` or MCAP, a file or the bag folder with its metadata.yaml), one
// sensor_msgs/Imu topic to a recording of the contract's layout
// (docs/formats.md, Recordings from ROS bags): /gyro (N x 3, rad/s), /accel
// (N x 3, m/s^2) and /time (N, seconds from the first stamp) beside them.
#pragma once

#include <filesystem>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/bag/imu_message.h"
#include "lib/error.h"
#include "lib/temporary_folder.h"

namespace sn {

enum class BagFormat { kRos1, kRos2Sqlite, kMcap };
const char* BagFormatName(BagFormat format);

/// The bag format of `path` from its leading bytes ("#ROSBAG V2.0", "SQLite
/// format 3", the MCAP magic), or of the one storage file a ROS 2 bag folder
/// holds; nullopt when `path` is none of these (a text log, say). Input error
/// for a folder without exactly one storage file.
Expected<std::optional<BagFormat>> DetectBagFormat(const std::string& path);

/// The storage file of a bag given as a file or as a ROS 2 bag folder (the
/// one its metadata.yaml names, else the one .db3 or .mcap file it holds).
Expected<std::string> BagStorageFile(const std::string& path);

/// Every topic of the bag, sorted by name.
Expected<std::vector<BagTopic>> ListBagTopics(const std::string& path);

/// Streams the messages of `topic` of a bag storage file of `format` to
/// `sink` through that format's reader (the errors of ReadRos1Imu and its twins).
Status ReadBagImu(BagFormat format, const std::string& storage_file, const std::string& topic, ImuMessageSink& sink);

enum class StampSource {
  kHeader,   ///< header.stamp: the sensor's sampling time (the default)
  kReceive,  ///< the bag's record time: when the message reached the recorder
};

struct BagImportOptions {
  /// The sensor_msgs/Imu topic; "" = the bag's only Imu topic (an input error
  /// naming them when there are several, or none).
  std::string topic;
  StampSource stamps = StampSource::kHeader;
  /// The name of the input written as the recording's source; "" = `input`.
  std::string source;
};

/// Imports one Imu topic, streaming (memory stays at a block of rows whatever
/// the bag's size), written under a temporary name and renamed onto `output`
/// at the end (an existing output is replaced only when `overwrite`). Input
/// errors, one line each: not a bag, a truncated or corrupt bag, unknown
/// compression, no such topic, a topic of another type, an empty topic,
/// stamps that go backwards (the message index; --stamp receive may help),
/// a field that stops or starts being present midway.
Status ImportBag(const std::string& input, const std::string& output, bool overwrite, const BagImportOptions& options);

/// An import input opened once. A file or a folder is read in place, by its
/// path. A pipe, FIFO or character device (`<(zcat log.csv.gz)`, /dev/stdin)
/// can be read only once, from its first byte: its leading bytes tell the
/// format, a text log is then parsed from the same stream, and a bag (whose
/// readers seek) is first copied whole into a private temporary folder under
/// `spool_parent`, removed with the ImportInput.
class ImportInput {
 public:
  static Expected<ImportInput> Open(const std::string& path, const std::filesystem::path& spool_parent);
  ImportInput(ImportInput&&) noexcept;
  ImportInput& operator=(ImportInput&&) = delete;
  ~ImportInput();

  /// The bag format, or nullopt for a text log.
  [[nodiscard]] const std::optional<BagFormat>& format() const { return format_; }
  /// The path to read: the input itself, or a piped bag's copy.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// Whether path() is a piped bag's temporary copy.
  [[nodiscard]] bool copied() const { return spool_.has_value(); }
  /// A piped text log from its first byte; nullptr for a file (read by path()).
  [[nodiscard]] std::istream* stream() { return stream_.get(); }
  /// `error` naming the input as the user gave it, not its temporary copy.
  [[nodiscard]] Error Named(Error error) const;

 private:
  ImportInput() = default;
  std::string name_, path_;
  std::optional<BagFormat> format_;
  std::optional<TemporaryFolder> spool_;
  std::unique_ptr<std::istream> file_;
  std::unique_ptr<std::streambuf> prefixed_;
  std::unique_ptr<std::istream> stream_;
};

}  // namespace sn
