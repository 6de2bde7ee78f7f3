// DecodeCdrImu on messages written by an independent serializer
// (tests/data/ros2, @foxglove/rosmsg2-serialization, little-endian) and on
// big-endian messages built here by hand, since that serializer writes only
// little-endian.
#include "lib/bag/cdr_imu.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <set>

#include "tests/bag/ros2_fixtures.h"

namespace sn {
namespace {

using test::ImuFixture;

// Plain CDR by hand, per CORBA 3.0 15.3 (each primitive aligned to its size,
// strings as unsigned long length counting the NUL, then the bytes and the NUL)
// and DDS-XTYPES 1.3 7.4.1.1 / 7.6.3.1.2 (4-byte encapsulation header
// {0x00, 0x00} big-endian or {0x00, 0x01} little-endian plus 2 option bytes;
// alignment counted from the end of that header).
class HandCdr {
 public:
  explicit HandCdr(bool little) : little_(little) {
    bytes_ = {0x00, static_cast<std::uint8_t>(little ? 0x01 : 0x00), 0x00, 0x00};
  }
  void U32(std::uint32_t v) { Put(v, 4); }
  void F64(double v) { Put(std::bit_cast<std::uint64_t>(v), 8); }
  void Str(std::string_view s) {
    U32(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void Put(std::uint64_t v, std::size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t shift = 8 * (little_ ? i : n - 1 - i);
      bytes_.push_back(static_cast<std::uint8_t>(v >> shift));
    }
  }
  bool little_;
  std::vector<std::uint8_t> bytes_;
};

// sensor_msgs/msg/Imu of the fixture's inputs, by hand.
std::vector<std::uint8_t> HandImu(const ImuFixture& f, bool little) {
  HandCdr w(little);
  w.U32(static_cast<std::uint32_t>(f.sec));
  w.U32(f.nanosec);
  w.Str(f.frame_id);
  for (double v : f.values) w.F64(v);
  return w.bytes();
}

Status Decode(const std::vector<std::uint8_t>& bytes, ImuMessage& out) { return DecodeCdrImu(bytes, out); }

TEST(CdrImu, DecodesEveryFixtureFieldByField) {
  const auto fixtures = test::LoadImuFixtures();
  for (const ImuFixture& f : fixtures) {
    ImuMessage m;
    m.receive_stamp_ns = 77;
    ASSERT_TRUE(Decode(f.bytes, m)) << f.name << ": " << Decode(f.bytes, m).error().message;
    test::ExpectImuEquals(f, m, m.frame_id);
    EXPECT_EQ(m.receive_stamp_ns, 77) << "the decoder sets header stamps only";
    // frame_id points into the message bytes (valid as long as they are).
    if (!f.frame_id.empty()) {
      EXPECT_GE(reinterpret_cast<const std::uint8_t*>(m.frame_id.data()), f.bytes.data());
      EXPECT_LT(reinterpret_cast<const std::uint8_t*>(m.frame_id.data()), f.bytes.data() + f.bytes.size());
    }
  }
}

TEST(CdrImu, FixturesCoverEveryPaddingBeforeTheOrientation) {
  // Body offset after the frame_id: 12 (stamp, length) + len + 1; the padding
  // to 8 then takes every value 0..7 over frame_id lengths 0..8.
  std::set<std::size_t> paddings;
  for (const ImuFixture& f : test::LoadImuFixtures()) {
    if (f.name.rfind("imu_frame_len", 0) != 0) continue;
    const std::size_t end = 12 + f.frame_id.size() + 1;
    paddings.insert((8 - end % 8) % 8);
    EXPECT_EQ(f.bytes.size(), 4 + (end + 7) / 8 * 8 + 37 * 8) << f.name;
  }
  EXPECT_EQ(paddings.size(), 8u);
}

TEST(CdrImu, HandWriterReproducesTheIndependentBytes) {
  // The hand writer used for big-endian below gives, for little-endian, the
  // very bytes of the independent serializer: it follows the same layout.
  for (const ImuFixture& f : test::LoadImuFixtures()) EXPECT_EQ(HandImu(f, true), f.bytes) << f.name;
}

TEST(CdrImu, DecodesBigEndianBuiltByHand) {
  for (const ImuFixture& f : test::LoadImuFixtures()) {
    const auto be = HandImu(f, false);
    ASSERT_EQ(be[1], 0x00);
    ImuMessage m;
    const Status ok = Decode(be, m);
    ASSERT_TRUE(ok) << f.name << ": " << ok.error().message;
    test::ExpectImuEquals(f, m, m.frame_id);
  }
  // One value spelt out: float64 1.0 is 3f f0 00 .. 00 in big-endian.
  HandCdr w(false);
  w.U32(1);
  w.U32(2);
  w.Str("");
  for (int i = 0; i < 37; ++i) w.F64(i == 13 ? 1.0 : 0.0);
  const auto& b = w.bytes();
  ASSERT_EQ(b.size(), 4u + 16u + 37u * 8u);
  EXPECT_EQ(b[4 + 16 + 13 * 8], 0x3f);
  EXPECT_EQ(b[4 + 16 + 13 * 8 + 1], 0xf0);
  ImuMessage m;
  ASSERT_TRUE(Decode(b, m));
  EXPECT_EQ(m.angular_velocity[0], 1.0);
  EXPECT_EQ(m.header_stamp_ns, 1'000'000'002);
}

TEST(CdrImu, EveryTruncationIsAnErrorNamingAField) {
  for (const ImuFixture& f : test::LoadImuFixtures()) {
    for (const bool little : {true, false}) {
      const auto full = little ? f.bytes : HandImu(f, false);
      for (std::size_t n = 0; n < full.size(); ++n) {
        // A copy of exactly n bytes, so ASan sees a read past the end.
        const std::vector<std::uint8_t> cut(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(n));
        ImuMessage m;
        const Status ok = Decode(cut, m);
        ASSERT_FALSE(ok) << f.name << " cut at " << n;
        const std::string& why = ok.error().message;
        EXPECT_EQ(ok.error().code, ErrorCode::kInput);
        EXPECT_TRUE(why.find("header") != std::string::npos || why.find("orientation") != std::string::npos ||
                    why.find("angular_velocity") != std::string::npos ||
                    why.find("linear_acceleration") != std::string::npos ||
                    why.find("encapsulation") != std::string::npos)
            << f.name << " cut at " << n << ": " << why;
      }
    }
  }
  const auto fixtures = test::LoadImuFixtures();
  const auto& f = test::FixtureNamed(fixtures, "imu_typical");
  ImuMessage m;
  auto last = std::vector<std::uint8_t>(f.bytes.begin(), f.bytes.end() - 1);
  EXPECT_NE(Decode(last, m).error().message.find("linear_acceleration_covariance"), std::string::npos);
  auto in_frame = std::vector<std::uint8_t>(f.bytes.begin(), f.bytes.begin() + 4 + 12 + 3);
  EXPECT_NE(Decode(in_frame, m).error().message.find("header.frame_id"), std::string::npos);
  auto in_nanosec = std::vector<std::uint8_t>(f.bytes.begin(), f.bytes.begin() + 10);
  EXPECT_NE(Decode(in_nanosec, m).error().message.find("header.stamp.nanosec"), std::string::npos);
}

TEST(CdrImu, RefusesOtherEncapsulations) {
  const auto fixtures = test::LoadImuFixtures();
  const auto& f = test::FixtureNamed(fixtures, "imu_typical");
  // PL_CDR_BE, PL_CDR_LE, XCDR2 plain LE, RTPS plain CDR2 LE (DDS-XTYPES 1.3 Table 60).
  for (const auto& id :
       std::vector<std::array<std::uint8_t, 2>>{{0x00, 0x02}, {0x00, 0x03}, {0x00, 0x11}, {0x00, 0x07}, {0x01, 0x01}}) {
    auto bytes = f.bytes;
    bytes[0] = id[0];
    bytes[1] = id[1];
    ImuMessage m;
    const Status ok = Decode(bytes, m);
    ASSERT_FALSE(ok);
    EXPECT_NE(ok.error().message.find("encapsulation"), std::string::npos) << ok.error().message;
  }
}

TEST(CdrImu, FrameIdErrors) {
  const auto fixtures = test::LoadImuFixtures();
  const auto& f = test::FixtureNamed(fixtures, "imu_typical");
  ASSERT_EQ(f.frame_id, "imu_link");
  // Body offset 8: length 9 ("imu_link" + NUL), bytes at 12..20, NUL at 20.
  constexpr std::size_t kLength = 4 + 8, kNul = 4 + 12 + 8;
  ASSERT_EQ(f.bytes[kLength], 9);
  ASSERT_EQ(f.bytes[kNul], 0);
  ImuMessage m;
  {
    auto bytes = f.bytes;
    bytes[kNul] = 'X';
    const Status ok = Decode(bytes, m);
    ASSERT_FALSE(ok);
    EXPECT_NE(ok.error().message.find("header.frame_id"), std::string::npos);
    EXPECT_NE(ok.error().message.find("NUL"), std::string::npos) << ok.error().message;
  }
  {
    auto bytes = f.bytes;
    bytes[4 + 12 + 3] = 0;  // "imu\0ink"
    const Status ok = Decode(bytes, m);
    ASSERT_FALSE(ok);
    EXPECT_NE(ok.error().message.find("NUL inside"), std::string::npos) << ok.error().message;
  }
  for (const std::uint32_t length : {0u, 0xffffffffu, 0x80000000u, 400u}) {
    auto bytes = f.bytes;
    std::memcpy(&bytes[kLength], &length, 4);  // little-endian machine, little-endian message
    const Status ok = Decode(bytes, m);
    ASSERT_FALSE(ok) << length;
    EXPECT_NE(ok.error().message.find("header.frame_id"), std::string::npos) << ok.error().message;
  }
}

TEST(CdrImu, TrailingBytes) {
  const auto fixtures = test::LoadImuFixtures();
  const auto& f = test::FixtureNamed(fixtures, "imu_frame_len3");
  ImuMessage m;
  for (std::size_t extra = 1; extra < 8; ++extra) {
    auto bytes = f.bytes;
    bytes.resize(bytes.size() + extra, 0);
    EXPECT_TRUE(Decode(bytes, m)) << extra << " bytes of padding";
  }
  auto bytes = f.bytes;
  bytes.resize(bytes.size() + 8, 0);
  const Status ok = Decode(bytes, m);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("after linear_acceleration_covariance"), std::string::npos) << ok.error().message;
}

TEST(CdrImu, EmptyInput) {
  ImuMessage m;
  const Status ok = DecodeCdrImu({}, m);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("encapsulation header"), std::string::npos);
}

}  // namespace
}  // namespace sn
