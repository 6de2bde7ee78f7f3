// The sensor_msgs/msg/Imu fixtures of tests/data/ros2 (bytes written by
// @foxglove/rosmsg2-serialization, inputs in manifest.txt; README.md there), and
// a sink that keeps what a bag reader hands on, for the ROS 2 reader tests.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "lib/bag/imu_message.h"
#include "lib/error.h"

namespace sn::test {

inline std::string Ros2DataDir() { return std::string(SN_SOURCE_DIR) + "/tests/data/ros2"; }

struct ImuFixture {
  std::string name;
  std::int32_t sec = 0;
  std::uint32_t nanosec = 0;
  std::string frame_id;
  // Wire order: orientation[4], orientation_covariance[9], angular_velocity[3],
  // angular_velocity_covariance[9], linear_acceleration[3], linear_acceleration_covariance[9].
  std::array<double, 37> values{};
  std::vector<std::uint8_t> bytes;

  double orientation(int i) const { return values[i]; }
  double angular_velocity(int i) const { return values[13 + i]; }
  double angular_velocity_cov0() const { return values[16]; }
  double linear_acceleration(int i) const { return values[25 + i]; }
  double linear_acceleration_cov0() const { return values[28]; }
  std::int64_t stamp_ns() const { return std::int64_t{sec} * 1'000'000'000 + nanosec; }
};

inline std::vector<std::uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in) << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// Every fixture of manifest.txt with its bytes, in the manifest's order.
inline std::vector<ImuFixture> LoadImuFixtures() {
  std::vector<ImuFixture> out;
  std::ifstream manifest(Ros2DataDir() + "/manifest.txt");
  EXPECT_TRUE(manifest) << "tests/data/ros2/manifest.txt";
  std::string line;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    ImuFixture f;
    long long sec = 0, nanosec = 0;
    fields >> f.name >> sec >> nanosec >> f.frame_id;
    f.sec = static_cast<std::int32_t>(sec);
    f.nanosec = static_cast<std::uint32_t>(nanosec);
    if (f.frame_id == "-") f.frame_id.clear();
    for (double& v : f.values) {
      std::string text;
      fields >> text;
      // strtod, not a stream: it reads subnormals (5e-324) and "-0" exactly.
      v = std::strtod(text.c_str(), nullptr);
    }
    EXPECT_FALSE(fields.fail()) << line;
    f.bytes = ReadBytes(Ros2DataDir() + "/" + f.name + ".cdr");
    out.push_back(std::move(f));
  }
  EXPECT_GE(out.size(), 13u);
  return out;
}

inline const ImuFixture& FixtureNamed(const std::vector<ImuFixture>& all, const std::string& name) {
  for (const ImuFixture& f : all)
    if (f.name == name) return f;
  ADD_FAILURE() << "no fixture " << name;
  return all.front();
}

/// Same double, bit for bit (so -0 differs from 0).
inline bool SameBits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// What a reader handed on, with frame_id copied (it is valid during Add only).
struct ReceivedImu {
  ImuMessage message;
  std::string frame_id;
};

class CollectingSink final : public ImuMessageSink {
 public:
  Status Add(const ImuMessage& message) override {
    if (fail_at_ >= 0 && static_cast<long long>(received.size()) == fail_at_)
      return InputError("sink refuses message " + std::to_string(fail_at_));
    received.push_back({message, std::string(message.frame_id)});
    return {};
  }
  /// Makes the sink fail on its message `index` (from 0).
  void FailAt(long long index) { fail_at_ = index; }
  std::vector<ReceivedImu> received;

 private:
  long long fail_at_ = -1;
};

/// The decoded fields of `got` are those of fixture `want`.
inline void ExpectImuEquals(const ImuFixture& want, const ImuMessage& got, std::string_view got_frame) {
  EXPECT_EQ(got.header_stamp_ns, want.stamp_ns()) << want.name;
  EXPECT_EQ(got_frame, want.frame_id) << want.name;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(SameBits(got.angular_velocity[i], want.angular_velocity(i)))
        << want.name << " angular_velocity[" << i << "] " << got.angular_velocity[i] << " vs "
        << want.angular_velocity(i);
    EXPECT_TRUE(SameBits(got.linear_acceleration[i], want.linear_acceleration(i)))
        << want.name << " linear_acceleration[" << i << "] " << got.linear_acceleration[i] << " vs "
        << want.linear_acceleration(i);
  }
  EXPECT_EQ(got.has_angular_velocity, want.angular_velocity_cov0() != -1.0) << want.name;
  EXPECT_EQ(got.has_linear_acceleration, want.linear_acceleration_cov0() != -1.0) << want.name;
}

}  // namespace sn::test
