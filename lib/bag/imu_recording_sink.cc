#include "lib/bag/imu_recording_sink.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>

#include "lib/message_text.h"

namespace sn {
namespace {

// Rows held before they go to the file: 3 x 2 x 8 + 8 bytes a row, ~3.5 MiB.
constexpr std::size_t kBlockRows = std::size_t{1} << 16;

std::string Seconds(std::int64_t ns) {
  const bool negative = ns < 0;
  const auto magnitude = negative ? -static_cast<unsigned long long>(ns) : static_cast<unsigned long long>(ns);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%s%llu.%09llu s", negative ? "-" : "", magnitude / 1000000000ULL,
                magnitude % 1000000000ULL);
  return buf;
}

bool Finite(const std::array<double, 3>& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

ImuRecordingSink::ImuRecordingSink(std::string input, std::string output, bool overwrite, std::string topic,
                                   StampSource stamps)
    : input_(std::move(input)),
      output_(std::move(output)),
      topic_(std::move(topic)),
      overwrite_(overwrite),
      stamps_(stamps) {}

Status ImuRecordingSink::Open(const ImuMessage& first) {
  gyro_ = first.has_angular_velocity;
  accel_ = first.has_linear_acceleration;
  if (!gyro_ && !accel_)
    return InputError(EscapeControl(input_) + ": topic " + Quote(topic_) +
                      ": the first message marks both angular_velocity and linear_acceleration absent "
                      "(covariance[0] = -1): nothing to import");
  auto writer = RecordingWriter::Create(output_, overwrite_, {input_});
  if (!writer) return std::unexpected(writer.error());
  writer_.emplace(std::move(*writer));
  const std::vector<std::string> axes{"x", "y", "z"};
  // REP-103: sensor_msgs/Imu carries rad/s and m/s^2.
  if (gyro_) {
    auto id = writer_->AddSignal("/gyro", 0, axes, "rad/s");
    if (!id) return std::unexpected(id.error());
    gyro_id_ = *id;
  }
  if (accel_) {
    auto id = writer_->AddSignal("/accel", 0, axes, "m/s^2");
    if (!id) return std::unexpected(id.error());
    accel_id_ = *id;
  }
  auto id = writer_->AddSignal("/time", 0, {"t"}, "", true);
  if (!id) return std::unexpected(id.error());
  time_id_ = *id;
  frame_id_ = std::string(first.frame_id);
  return {};
}

Status ImuRecordingSink::Add(const ImuMessage& m) {
  const std::int64_t stamp = stamps_ == StampSource::kHeader ? m.header_stamp_ns : m.receive_stamp_ns;
  const std::string where =
      EscapeControl(input_) + ": topic " + Quote(topic_) + ", message " + std::to_string(messages_ + 1);
  if (messages_ == 0) {
    if (auto ok = Open(m); !ok) return ok;
    origin_ns_ = stamp;
  } else {
    if (m.has_angular_velocity != gyro_ || m.has_linear_acceleration != accel_)
      return InputError(where + ": " + (m.has_angular_velocity != gyro_ ? "angular_velocity" : "linear_acceleration") +
                        (((m.has_angular_velocity != gyro_) ? m.has_angular_velocity : m.has_linear_acceleration)
                             ? " is present, absent in the first message"
                             : " is marked absent (covariance[0] = -1), present in the first message"));
    if (stamp <= previous_ns_)
      return InputError(where + ": " + (stamps_ == StampSource::kHeader ? "header.stamp " : "record time ") +
                        Seconds(stamp) + " is not after the previous " + Seconds(previous_ns_) +
                        (stamps_ == StampSource::kHeader ? " (--stamp receive takes the record times instead)" : ""));
  }
  if ((gyro_ && !Finite(m.angular_velocity)) || (accel_ && !Finite(m.linear_acceleration)))
    return InputError(where + ": a non-finite angular_velocity or linear_acceleration value");
  previous_ns_ = stamp;
  ++messages_;
  if (gyro_) gyro_rows_.insert(gyro_rows_.end(), m.angular_velocity.begin(), m.angular_velocity.end());
  if (accel_) accel_rows_.insert(accel_rows_.end(), m.linear_acceleration.begin(), m.linear_acceleration.end());
  // Seconds from the first stamp: exact to the nanosecond in int64, and far
  // from the 2^53 ns (104 days) where a double would start to round. Divided
  // by 1e9, not multiplied by 1e-9 (which no double holds exactly): IEEE 754
  // division of two exact operands rounds once, to the nearest double, as
  // docs/formats.md promises.
  // stamp >= origin, but their int64 difference can overflow for hostile
  // stamps (INT64_MAX - INT64_MIN): taken in uint64, where it fits.
  times_.push_back(static_cast<double>(static_cast<std::uint64_t>(stamp) - static_cast<std::uint64_t>(origin_ns_)) /
                   1e9);
  if (times_.size() >= kBlockRows) return Flush();
  return {};
}

Status ImuRecordingSink::Flush() {
  if (times_.empty()) return {};
  if (gyro_)
    if (auto ok = writer_->WriteRows(gyro_id_, written_, gyro_rows_); !ok) return ok;
  if (accel_)
    if (auto ok = writer_->WriteRows(accel_id_, written_, accel_rows_); !ok) return ok;
  if (auto ok = writer_->WriteRows(time_id_, written_, times_); !ok) return ok;
  written_ += static_cast<long long>(times_.size());
  gyro_rows_.clear();
  accel_rows_.clear();
  times_.clear();
  return {};
}

Status ImuRecordingSink::Commit() {
  if (!writer_) return InputError(EscapeControl(input_) + ": topic " + Quote(topic_) + " has no messages");
  if (auto ok = Flush(); !ok) return ok;
  for (const auto& [name, value] : {std::pair<const char*, std::string>{"source", input_},
                                    {"ros_topic", topic_},
                                    {"frame_id", frame_id_},
                                    {"time_source", stamps_ == StampSource::kHeader ? "header.stamp" : "record time"},
                                    {"time_origin_ns", std::to_string(origin_ns_)}})
    if (auto ok = writer_->SetAttribute("/", name, value); !ok) return ok;
  return writer_->Commit();
}

}  // namespace sn
