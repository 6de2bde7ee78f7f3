// Writes the messages of one sensor_msgs/Imu topic as a recording
// (docs/formats.md, Recordings from ROS bags), streaming in blocks of rows:
// /gyro (N x 3, rad/s, axes x y z), /accel (N x 3, m/s^2), /time (N, seconds
// from the first stamp; no units, so it is never taken for a signal). A field
// the messages mark absent (covariance[0] = -1) is not written.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lib/bag/bag_import.h"
#include "lib/bag/imu_message.h"
#include "lib/error.h"
#include "lib/recording_writer.h"

namespace sn {

class ImuRecordingSink final : public ImuMessageSink {
 public:
  /// `input` and `topic` are written as root attributes (source, ros_topic);
  /// `stamps` chooses which stamp becomes /time.
  ImuRecordingSink(std::string input, std::string output, bool overwrite, std::string topic, StampSource stamps);

  /// The first message opens the output (so a bag without messages never
  /// creates a file). Input errors: a stamp not after the previous one (the
  /// message number and both stamps), a field that stops or starts being
  /// present midway, a non-finite value, a message without gyro and accel.
  Status Add(const ImuMessage& message) override;

  long long messages() const { return messages_; }

  /// Writes what is buffered, the attributes (frame_id, time origin) and
  /// renames the file onto the output.
  Status Commit();

 private:
  Status Open(const ImuMessage& first);
  Status Flush();

  std::string input_, output_, topic_;
  bool overwrite_;
  StampSource stamps_;
  std::optional<RecordingWriter> writer_;
  int gyro_id_ = -1, accel_id_ = -1, time_id_ = -1;
  bool gyro_ = false, accel_ = false;
  std::string frame_id_;
  std::int64_t origin_ns_ = 0, previous_ns_ = 0;
  long long messages_ = 0, written_ = 0;
  std::vector<double> gyro_rows_, accel_rows_, times_;
};

}  // namespace sn
