// `sensornoise import` for robot recordings: ROS 1 bags, ROS 2 bags (sqlite3
// `.db3` or MCAP, a file or the bag folder with its metadata.yaml), one
// sensor_msgs/Imu topic to a recording of the contract's layout
// (docs/formats.md, Recordings from ROS bags): /gyro (N x 3, rad/s), /accel
// (N x 3, m/s^2) and /time (N, seconds from the first stamp) beside them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/bag/imu_message.h"
#include "lib/error.h"

namespace sn {

enum class BagFormat { kRos1, kRos2Sqlite, kMcap };
const char* BagFormatName(BagFormat format);

/// The bag format of `path` from its leading bytes ("#ROSBAG V2.0", "SQLite
/// format 3", the MCAP magic), or of the one storage file a ROS 2 bag folder
/// holds; nullopt when `path` is none of these (a text log, say). Input error
/// for a folder without exactly one storage file.
Expected<std::optional<BagFormat>> DetectBagFormat(const std::string& path);

/// The storage file of a bag given as a file or as a ROS 2 bag folder.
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
};

/// Imports one Imu topic, streaming (memory stays at a block of rows whatever
/// the bag's size), written under a temporary name and renamed onto `output`
/// at the end (an existing output is replaced only when `overwrite`). Input
/// errors, one line each: not a bag, a truncated or corrupt bag, unknown
/// compression, no such topic, a topic of another type, an empty topic,
/// stamps that go backwards (the message index; --stamp receive may help),
/// a field that stops or starts being present midway.
Status ImportBag(const std::string& input, const std::string& output, bool overwrite, const BagImportOptions& options);

}  // namespace sn
