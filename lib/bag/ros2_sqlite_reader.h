// ROS 2 bags in the sqlite3 storage (`.db3`, rosbag2_storage_default_plugins):
// tables `topics` (id, name, type, serialization_format) and `messages`
// (topic_id, timestamp, data), data in CDR.
#pragma once

#include <string>
#include <vector>

#include "lib/bag/imu_message.h"
#include "lib/error.h"

namespace sn {

/// Every topic with type, count and rate (from the message timestamps), sorted by name.
Expected<std::vector<BagTopic>> ListRos2SqliteTopics(const std::string& path);

/// Streams the messages of `topic` (sensor_msgs/msg/Imu, CDR) in timestamp
/// order. The input errors of ReadRos1Imu, plus a serialization format other
/// than cdr.
Status ReadRos2SqliteImu(const std::string& path, const std::string& topic, ImuMessageSink& sink);

}  // namespace sn
