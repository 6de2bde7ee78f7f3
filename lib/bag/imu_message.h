// One sensor_msgs/Imu message as every bag reader hands it on (ROS 1:
// sensor_msgs/Imu; ROS 2: sensor_msgs/msg/Imu). REP-103 fixes the units:
// angular velocity in rad/s, linear acceleration in m/s^2. The orientation and
// the covariances are not kept: only whether a field is present, which
// sensor_msgs/Imu marks with -1 in element 0 of that field's covariance.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "lib/error.h"

namespace sn {

struct ImuMessage {
  std::int64_t header_stamp_ns = 0;             ///< header.stamp (sec * 1e9 + nanosec): when the sensor sampled
  std::int64_t receive_stamp_ns = 0;            ///< the bag's record time: when the recorder received it
  std::string_view frame_id;                    ///< header.frame_id; valid during the Add call only
  std::array<double, 3> angular_velocity{};     ///< rad/s (REP-103)
  std::array<double, 3> linear_acceleration{};  ///< m/s^2 (REP-103)
  bool has_angular_velocity = true;             ///< false when angular_velocity_covariance[0] == -1
  bool has_linear_acceleration = true;          ///< false when linear_acceleration_covariance[0] == -1
};

/// Receives the messages of one topic in the bag's storage order.
class ImuMessageSink {
 public:
  virtual ~ImuMessageSink() = default;
  virtual Status Add(const ImuMessage& message) = 0;
};

/// One topic of a bag, for `import --list`.
struct BagTopic {
  std::string name;     ///< "/imu0"
  std::string type;     ///< "sensor_msgs/Imu" (ROS 1) or "sensor_msgs/msg/Imu" (ROS 2)
  long long count = 0;  ///< messages
  /// (count - 1) over the span of the record times [Hz]; 0 with fewer than two messages.
  double rate_hz = 0.0;
};

/// True for the Imu type names of ROS 1 and ROS 2.
inline bool IsImuType(std::string_view type) { return type == "sensor_msgs/Imu" || type == "sensor_msgs/msg/Imu"; }

}  // namespace sn
