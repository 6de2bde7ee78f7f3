// The ROS 1 bag reader (lib/bag/ros1_bag_reader.h) on bags this test writes
// with rosbag::Bag itself (uncompressed, BZ2 and LZ4 chunks, several chunks
// each): the topic list from the index, the stamps, values, frame_id and
// covariance flags of every message, and bad inputs (truncated anywhere, an
// unknown chunk compression, a topic of another type or definition, a missing
// topic, no index, an unknown encryptor plugin, a file that is no bag), none
// of which may print.
//
// Truncation: the index of a format 2.0 bag (connection and chunk-info
// records) is the file's tail and the file header points at it, so every
// strict prefix of a bag lacks part of the index. The reader's contract for a
// truncated bag is therefore an input error, never a shorter read.
#include "lib/bag/ros1_bag_reader.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <bzlib.h>
#include <console_bridge/console.h>
#include <rosbag/bag.h>
#include <roslz4/lz4s.h>
#include <std_msgs/String.h>

#include "lib/bag/ros1_message_types.h"

namespace sn {
namespace {

namespace fs = std::filesystem;
using String = std_msgs::String_<ros1::RebindAllocator<void>>;

// What one message of a written topic holds, as the test wrote it.
struct Written {
  std::uint32_t header_sec = 0, header_nsec = 0;
  std::uint32_t record_sec = 0, record_nsec = 0;
  std::string frame_id;
  std::array<double, 3> gyro{}, accel{};
  bool has_gyro = true, has_accel = true;
};

// What the reader hands on, with frame_id copied (its view ends with Add).
struct Got {
  std::int64_t header_ns = 0, receive_ns = 0;
  std::string frame_id;
  std::array<double, 3> gyro{}, accel{};
  bool has_gyro = false, has_accel = false;
};

class Collect final : public ImuMessageSink {
 public:
  Status Add(const ImuMessage& m) override {
    got.push_back(Got{m.header_stamp_ns, m.receive_stamp_ns, std::string(m.frame_id), m.angular_velocity,
                      m.linear_acceleration, m.has_angular_velocity, m.has_linear_acceleration});
    return {};
  }
  std::vector<Got> got;
};

ros1::Imu ToImu(const Written& w) {
  ros1::Imu m;
  m.header.stamp.sec = w.header_sec;
  m.header.stamp.nsec = w.header_nsec;
  m.header.frame_id = w.frame_id.c_str();
  m.angular_velocity.x = w.gyro[0];
  m.angular_velocity.y = w.gyro[1];
  m.angular_velocity.z = w.gyro[2];
  m.linear_acceleration.x = w.accel[0];
  m.linear_acceleration.y = w.accel[1];
  m.linear_acceleration.z = w.accel[2];
  m.orientation_covariance[0] = -1;  // no orientation, as most IMU drivers
  m.angular_velocity_covariance[0] = w.has_gyro ? 1e-6 : -1;
  m.linear_acceleration_covariance[0] = w.has_accel ? 2e-4 : -1;
  return m;
}

// n messages at 200 Hz of record time from 1700000000.25 s; header stamps 3 ms
// earlier with their own jitter, so header and record times differ.
std::vector<Written> MakeTopic(int n, const std::string& frame_id, bool has_accel, double scale) {
  std::vector<Written> out;
  for (int i = 0; i < n; ++i) {
    Written w;
    const std::uint64_t record_ns = 1'700'000'000'250'000'000ULL + 5'000'000ULL * static_cast<std::uint64_t>(i);
    const std::uint64_t header_ns = record_ns - 3'000'000ULL + static_cast<std::uint64_t>((i * 7919) % 1000);
    w.record_sec = static_cast<std::uint32_t>(record_ns / 1'000'000'000ULL);
    w.record_nsec = static_cast<std::uint32_t>(record_ns % 1'000'000'000ULL);
    w.header_sec = static_cast<std::uint32_t>(header_ns / 1'000'000'000ULL);
    w.header_nsec = static_cast<std::uint32_t>(header_ns % 1'000'000'000ULL);
    w.frame_id = frame_id;
    w.gyro = {scale * 0.001 * i, -scale * 0.5, scale * (1.0 + i)};
    w.accel = {scale * 0.01, 9.80665 - 0.001 * i, -scale * i};
    w.has_accel = has_accel;
    out.push_back(w);
  }
  return out;
}

std::int64_t Ns(std::uint32_t sec, std::uint32_t nsec) { return static_cast<std::int64_t>(sec) * 1'000'000'000 + nsec; }

double RateOf(const std::vector<Written>& topic) {
  const Written& a = topic.front();
  const Written& b = topic.back();
  return static_cast<double>(topic.size() - 1) /
         (static_cast<double>(Ns(b.record_sec, b.record_nsec) - Ns(a.record_sec, a.record_nsec)) * 1e-9);
}

std::vector<char> ReadBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void WriteBytes(const fs::path& p, const std::vector<char>& bytes, std::size_t size) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(size));
}

// Every occurrence of `needle` in `bytes`.
std::vector<std::size_t> Find(const std::vector<char>& bytes, std::string_view needle) {
  std::vector<std::size_t> at;
  auto it = bytes.begin();
  while ((it = std::search(it, bytes.end(), needle.begin(), needle.end())) != bytes.end()) {
    at.push_back(static_cast<std::size_t>(it - bytes.begin()));
    ++it;
  }
  return at;
}

// The error is the input class, one line, and names the file.
void ExpectInputError(const Error& e, const fs::path& file) {
  EXPECT_EQ(e.code, ErrorCode::kInput) << e.message;
  EXPECT_EQ(e.message.find('\n'), std::string::npos) << e.message;
  EXPECT_EQ(e.message.rfind(file.string() + ": ", 0), 0u) << e.message;
}

class Ros1BagTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "sn-ros1-bag-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // A bag with /imu0 (40 messages), /imu1 (3 messages, no accelerometer) and
  // /status (std_msgs/String), in chunks of about 1 KiB so that there are many.
  fs::path WriteStandardBag(const std::string& name, rosbag::CompressionType compression) {
    const fs::path p = dir_ / name;
    imu0_ = MakeTopic(40, "imu_link", true, 1.0);
    imu1_ = MakeTopic(3, "base/imu", false, -2.0);
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    bag.setCompression(compression);
    bag.setChunkThreshold(1024);
    for (std::size_t i = 0; i < imu0_.size(); ++i) {
      const Written& w = imu0_[i];
      bag.write("/imu0", ros::Time(w.record_sec, w.record_nsec), ToImu(w));
      if (i < imu1_.size()) {
        const Written& v = imu1_[i];
        bag.write("/imu1", ros::Time(v.record_sec, v.record_nsec + 1000), ToImu(v));
        imu1_[i].record_nsec += 1000;
        String s;
        s.data = "ok";
        bag.write("/status", ros::Time(v.record_sec, v.record_nsec + 2000), s);
      }
    }
    bag.close();
    return p;
  }

  // A connection header as a second publisher (or a foreign recorder) sends it.
  static boost::shared_ptr<ros::M_string> ConnectionHeader(const std::string& callerid, const std::string& type,
                                                           const std::string& md5sum) {
    auto h = boost::make_shared<ros::M_string>();
    (*h)["callerid"] = callerid;
    (*h)["type"] = type;
    (*h)["md5sum"] = md5sum;
    (*h)["message_definition"] = ros::message_traits::Definition<ros1::Imu>::value();
    return h;
  }

  static void ExpectMessages(const std::vector<Got>& got, const std::vector<Written>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
      SCOPED_TRACE("message " + std::to_string(i));
      EXPECT_EQ(got[i].header_ns, Ns(want[i].header_sec, want[i].header_nsec));
      EXPECT_EQ(got[i].receive_ns, Ns(want[i].record_sec, want[i].record_nsec));
      EXPECT_EQ(got[i].frame_id, want[i].frame_id);
      EXPECT_EQ(got[i].gyro, want[i].gyro);
      EXPECT_EQ(got[i].accel, want[i].accel);
      EXPECT_EQ(got[i].has_gyro, want[i].has_gyro);
      EXPECT_EQ(got[i].has_accel, want[i].has_accel);
    }
  }

  fs::path dir_;
  std::vector<Written> imu0_, imu1_;
};

struct CompressionCase {
  const char* name;
  rosbag::CompressionType type;
  const char* field;  // the chunk header's compression= value (format 2.0, "Chunk")
};
void PrintTo(const CompressionCase& c, std::ostream* os) { *os << c.name; }

class Ros1BagCompressionTest : public Ros1BagTest, public ::testing::WithParamInterface<CompressionCase> {};

TEST_P(Ros1BagCompressionTest, ListsTopicsFromTheIndex) {
  const fs::path p = WriteStandardBag("a.bag", GetParam().type);
  ASSERT_GT(Find(ReadBytes(p), std::string("compression=") + GetParam().field).size(), 3u)
      << "the bag should have several chunks of this compression";
  auto topics = ListRos1Topics(p.string());
  ASSERT_TRUE(topics) << topics.error().message;
  ASSERT_EQ(topics->size(), 3u);
  EXPECT_EQ((*topics)[0].name, "/imu0");
  EXPECT_EQ((*topics)[0].type, "sensor_msgs/Imu");
  EXPECT_EQ((*topics)[0].count, 40);
  EXPECT_NEAR((*topics)[0].rate_hz, RateOf(imu0_), 1e-9);
  EXPECT_NEAR((*topics)[0].rate_hz, 200.0, 1e-6);
  EXPECT_EQ((*topics)[1].name, "/imu1");
  EXPECT_EQ((*topics)[1].type, "sensor_msgs/Imu");
  EXPECT_EQ((*topics)[1].count, 3);
  EXPECT_NEAR((*topics)[1].rate_hz, RateOf(imu1_), 1e-9);
  EXPECT_EQ((*topics)[2].name, "/status");
  EXPECT_EQ((*topics)[2].type, "std_msgs/String");
  EXPECT_EQ((*topics)[2].count, 3);
}

TEST_P(Ros1BagCompressionTest, ReadsEveryMessageOfTheTopic) {
  const fs::path p = WriteStandardBag("a.bag", GetParam().type);
  Collect imu0, imu1;
  ASSERT_TRUE(ReadRos1Imu(p.string(), "/imu0", imu0));
  ExpectMessages(imu0.got, imu0_);
  auto read = ReadRos1Imu(p.string(), "/imu1", imu1);
  ASSERT_TRUE(read) << read.error().message;
  ExpectMessages(imu1.got, imu1_);
  for (const Got& g : imu1.got) {
    EXPECT_TRUE(g.has_gyro);
    EXPECT_FALSE(g.has_accel);  // linear_acceleration_covariance[0] == -1
  }
}

TEST_P(Ros1BagCompressionTest, TruncatedAnywhereIsAnInputError) {
  const fs::path p = dir_ / "small.bag";
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    bag.setCompression(GetParam().type);
    bag.setChunkThreshold(256);  // a chunk for each message
    for (const Written& w : MakeTopic(2, "imu", true, 1.0))
      bag.write("/imu0", ros::Time(w.record_sec, w.record_nsec), ToImu(w));
  }
  const std::vector<char> bytes = ReadBytes(p);
  const fs::path cut = dir_ / "cut.bag";
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  // Every cut in the first 256 bytes (version line, file header record) and
  // in the last 480 (the chunk-info records and the end of the index's
  // connection records), every 53rd byte elsewhere (a prime stride, so the
  // cuts fall at every offset of the 4-byte length fields): opening a Bag
  // costs milliseconds, as its pluginlib ClassLoader scans for encryptor
  // plugins, and most of the file is the header's padding and the message
  // definition text of each connection record.
  ASSERT_GT(bytes.size(), 1024u);
  const std::size_t tail = bytes.size() - 480;
  int cuts = 0;
  for (std::size_t size = 0; size < bytes.size(); size += (size >= 256 && size < tail) ? 53 : 1) {
    WriteBytes(cut, bytes, size);
    Collect sink;
    auto read = ReadRos1Imu(cut.string(), "/imu0", sink);
    ASSERT_FALSE(read) << "cut at " << size << " of " << bytes.size() << " read " << sink.got.size();
    ExpectInputError(read.error(), cut);
    if (++cuts % 4 == 0) {  // the listing opens the bag the same way
      auto list = ListRos1Topics(cut.string());
      ASSERT_FALSE(list) << "cut at " << size;
      ExpectInputError(list.error(), cut);
    }
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  WriteBytes(cut, bytes, bytes.size());  // the whole file reads: the cuts were the cause
  Collect sink;
  ASSERT_TRUE(ReadRos1Imu(cut.string(), "/imu0", sink));
  EXPECT_EQ(sink.got.size(), 2u);
}

TEST_P(Ros1BagCompressionTest, UnknownChunkCompressionIsAnInputErrorNamingIt) {
  const fs::path p = WriteStandardBag("a.bag", GetParam().type);
  std::vector<char> bytes = ReadBytes(p);
  const std::string field = std::string("compression=") + GetParam().field;
  const std::vector<std::size_t> at = Find(bytes, field);
  ASSERT_FALSE(at.empty());
  // Same length, so every record keeps its size: "\x01" + "zz..." shows that
  // the name reaches the message escaped.
  const std::string unknown = "\x01" + std::string(std::string_view(GetParam().field).size() - 1, 'z');
  for (std::size_t a : at) std::copy(unknown.begin(), unknown.end(), bytes.begin() + static_cast<long>(a + 12));
  WriteBytes(p, bytes, bytes.size());
  // The structure check (ros1_bag_structure.h) sees every chunk header: the
  // listing is refused too, before librosbag opens the file.
  auto topics = ListRos1Topics(p.string());
  ASSERT_FALSE(topics);
  EXPECT_NE(topics.error().message.find("unknown compression"), std::string::npos) << topics.error().message;
  Collect sink;
  testing::internal::CaptureStderr();
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
  EXPECT_NE(read.error().message.find("unknown compression '\\x01" + unknown.substr(1) + "'"), std::string::npos)
      << read.error().message;
  EXPECT_TRUE(sink.got.empty());
}

// The records inside a chunk, in a bag written by rosbag::Bag: the last
// chunk's data decompressed (bz2 or roslz4, as librosbag reads them), changed
// by `edit`, compressed again, and the file rewritten around it (the chunk's
// data length, and the bag header's index_pos, which points past it).
class Ros1CompressedChunkTest : public Ros1BagCompressionTest {
 protected:
  static std::uint32_t U32(const std::vector<char>& b, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
    return v;
  }
  static void Put32(std::vector<char>& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xff);
  }

  std::string Decompress(std::vector<char> in, std::uint32_t size) const {
    std::string out(size, '\0');
    unsigned int n = size;
    const auto in_size = static_cast<unsigned int>(in.size());
    const int rc = std::string_view(GetParam().field) == "bz2"
                       ? BZ2_bzBuffToBuffDecompress(out.data(), &n, in.data(), in_size, 0, 0)
                       : roslz4_buffToBuffDecompress(in.data(), in_size, out.data(), &n);
    EXPECT_EQ(rc, 0);
    EXPECT_EQ(n, size);
    return out;
  }
  std::vector<char> Compress(std::string in) const {
    std::vector<char> out(in.size() * 2 + 1024);
    unsigned int n = static_cast<unsigned int>(out.size());
    const auto in_size = static_cast<unsigned int>(in.size());
    const int rc = std::string_view(GetParam().field) == "bz2"
                       ? BZ2_bzBuffToBuffCompress(out.data(), &n, in.data(), in_size, 9, 0, 0)
                       : roslz4_buffToBuffCompress(in.data(), in_size, out.data(), &n, 6);
    EXPECT_EQ(rc, 0);
    out.resize(n);
    return out;
  }

  template <typename Edit>
  void RewriteLastChunk(const fs::path& p, Edit edit) {
    const std::vector<char> bytes = ReadBytes(p);
    // Top-level records from the version line: <header_len><header><data_len><data>.
    std::size_t at = 13, last_chunk = 0;
    while (at + 8 <= bytes.size()) {
      const std::uint32_t header_len = U32(bytes, at);
      const std::string header(bytes.begin() + static_cast<long>(at + 4),
                               bytes.begin() + static_cast<long>(at + 4 + header_len));
      if (header.find(std::string("op=\x05", 4)) != std::string::npos) last_chunk = at;
      at += 4 + header_len + 4 + U32(bytes, at + 4 + header_len);
    }
    ASSERT_GT(last_chunk, 0u) << "no chunk";
    const std::uint32_t header_len = U32(bytes, last_chunk);
    const std::size_t data_len_at = last_chunk + 4 + header_len, data_at = data_len_at + 4;
    const std::uint32_t data_len = U32(bytes, data_len_at);
    const std::vector<std::size_t> size_field = Find(
        std::vector<char>(bytes.begin() + static_cast<long>(last_chunk), bytes.begin() + static_cast<long>(data_at)),
        "size=");
    ASSERT_EQ(size_field.size(), 1u);
    const std::uint32_t size = U32(bytes, last_chunk + size_field[0] + 5);
    std::string records = Decompress(std::vector<char>(bytes.begin() + static_cast<long>(data_at),
                                                       bytes.begin() + static_cast<long>(data_at + data_len)),
                                     size);
    edit(records);
    const std::vector<char> packed = Compress(records);
    std::vector<char> out(bytes.begin(), bytes.begin() + static_cast<long>(data_at));
    Put32(out, data_len_at, static_cast<std::uint32_t>(packed.size()));
    out.insert(out.end(), packed.begin(), packed.end());
    out.insert(out.end(), bytes.begin() + static_cast<long>(data_at + data_len), bytes.end());
    const std::vector<std::size_t> index_pos = Find(out, "index_pos=");
    ASSERT_EQ(index_pos.size(), 1u);
    const std::size_t ip = index_pos[0] + 10;
    const std::uint64_t moved =
        U32(out, ip) + (static_cast<std::uint64_t>(U32(out, ip + 4)) << 32) + packed.size() - data_len;
    Put32(out, ip, static_cast<std::uint32_t>(moved));
    Put32(out, ip + 4, static_cast<std::uint32_t>(moved >> 32));
    WriteBytes(p, out, out.size());
  }
};

TEST_P(Ros1CompressedChunkTest, ARecordRunningPastItsChunkIsRefusedInsideACompressedChunk) {
  const fs::path p = WriteStandardBag("a.bag", GetParam().type);
  // Rewritten as it was, the bag reads: the rewriting itself is sound.
  RewriteLastChunk(p, [](std::string&) {});
  {
    Collect sink;
    ASSERT_TRUE(ReadRos1Imu(p.string(), "/imu0", sink));
    EXPECT_EQ(sink.got.size(), imu0_.size());
  }
  // The first record's data length made longer than its chunk: librosbag
  // would read past the buffer it decompressed the chunk into.
  RewriteLastChunk(p, [](std::string& records) {
    const std::uint32_t header_len = U32(std::vector<char>(records.begin(), records.end()), 0);
    std::vector<char> b(records.begin(), records.end());
    Put32(b, 4 + header_len, 5000000);
    records.assign(b.begin(), b.end());
  });
  auto list = ListRos1Topics(p.string());
  ASSERT_FALSE(list);
  ExpectInputError(list.error(), p);
  EXPECT_NE(list.error().message.find("a record's data runs past its chunk (byte "), std::string::npos)
      << list.error().message;
  EXPECT_NE(list.error().message.find("of the decompressed chunk at byte "), std::string::npos) << list.error().message;
  Collect sink;
  EXPECT_FALSE(ReadRos1Imu(p.string(), "/imu0", sink));
  EXPECT_TRUE(sink.got.empty());
}

TEST_P(Ros1CompressedChunkTest, AChunkThatDecompressesToAnotherSizeIsRefused) {
  const fs::path p = WriteStandardBag("a.bag", GetParam().type);
  RewriteLastChunk(p, [](std::string& records) { records += std::string(64, '\0'); });
  auto list = ListRos1Topics(p.string());
  ASSERT_FALSE(list);
  ExpectInputError(list.error(), p);
  EXPECT_NE(list.error().message.find("bytes decompressed, its size says"), std::string::npos) << list.error().message;
}

INSTANTIATE_TEST_SUITE_P(Chunks, Ros1CompressedChunkTest,
                         ::testing::Values(CompressionCase{"bz2", rosbag::compression::BZ2, "bz2"},
                                           CompressionCase{"lz4", rosbag::compression::LZ4, "lz4"}),
                         [](const auto& info) { return std::string(info.param.name); });

INSTANTIATE_TEST_SUITE_P(Chunks, Ros1BagCompressionTest,
                         ::testing::Values(CompressionCase{"none", rosbag::compression::Uncompressed, "none"},
                                           CompressionCase{"bz2", rosbag::compression::BZ2, "bz2"},
                                           CompressionCase{"lz4", rosbag::compression::LZ4, "lz4"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_F(Ros1BagTest, ConnectionsOfOneTopicAreOneTopic) {
  // Two publishers on /imu0: two connections (rosbag keys them by their
  // connection header), whose messages interleave in record time.
  const fs::path p = dir_ / "two.bag";
  std::vector<Written> want = MakeTopic(10, "imu", true, 1.0);
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    const std::string md5 = ros::message_traits::MD5Sum<ros1::Imu>::value();
    auto a = ConnectionHeader("/driver_a", "sensor_msgs/Imu", md5);
    auto b = ConnectionHeader("/driver_b", "sensor_msgs/Imu", md5);
    for (std::size_t i = 0; i < want.size(); ++i) {
      want[i].frame_id = i % 2 ? "b" : "a";
      bag.write("/imu0", ros::Time(want[i].record_sec, want[i].record_nsec), ToImu(want[i]), i % 2 ? b : a);
    }
  }
  auto topics = ListRos1Topics(p.string());
  ASSERT_TRUE(topics) << topics.error().message;
  ASSERT_EQ(topics->size(), 1u);
  EXPECT_EQ((*topics)[0].name, "/imu0");
  EXPECT_EQ((*topics)[0].type, "sensor_msgs/Imu");
  EXPECT_EQ((*topics)[0].count, 10);
  EXPECT_NEAR((*topics)[0].rate_hz, RateOf(want), 1e-9);
  Collect sink;
  ASSERT_TRUE(ReadRos1Imu(p.string(), "/imu0", sink));
  ExpectMessages(sink.got, want);
}

TEST_F(Ros1BagTest, OneMessageHasNoRate) {
  const fs::path p = dir_ / "one.bag";
  const std::vector<Written> one = MakeTopic(1, "imu", true, 1.0);
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    bag.write("/imu0", ros::Time(one[0].record_sec, one[0].record_nsec), ToImu(one[0]));
  }
  auto topics = ListRos1Topics(p.string());
  ASSERT_TRUE(topics) << topics.error().message;
  ASSERT_EQ(topics->size(), 1u);
  EXPECT_EQ((*topics)[0].count, 1);
  EXPECT_EQ((*topics)[0].rate_hz, 0.0);
}

// An empty bag as rosbag::Bag closes it (no connection, no chunk, its index
// of no records at the end of the file) is an empty bag, not a corrupt one.
TEST_F(Ros1BagTest, AnEmptyBagFromTheOfficialWriterIsEmptyNotCorrupt) {
  const fs::path p = dir_ / "empty.bag";
  { rosbag::Bag bag(p.string(), rosbag::bagmode::Write); }
  auto topics = ListRos1Topics(p.string());
  ASSERT_TRUE(topics) << topics.error().message;
  EXPECT_TRUE(topics->empty());
}

TEST_F(Ros1BagTest, TheSinksErrorIsPassedOnUnchanged) {
  const fs::path p = WriteStandardBag("a.bag", rosbag::compression::LZ4);
  class StopAtThird final : public ImuMessageSink {
   public:
    Status Add(const ImuMessage&) override {
      if (++calls == 3) return std::unexpected(Error{ErrorCode::kNumerical, "sink: full"});
      return {};
    }
    int calls = 0;
  } sink;
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().code, ErrorCode::kNumerical);
  EXPECT_EQ(read.error().message, "sink: full");
  EXPECT_EQ(sink.calls, 3);
}

TEST_F(Ros1BagTest, MissingTopicNamesTheImuTopics) {
  const fs::path p = WriteStandardBag("a.bag", rosbag::compression::Uncompressed);
  Collect sink;
  auto read = ReadRos1Imu(p.string(), "/imu9", sink);
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
  EXPECT_NE(read.error().message.find("'/imu9'"), std::string::npos) << read.error().message;
  EXPECT_NE(read.error().message.find("'/imu0', '/imu1'"), std::string::npos) << read.error().message;
  EXPECT_EQ(read.error().message.find("/status"), std::string::npos) << read.error().message;
}

TEST_F(Ros1BagTest, MissingTopicInABagWithoutImu) {
  const fs::path p = dir_ / "text.bag";
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    String s;
    s.data = "hello";
    bag.write("/chatter", ros::Time(10, 0), s);
  }
  Collect sink;
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
  EXPECT_NE(read.error().message.find("no sensor_msgs/Imu topic"), std::string::npos) << read.error().message;
}

TEST_F(Ros1BagTest, TopicOfAnotherTypeNamesTheType) {
  const fs::path p = dir_ / "string.bag";
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    String s;
    s.data = "not an imu";
    bag.write("/imu0", ros::Time(10, 0), s);
    bag.write("/imu0", ros::Time(10, 5), s);
  }
  auto topics = ListRos1Topics(p.string());
  ASSERT_TRUE(topics) << topics.error().message;
  ASSERT_EQ(topics->size(), 1u);
  EXPECT_EQ((*topics)[0].type, "std_msgs/String");
  Collect sink;
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
  EXPECT_NE(read.error().message.find("'std_msgs/String'"), std::string::npos) << read.error().message;
  EXPECT_TRUE(sink.got.empty());
}

TEST_F(Ros1BagTest, ImuOfAnotherDefinitionDoesNotDeserialise) {
  // The type name is sensor_msgs/Imu, but the md5sum of the definition the
  // recorder had is not ours: rosbag's instantiate returns null.
  const fs::path p = dir_ / "md5.bag";
  const std::vector<Written> w = MakeTopic(2, "imu", true, 1.0);
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    auto h = ConnectionHeader("/old", "sensor_msgs/Imu", "0123456789abcdef0123456789abcdef");
    for (const Written& m : w) bag.write("/imu0", ros::Time(m.record_sec, m.record_nsec), ToImu(m), h);
  }
  Collect sink;
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
  EXPECT_NE(read.error().message.find("message 0 "), std::string::npos) << read.error().message;
  EXPECT_NE(read.error().message.find("'0123456789abcdef0123456789abcdef'"), std::string::npos) << read.error().message;
}

TEST_F(Ros1BagTest, ShortImuRecordDoesNotDeserialise) {
  // A connection that claims sensor_msgs/Imu with its md5sum but whose
  // records hold a std_msgs/String: deserialisation runs off the record.
  const fs::path p = dir_ / "short.bag";
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    auto h = ConnectionHeader("/liar", "sensor_msgs/Imu", ros::message_traits::MD5Sum<ros1::Imu>::value());
    const std::vector<Written> w = MakeTopic(1, "imu", true, 1.0);
    bag.write("/imu0", ros::Time(w[0].record_sec, w[0].record_nsec), ToImu(w[0]), h);
    String s;
    s.data = "short";
    bag.write("/imu0", ros::Time(w[0].record_sec + 1, 0), s, h);
  }
  Collect sink;
  testing::internal::CaptureStderr();
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
  EXPECT_NE(read.error().message.find("message 1 "), std::string::npos) << read.error().message;
  EXPECT_NE(read.error().message.find("does not deserialise"), std::string::npos) << read.error().message;
  EXPECT_EQ(sink.got.size(), 1u);  // the first, whole message was handed on
}

TEST_F(Ros1BagTest, FilesThatAreNoBagAreInputErrors) {
  const fs::path text = dir_ / "notes.bag";
  std::ofstream(text) << "time,gx,gy,gz\n0,1,2,3\n";
  const fs::path empty = dir_ / "empty.bag";
  std::ofstream{empty};
  const fs::path header_only = dir_ / "header.bag";
  std::ofstream(header_only) << "#ROSBAG V2.0\n";
  const fs::path missing = dir_ / "missing.bag";
  const fs::path folder = dir_;
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  for (const fs::path& p : {text, empty, header_only, missing, folder}) {
    SCOPED_TRACE(p.string());
    auto list = ListRos1Topics(p.string());
    ASSERT_FALSE(list);
    ExpectInputError(list.error(), p);
    Collect sink;
    auto read = ReadRos1Imu(p.string(), "/imu0", sink);
    ASSERT_FALSE(read);
    ExpectInputError(read.error(), p);
  }
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST_F(Ros1BagTest, AnEncryptorPluginThatDoesNotExistIsAnInputError) {
  // A file header may name an encryptor plugin (rosbag 1.15, "encryptor="),
  // which Bag::open loads through pluginlib; a name that is none throws
  // pluginlib's exception (a std::exception, not a BagException).
  const fs::path p = WriteStandardBag("a.bag", rosbag::compression::Uncompressed);
  std::vector<char> bytes = ReadBytes(p);
  // The file header record after the 13-byte version line: header length,
  // header fields (each a 4-byte length and "name=value"), data length, then
  // the padding that fills it to 4096 bytes. The field is appended to the
  // header and as many padding bytes are dropped, so no offset moves.
  auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
    return v;
  };
  auto put32 = [](std::vector<char>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
  };
  const std::string field = "encryptor=sn_test/NoSuchEncryptor";
  const std::size_t header_len = u32(13);
  const std::size_t data_len = u32(13 + 4 + header_len);
  ASSERT_GT(data_len, field.size() + 4);
  std::vector<char> out(bytes.begin(), bytes.begin() + 13);
  put32(out, static_cast<std::uint32_t>(header_len + 4 + field.size()));
  out.insert(out.end(), bytes.begin() + 17, bytes.begin() + static_cast<long>(17 + header_len));
  put32(out, static_cast<std::uint32_t>(field.size()));
  out.insert(out.end(), field.begin(), field.end());
  put32(out, static_cast<std::uint32_t>(data_len - 4 - field.size()));
  out.insert(out.end(), bytes.begin() + static_cast<long>(17 + header_len + 4 + 4 + field.size()), bytes.end());
  ASSERT_EQ(out.size(), bytes.size());
  WriteBytes(p, out, out.size());
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  auto list = ListRos1Topics(p.string());
  Collect sink;
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  ASSERT_FALSE(list);
  ExpectInputError(list.error(), p);
  EXPECT_NE(list.error().message.find("sn_test/NoSuchEncryptor"), std::string::npos) << list.error().message;
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
}

// What librosbag does not check, and would read past its buffers on
// (ros1_bag_structure.h), is refused before it opens the file: a header field
// longer than its header, a record longer than the file, a chunk info that
// points at no chunk, an index entry outside its chunk.
TEST_F(Ros1BagTest, TheStructureCheckRefusesLengthsAndOffsetsLibrosbagTrusts) {
  const fs::path p = WriteStandardBag("a.bag", rosbag::compression::Uncompressed);
  const std::vector<char> good = ReadBytes(p);
  auto patched = [&](std::size_t at, std::uint32_t value) {
    std::vector<char> bytes = good;
    for (int i = 0; i < 4; ++i) bytes[at + static_cast<std::size_t>(i)] = static_cast<char>((value >> (8 * i)) & 0xff);
    WriteBytes(p, bytes, bytes.size());
  };
  auto expect_refused = [&](const std::string& words) {
    auto list = ListRos1Topics(p.string());
    ASSERT_FALSE(list);
    ExpectInputError(list.error(), p);
    EXPECT_NE(list.error().message.find(words), std::string::npos) << list.error().message;
    Collect sink;
    auto read = ReadRos1Imu(p.string(), "/imu0", sink);
    ASSERT_FALSE(read);
    EXPECT_TRUE(sink.got.empty());
  };
  // The bag header's first field ("index_pos=" + 8 bytes is 18 bytes long): its
  // length word sits 4 bytes before the name.
  const std::vector<std::size_t> index_pos = Find(good, "index_pos=");
  ASSERT_EQ(index_pos.size(), 1u);
  patched(index_pos[0] - 4, 0x7fffffffu);
  expect_refused("a header field runs past its header");
  // The bag header record's header_len, right after the 13-byte version line.
  patched(13, 0xfffffff0u);
  expect_refused("runs past the file");
  // A chunk info's chunk_pos (8 bytes after "chunk_pos=") moved onto the version line.
  const std::vector<std::size_t> chunk_pos = Find(good, "chunk_pos=");
  ASSERT_FALSE(chunk_pos.empty());
  patched(chunk_pos[0] + 10, 1u);
  expect_refused("a chunk info points at no chunk");
  // The intact bag still reads.
  WriteBytes(p, good, good.size());
  EXPECT_TRUE(ListRos1Topics(p.string()));
}

TEST_F(Ros1BagTest, ABagWithoutIndexIsAnInputError) {
  // The recorder writes index_pos = 0 into the file header until it closes
  // the bag (format 2.0, "Bag header"); a recording that was killed keeps it.
  const fs::path p = WriteStandardBag("a.bag", rosbag::compression::LZ4);
  std::vector<char> bytes = ReadBytes(p);
  const std::vector<std::size_t> at = Find(bytes, "index_pos=");
  ASSERT_EQ(at.size(), 1u);
  std::fill(bytes.begin() + static_cast<long>(at[0] + 10), bytes.begin() + static_cast<long>(at[0] + 18), '\0');
  WriteBytes(p, bytes, bytes.size());
  auto list = ListRos1Topics(p.string());
  ASSERT_FALSE(list);
  ExpectInputError(list.error(), p);
  EXPECT_NE(list.error().message.find("without its index"), std::string::npos) << list.error().message;
  Collect sink;
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  ASSERT_FALSE(read);
  ExpectInputError(read.error(), p);
}

TEST_F(Ros1BagTest, ControlCharactersInTheFileNameAreEscaped) {
  const fs::path p = dir_ / "a\nb.bag";
  std::ofstream(p) << "no bag";
  auto list = ListRos1Topics(p.string());
  ASSERT_FALSE(list);
  EXPECT_EQ(list.error().message.find('\n'), std::string::npos) << list.error().message;
  EXPECT_NE(list.error().message.find("a\\nb.bag: "), std::string::npos) << list.error().message;
}

TEST_F(Ros1BagTest, AnIndexEntryOfInvalidTimeIsDroppedSilently) {
  // rosbag skips an index entry whose time is before ros::TIME_MIN (0.000000001)
  // and logs that through console_bridge, which the reader silences.
  const fs::path p = dir_ / "index.bag";
  const std::vector<Written> w = MakeTopic(5, "imu", true, 1.0);
  {
    rosbag::Bag bag(p.string(), rosbag::bagmode::Write);
    for (const Written& m : w) bag.write("/imu0", ros::Time(m.record_sec, m.record_nsec), ToImu(m));
  }
  std::vector<char> bytes = ReadBytes(p);
  // The record time of message 2 as rosbag stores it: sec, then nsec, little
  // endian. It occurs in the message record's header (after "time="), in no
  // chunk-info bound (those are messages 0 and 4), and in the index entry,
  // the one occurrence not after "time=".
  std::string stamp(8, '\0');
  for (int i = 0; i < 4; ++i) {
    stamp[static_cast<std::size_t>(i)] = static_cast<char>((w[2].record_sec >> (8 * i)) & 0xff);
    stamp[static_cast<std::size_t>(4 + i)] = static_cast<char>((w[2].record_nsec >> (8 * i)) & 0xff);
  }
  int patched = 0;
  for (std::size_t a : Find(bytes, stamp)) {
    if (a >= 5 && std::string_view(bytes.data() + a - 5, 5) == "time=") continue;
    std::fill(bytes.begin() + static_cast<long>(a), bytes.begin() + static_cast<long>(a + 8), '\0');
    ++patched;
  }
  ASSERT_EQ(patched, 1);
  WriteBytes(p, bytes, bytes.size());
  testing::internal::CaptureStderr();
  auto topics = ListRos1Topics(p.string());
  Collect sink;
  auto read = ReadRos1Imu(p.string(), "/imu0", sink);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(console_bridge::getLogLevel(), console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  ASSERT_TRUE(topics) << topics.error().message;
  EXPECT_EQ((*topics)[0].count, 4);
  ASSERT_TRUE(read) << read.error().message;
  std::vector<Written> want = w;
  want.erase(want.begin() + 2);
  ExpectMessages(sink.got, want);
}

}  // namespace
}  // namespace sn
