// ROS 2 bags in MCAP (the default storage since ROS 2 Iron), through the
// vendored official MCAP C++ library (third_party/mcap): channels with
// message encoding "cdr" and schema "sensor_msgs/msg/Imu".
#pragma once

#include <string>
#include <vector>

#include "lib/bag/imu_message.h"
#include "lib/error.h"

namespace sn {

/// Every channel's topic with schema name, count and rate, sorted by name.
Expected<std::vector<BagTopic>> ListMcapTopics(const std::string& path);

/// Streams the messages of `topic` in log-time order. The input errors of
/// ReadRos1Imu, plus a message encoding other than cdr and an unknown chunk
/// compression.
Status ReadMcapImu(const std::string& path, const std::string& topic, ImuMessageSink& sink);

}  // namespace sn
