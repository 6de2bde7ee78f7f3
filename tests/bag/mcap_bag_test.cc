// ListMcapTopics / ReadMcapImu on MCAP files written here with the MCAP
// library's own writer (mcap::McapWriter, profile "ros2", schema encoding
// "ros2msg", message encoding "cdr", as rosbag2_storage_mcap writes them),
// holding the CDR fixtures of tests/data/ros2.
//
// A cut file is always an input error here, never a shorter read: every MCAP
// file ends in a Footer record and the magic (MCAP specification, "File
// structure"), so a missing end tells a cut file from a whole one, and
// importing what remains would make a recording that looks complete.
#include "lib/bag/mcap_bag_reader.h"

#include <gtest/gtest.h>

#include <limits>
#include <mcap/writer.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include "lib/temporary_folder.h"
#include "tests/bag/ros2_fixtures.h"

namespace sn {
namespace {

namespace fs = std::filesystem;
using test::CollectingSink;
using test::ImuFixture;

constexpr std::uint64_t kStart = 1'700'000'000'000'000'000;  // ns
constexpr std::uint64_t kStep = 10'000'000;                  // 10 ms: 100 Hz

// The text rosbag2_storage_mcap stores as the schema of sensor_msgs/msg/Imu
// (its .msg definitions); the reader does not parse it.
constexpr std::string_view kImuMsg =
    "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance\n"
    "geometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n"
    "geometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n";

struct Layout {
  mcap::Compression compression = mcap::Compression::Zstd;
  bool chunked = true;
  bool summary = true;
  bool summary_crc = true;
  bool reverse = true;           // write the Imu messages last first
  bool summary_channels = true;  // the summary repeats the Schema and Channel records
  bool statistics = true;
  bool chunk_index = true;
};

struct Written {
  std::vector<ImuFixture> fixtures;  // in log-time order: fixture i at kStart + i * kStep
};

void WriteMcap(const std::string& path, const std::vector<ImuFixture>& fixtures, const Layout& layout,
               const std::vector<std::uint8_t>* garbage_third = nullptr) {
  mcap::McapWriterOptions options("ros2");
  options.compression = layout.compression;
  options.noChunking = !layout.chunked;
  options.chunkSize = 1024;  // a few messages per chunk, so there are several
  options.forceCompression = true;
  options.noSummary = !layout.summary;
  options.noSummaryCRC = !layout.summary_crc;
  options.noRepeatedSchemas = options.noRepeatedChannels = !layout.summary_channels;
  options.noStatistics = !layout.statistics;
  options.noChunkIndex = !layout.chunk_index;
  mcap::McapWriter writer;
  ASSERT_TRUE(writer.open(path, options).ok());

  mcap::Schema imu("sensor_msgs/msg/Imu", "ros2msg", kImuMsg);
  writer.addSchema(imu);
  mcap::Schema text("std_msgs/msg/String", "ros2msg", "string data\n");
  writer.addSchema(text);
  mcap::Channel imu_channel("/imu", "cdr", imu.id);
  writer.addChannel(imu_channel);
  mcap::Channel chatter("/chatter", "cdr", text.id);
  writer.addChannel(chatter);
  mcap::Channel imu_json("/imu_json", "json", imu.id);
  writer.addChannel(imu_json);
  mcap::Channel quiet("/quiet", "cdr", imu.id);
  writer.addChannel(quiet);

  auto write = [&](const mcap::Channel& channel, std::uint64_t log_time, const std::vector<std::uint8_t>& data) {
    mcap::Message m;
    m.channelId = channel.id;
    m.sequence = 0;
    m.logTime = log_time;
    m.publishTime = log_time;
    m.dataSize = data.size();
    m.data = reinterpret_cast<const std::byte*>(data.data());
    ASSERT_TRUE(writer.write(m).ok());
  };
  for (std::size_t k = 0; k < fixtures.size(); ++k) {
    const std::size_t i = layout.reverse ? fixtures.size() - 1 - k : k;
    const auto& data = (garbage_third && i == 2) ? *garbage_third : fixtures[i].bytes;
    write(imu_channel, kStart + i * kStep, data);
  }
  const std::vector<std::uint8_t> hello = {0x00, 0x01, 0x00, 0x00, 6, 0, 0, 0, 'h', 'e', 'l', 'l', 'o', 0};
  for (std::uint64_t i = 0; i < 3; ++i) write(chatter, kStart + i * 1'000'000'000, hello);
  write(imu_json, kStart, {'{', '}'});
  writer.close();
}

class McapBag : public ::testing::Test {
 protected:
  void SetUp() override {
    auto folder = TemporaryFolder::Create(::testing::TempDir(), "sn-mcap-test");
    ASSERT_TRUE(folder) << folder.error().message;
    folder_.emplace(std::move(*folder));
    fixtures_ = test::LoadImuFixtures();
  }
  std::string Write(const std::string& name, const Layout& layout = {}) {
    const std::string path = (folder_->path() / name).string();
    WriteMcap(path, fixtures_, layout);
    return path;
  }
  std::string Path(const std::string& name) const { return (folder_->path() / name).string(); }

  // `quiet`: whether the file has the Channel record of /quiet, which has no
  // messages (the writer puts a channel into a chunk with its first message,
  // so only the summary holds it).
  void ExpectListing(const std::string& path, bool quiet = true) {
    auto topics = ListMcapTopics(path);
    ASSERT_TRUE(topics) << topics.error().message;
    ASSERT_EQ(topics->size(), quiet ? 4u : 3u);
    const auto& t = *topics;
    EXPECT_EQ(t[0].name, "/chatter");
    EXPECT_EQ(t[0].type, "std_msgs/msg/String");
    EXPECT_EQ(t[0].count, 3);
    EXPECT_DOUBLE_EQ(t[0].rate_hz, 1.0);
    EXPECT_EQ(t[1].name, "/imu");
    EXPECT_EQ(t[1].type, "sensor_msgs/msg/Imu");
    EXPECT_EQ(t[1].count, static_cast<long long>(fixtures_.size()));
    EXPECT_NEAR(t[1].rate_hz, 100.0, 1e-9);
    EXPECT_EQ(t[2].name, "/imu_json");
    EXPECT_EQ(t[2].count, 1);
    EXPECT_EQ(t[2].rate_hz, 0.0);
    if (!quiet) return;
    EXPECT_EQ(t[3].name, "/quiet");
    EXPECT_EQ(t[3].count, 0);
    EXPECT_EQ(t[3].rate_hz, 0.0);
  }

  void ExpectImuRead(const std::string& path) {
    CollectingSink sink;
    const Status ok = ReadMcapImu(path, "/imu", sink);
    ASSERT_TRUE(ok) << ok.error().message;
    ASSERT_EQ(sink.received.size(), fixtures_.size());
    for (std::size_t i = 0; i < fixtures_.size(); ++i) {
      const auto& got = sink.received[i];
      EXPECT_EQ(got.message.receive_stamp_ns, static_cast<std::int64_t>(kStart + i * kStep)) << i;
      test::ExpectImuEquals(fixtures_[i], got.message, got.frame_id);
    }
  }

  std::optional<TemporaryFolder> folder_;
  std::vector<ImuFixture> fixtures_;
};

std::vector<std::uint8_t> Bytes(const std::string& path) { return test::ReadBytes(path); }
void Put(const std::string& path, const std::vector<std::uint8_t>& bytes, std::size_t size) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(size));
}
// MCAP fields are little-endian; records are opcode, u64 length, body.
std::uint64_t U64(const std::vector<std::uint8_t>& bytes, std::size_t at) {
  std::uint64_t v = 0;
  for (int k = 7; k >= 0; --k) v = (v << 8) | bytes[at + static_cast<std::size_t>(k)];
  return v;
}
void PutU64(std::vector<std::uint8_t>& bytes, std::size_t at, std::uint64_t v) {
  for (int k = 0; k < 8; ++k) bytes[at + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(v >> (8 * k));
}
// The offset of the first Chunk record's uncompressed_size field (after the
// opcode, the record length, message_start_time and message_end_time).
std::size_t FirstChunkUncompressedSize(const std::vector<std::uint8_t>& bytes) {
  std::size_t at = 8;  // past the magic
  while (at + 9 <= bytes.size() && bytes[at] != 0x06) at += 9 + static_cast<std::size_t>(U64(bytes, at + 1));
  EXPECT_LT(at + 9 + 28, bytes.size()) << "no Chunk record";
  return at + 9 + 16;
}

std::size_t Find(const std::vector<std::uint8_t>& hay, std::string_view needle, std::size_t from = 0) {
  const auto it = std::search(hay.begin() + static_cast<std::ptrdiff_t>(from), hay.end(), needle.begin(), needle.end(),
                              [](std::uint8_t a, char b) { return a == static_cast<std::uint8_t>(b); });
  return it == hay.end() ? std::string::npos : static_cast<std::size_t>(it - hay.begin());
}

TEST_F(McapBag, ZstdChunks) {
  const std::string path = Write("zstd.mcap", {mcap::Compression::Zstd});
  ASSERT_NE(Find(Bytes(path), "zstd"), std::string::npos);
  ExpectListing(path);
  ExpectImuRead(path);
}

TEST_F(McapBag, Lz4Chunks) {
  const std::string path = Write("lz4.mcap", {mcap::Compression::Lz4});
  ASSERT_NE(Find(Bytes(path), "lz4"), std::string::npos);
  ExpectListing(path);
  ExpectImuRead(path);
}

TEST_F(McapBag, UncompressedChunks) {
  const std::string path = Write("none.mcap", {mcap::Compression::None});
  ExpectListing(path);
  ExpectImuRead(path);
}

TEST_F(McapBag, NoChunksReadInFileOrder) {
  // Without chunks there are no message indexes: the file's order is kept
  // (a recorder's order of arrival), so this file is written in time order.
  Layout layout{mcap::Compression::None, false};
  layout.reverse = false;
  const std::string path = Write("flat.mcap", layout);
  ExpectListing(path);
  ExpectImuRead(path);
}

TEST_F(McapBag, NoSummaryFallsBackToAScan) {
  Layout layout{mcap::Compression::Zstd};
  layout.summary = false;
  layout.reverse = false;
  const std::string path = Write("nosummary.mcap", layout);
  ExpectListing(path, false);
  ExpectImuRead(path);
}

TEST_F(McapBag, EmptyImuTopicGivesNoMessages) {
  CollectingSink sink;
  const Status ok = ReadMcapImu(Write("a.mcap"), "/quiet", sink);
  ASSERT_TRUE(ok) << ok.error().message;
  EXPECT_TRUE(sink.received.empty());
}

TEST_F(McapBag, MissingTopicNamesTheImuTopics) {
  const std::string path = Write("a.mcap");
  CollectingSink sink;
  const Status ok = ReadMcapImu(path, "/imu0", sink);
  ASSERT_FALSE(ok);
  EXPECT_EQ(ok.error().code, ErrorCode::kInput);
  EXPECT_NE(ok.error().message.find(path), std::string::npos);
  EXPECT_NE(ok.error().message.find("no topic '/imu0' (its sensor_msgs/msg/Imu topics: '/imu', '/imu_json', '/quiet')"),
            std::string::npos)
      << ok.error().message;
}

TEST_F(McapBag, NoImuTopicAtAll) {
  mcap::McapWriter writer;
  ASSERT_TRUE(writer.open(Path("text.mcap"), mcap::McapWriterOptions("ros2")).ok());
  mcap::Schema text("std_msgs/msg/String", "ros2msg", "string data\n");
  writer.addSchema(text);
  mcap::Channel chatter("/chatter", "cdr", text.id);
  writer.addChannel(chatter);
  writer.close();
  CollectingSink sink;
  const Status ok = ReadMcapImu(Path("text.mcap"), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("the bag has no sensor_msgs/msg/Imu topic"), std::string::npos)
      << ok.error().message;
}

TEST_F(McapBag, TopicOfAnotherType) {
  CollectingSink sink;
  const Status ok = ReadMcapImu(Write("a.mcap"), "/chatter", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("topic '/chatter' is of type 'std_msgs/msg/String', not sensor_msgs/msg/Imu"),
            std::string::npos)
      << ok.error().message;
}

TEST_F(McapBag, MessageEncodingOtherThanCdr) {
  CollectingSink sink;
  const Status ok = ReadMcapImu(Write("a.mcap"), "/imu_json", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("message encoding 'json'; only cdr"), std::string::npos) << ok.error().message;
}

TEST_F(McapBag, GarbageMessageNamesItsIndexAndTheReason) {
  const std::vector<std::uint8_t> garbage = {0x00, 0x01, 0x00, 0x00, 0x05};
  WriteMcap(Path("garbage.mcap"), fixtures_, {}, &garbage);
  CollectingSink sink;
  const Status ok = ReadMcapImu(Path("garbage.mcap"), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("topic '/imu' message 3: header.stamp.sec"), std::string::npos)
      << ok.error().message;
  EXPECT_EQ(sink.received.size(), 2u);
}

TEST_F(McapBag, SinkErrorsPassUnchanged) {
  CollectingSink sink;
  sink.FailAt(5);
  const Status ok = ReadMcapImu(Write("a.mcap"), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_EQ(ok.error().message, "sink refuses message 5");
}

TEST_F(McapBag, EveryCutIsAnInputError) {
  for (const auto compression : {mcap::Compression::Zstd, mcap::Compression::None}) {
    const std::string path = Write("whole.mcap", {compression});
    const auto whole = Bytes(path);
    std::vector<std::size_t> cuts = {0,
                                     1,
                                     8,
                                     9,
                                     30,
                                     whole.size() / 4,
                                     whole.size() / 2,
                                     whole.size() - 38,
                                     whole.size() - 37,
                                     whole.size() - 8,
                                     whole.size() - 1};
    for (std::size_t c = 40; c < whole.size(); c += 97) cuts.push_back(c);
    for (const std::size_t cut : cuts) {
      const std::string cut_path = Path("cut.mcap");
      Put(cut_path, whole, cut);
      auto topics = ListMcapTopics(cut_path);
      ASSERT_FALSE(topics) << "cut at " << cut << " of " << whole.size();
      EXPECT_EQ(topics.error().code, ErrorCode::kInput);
      EXPECT_NE(topics.error().message.find("truncated or corrupt"), std::string::npos) << topics.error().message;
      CollectingSink sink;
      const Status read = ReadMcapImu(cut_path, "/imu", sink);
      ASSERT_FALSE(read) << "cut at " << cut;
      EXPECT_EQ(read.error().message.find('\n'), std::string::npos);
      EXPECT_NE(read.error().message.find(cut_path), std::string::npos);
      EXPECT_TRUE(sink.received.empty()) << "cut at " << cut;
    }
  }
}

TEST_F(McapBag, UnknownCompression) {
  // "zstd" renamed "zstX" in the chunk records only (the Data section, before
  // the summary, whose CRC then still holds).
  const std::string path = Write("zstd.mcap", {mcap::Compression::Zstd});
  auto bytes = Bytes(path);
  // The first "zstd" of the file is the first chunk's (the Chunk Index
  // records come after the Data section).
  const std::size_t first = Find(bytes, "zstd");
  ASSERT_NE(first, std::string::npos);
  bytes[first + 3] = 'X';
  Put(Path("unknown.mcap"), bytes, bytes.size());
  CollectingSink sink;
  const Status ok = ReadMcapImu(Path("unknown.mcap"), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("unknown chunk compression"), std::string::npos) << ok.error().message;

  // Every "zstd", chunk indexes too, in a file without a summary CRC.
  Layout layout{mcap::Compression::Zstd};
  layout.summary_crc = false;
  const std::string all = Write("zstd_nocrc.mcap", layout);
  bytes = Bytes(all);
  for (std::size_t at = Find(bytes, "zstd"); at != std::string::npos; at = Find(bytes, "zstd", at + 4))
    bytes[at + 3] = 'X';
  Put(Path("unknown_all.mcap"), bytes, bytes.size());
  const Status read = ReadMcapImu(Path("unknown_all.mcap"), "/imu", sink);
  ASSERT_FALSE(read);
  EXPECT_NE(read.error().message.find("unknown chunk compression"), std::string::npos) << read.error().message;
}

TEST_F(McapBag, BadChunkCrc) {
  // A flipped bit inside an uncompressed chunk's message: only the chunk's
  // uncompressed_crc tells it from a real value.
  const std::string path = Write("none.mcap", {mcap::Compression::None});
  auto bytes = Bytes(path);
  const auto& typical = test::FixtureNamed(fixtures_, "imu_typical");
  const std::string_view needle(reinterpret_cast<const char*>(typical.bytes.data()), typical.bytes.size());
  const std::size_t at = Find(bytes, needle);
  ASSERT_NE(at, std::string::npos);
  bytes[at + typical.bytes.size() - 3] ^= 0x10;  // inside linear_acceleration_covariance[8]
  Put(Path("flipped.mcap"), bytes, bytes.size());
  CollectingSink sink;
  const Status ok = ReadMcapImu(Path("flipped.mcap"), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("CRC"), std::string::npos) << ok.error().message;
}

TEST_F(McapBag, AnUncompressedChunkWhoseSizesDisagree) {
  // The MCAP specification, "Chunk": an uncompressed chunk's records are its
  // uncompressed_size bytes. A larger size (and no CRC to catch it) must be
  // refused before the library copies that many bytes out of the chunk.
  const std::string path = Write("none_sizes.mcap", {mcap::Compression::None});
  auto bytes = Bytes(path);
  const std::size_t size_at = FirstChunkUncompressedSize(bytes), crc_at = size_at + 8;
  PutU64(bytes, size_at, U64(bytes, size_at) + 4096);
  for (int k = 0; k < 4; ++k) bytes[crc_at + static_cast<std::size_t>(k)] = 0;
  Put(Path("sizes.mcap"), bytes, bytes.size());
  CollectingSink sink;
  const Status read = ReadMcapImu(Path("sizes.mcap"), "/imu", sink);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().code, ErrorCode::kInput);
  EXPECT_NE(read.error().message.find("is uncompressed, but its records hold"), std::string::npos)
      << read.error().message;
  const auto topics = ListMcapTopics(Path("sizes.mcap"));
  ASSERT_FALSE(topics.has_value());
  EXPECT_NE(topics.error().message.find("uncompressed_size says"), std::string::npos) << topics.error().message;
}

TEST_F(McapBag, ACompressedChunkDeclaringGigabytesIsRefusedBeforeAnyAllocation) {
  // The library allocates a chunk's uncompressed_size to decompress it: a
  // declared 1.5 GB from a few kilobytes (or 2^63) is refused from the header,
  // whether the chunk is found through the summary's chunk indexes or by the
  // scan of a file without a summary, without statistics (the library then
  // scans too) or without chunk indexes (its messages are read by a scan).
  Layout no_summary, no_statistics, no_chunk_index;
  no_summary.summary = false;
  no_statistics.statistics = false;
  no_chunk_index.chunk_index = false;
  for (const Layout& layout : {Layout{}, no_summary, no_statistics, no_chunk_index}) {
    const std::string path = Write("zstd_size.mcap", layout);
    for (const std::uint64_t declared : {std::uint64_t{1'500'000'000}, std::uint64_t{1} << 63}) {
      auto bytes = Bytes(path);
      PutU64(bytes, FirstChunkUncompressedSize(bytes), declared);
      Put(Path("huge.mcap"), bytes, bytes.size());
      CollectingSink sink;
      const Status read = ReadMcapImu(Path("huge.mcap"), "/imu", sink);
      ASSERT_FALSE(read);
      EXPECT_NE(read.error().message.find("bytes uncompressed from"), std::string::npos) << read.error().message;
      const auto topics = ListMcapTopics(Path("huge.mcap"));
      ASSERT_FALSE(topics.has_value());
      EXPECT_NE(topics.error().message.find("bytes uncompressed from"), std::string::npos) << topics.error().message;
    }
  }
}

TEST_F(McapBag, ASummaryWithoutTheChannelsIsCompletedByAScan) {
  // The MCAP specification makes the summary repeat every Schema and Channel
  // record; a file whose channels are only inside its chunks still lists and
  // reads its topics (except /quiet, whose channel has no message to carry it
  // into a chunk), not "0 topics".
  Layout layout;
  layout.summary_channels = false;
  layout.reverse = false;  // a scan reads in file order (NoSummaryFallsBackToAScan)
  const std::string path = Write("chunk_channels.mcap", layout);
  ExpectListing(path, /*quiet=*/false);
  ExpectImuRead(path);
}

TEST_F(McapBag, AMessageTheLibraryCannotReachIsAnErrorNotALoss) {
  // The library's end time is exclusive, so a log time of 2^64 - 1 is never
  // read; the file's statistics say it is there: the count must match.
  mcap::McapWriterOptions options("ros2");
  options.chunkSize = 1024;
  mcap::McapWriter writer;
  const std::string path = Path("late.mcap");
  ASSERT_TRUE(writer.open(path, options).ok());
  mcap::Schema imu("sensor_msgs/msg/Imu", "ros2msg", kImuMsg);
  writer.addSchema(imu);
  mcap::Channel channel("/imu", "cdr", imu.id);
  writer.addChannel(channel);
  for (std::size_t i = 0; i < fixtures_.size(); ++i) {
    mcap::Message m;
    m.channelId = channel.id;
    m.logTime = m.publishTime =
        i + 1 == fixtures_.size() ? std::numeric_limits<std::uint64_t>::max() : kStart + i * kStep;
    m.dataSize = fixtures_[i].bytes.size();
    m.data = reinterpret_cast<const std::byte*>(fixtures_[i].bytes.data());
    ASSERT_TRUE(writer.write(m).ok());
  }
  writer.close();
  CollectingSink sink;
  const Status read = ReadMcapImu(path, "/imu", sink);
  ASSERT_FALSE(read);
  EXPECT_NE(read.error().message.find("has " + std::to_string(fixtures_.size()) + " messages by its statistics, and " +
                                      std::to_string(fixtures_.size() - 1) + " could be read"),
            std::string::npos)
      << read.error().message;
}

// The offset of the first Message Index record of /imu (channel 1, the first
// channel written) after the first chunk: opcode 0x07, length, channel_id.
std::size_t FirstImuMessageIndex(const std::vector<std::uint8_t>& bytes) {
  std::size_t at = 8;  // past the magic
  while (at + 9 + 2 <= bytes.size() && !(bytes[at] == 0x07 && bytes[at + 9] == 1 && bytes[at + 10] == 0))
    at += 9 + static_cast<std::size_t>(U64(bytes, at + 1));
  EXPECT_LT(at + 9 + 2 + 4 + 16, bytes.size()) << "no Message Index record of /imu";
  return at;
}

TEST_F(McapBag, AMessageIndexPointingPastItsChunkIsRefusedBeforeAnyRead) {
  // The MCAP specification, "Message Index": each entry is a message's
  // offset into its chunk's decompressed records. Message indexes are under
  // no CRC; an offset at or past the records' end yields no record in the
  // library's log-time reader, which then reads from whatever memory its
  // record slot last held. Both an offset just past the end and one near
  // 2^64 must be an input error naming the chunk, on every compression.
  for (const auto compression : {mcap::Compression::None, mcap::Compression::Zstd, mcap::Compression::Lz4}) {
    const std::string path = Write("index.mcap", {compression});
    for (const bool just_past : {true, false}) {
      auto bytes = Bytes(path);
      const std::size_t index_at = FirstImuMessageIndex(bytes);
      const std::size_t offset_at = index_at + 9 + 2 + 4 + 8;  // the first entry's offset
      const std::uint64_t records = U64(bytes, FirstChunkUncompressedSize(bytes));
      PutU64(bytes, offset_at, just_past ? records : std::numeric_limits<std::uint64_t>::max() - 3);
      Put(Path("past.mcap"), bytes, bytes.size());
      CollectingSink sink;
      const Status read = ReadMcapImu(Path("past.mcap"), "/imu", sink);
      ASSERT_FALSE(read) << just_past;
      EXPECT_EQ(read.error().code, ErrorCode::kInput);
      EXPECT_NE(read.error().message.find("past the chunk's " + std::to_string(records) + " bytes of records"),
                std::string::npos)
          << read.error().message;
      EXPECT_TRUE(sink.received.empty());
    }
  }
}

TEST_F(McapBag, TwoChunksUnderOneChunkIndexAreRefused) {
  // A Chunk Index whose chunk_length reaches over the next chunk: the
  // library would decompress the second into the slot that the first's
  // message offsets point into.
  Layout layout{mcap::Compression::None};
  layout.summary_crc = false;
  const std::string path = Write("two.mcap", layout);
  auto bytes = Bytes(path);
  const std::size_t first = FirstChunkUncompressedSize(bytes) - 9 - 16;
  std::size_t next_chunk = first + 9 + static_cast<std::size_t>(U64(bytes, first + 1));
  while (next_chunk + 9 <= bytes.size() && bytes[next_chunk] != 0x06)
    next_chunk += 9 + static_cast<std::size_t>(U64(bytes, next_chunk + 1));
  ASSERT_LT(next_chunk, bytes.size());
  // The Footer (opcode, length, summary_start, summary_offset_start,
  // summary_crc) sits before the closing magic; the summary's first Chunk
  // Index record (opcode 0x08) holds chunk_start_offset and chunk_length
  // after message_start_time and message_end_time.
  std::size_t at = static_cast<std::size_t>(U64(bytes, bytes.size() - 8 - 4 - 8 - 8));
  while (at + 9 <= bytes.size() && bytes[at] != 0x08) at += 9 + static_cast<std::size_t>(U64(bytes, at + 1));
  ASSERT_LT(at + 9 + 32, bytes.size());
  ASSERT_EQ(U64(bytes, at + 9 + 16), first);
  PutU64(bytes, at + 9 + 24, next_chunk - first + 1);
  Put(Path("two_chunks.mcap"), bytes, bytes.size());
  CollectingSink sink;
  const Status read = ReadMcapImu(Path("two_chunks.mcap"), "/imu", sink);
  ASSERT_FALSE(read);
  EXPECT_EQ(read.error().code, ErrorCode::kInput);
  EXPECT_NE(read.error().message.find("a second chunk in one index entry"), std::string::npos) << read.error().message;
}

TEST_F(McapBag, CorruptCompressedChunk) {
  const std::string path = Write("zstd.mcap", {mcap::Compression::Zstd});
  auto bytes = Bytes(path);
  const std::size_t first = Find(bytes, "zstd");
  ASSERT_NE(first, std::string::npos);
  // After "zstd": records length (8), then the compressed bytes.
  for (std::size_t i = first + 4 + 8 + 20; i < first + 4 + 8 + 60; ++i) bytes[i] ^= 0x5a;
  Put(Path("bad.mcap"), bytes, bytes.size());
  CollectingSink sink;
  const Status ok = ReadMcapImu(Path("bad.mcap"), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_EQ(ok.error().code, ErrorCode::kInput);
  EXPECT_EQ(ok.error().message.find('\n'), std::string::npos);
}

TEST_F(McapBag, BadSummaryCrc) {
  const std::string path = Write("zstd.mcap", {mcap::Compression::Zstd});
  auto bytes = Bytes(path);
  // The last "/quiet" of the file is in the summary's Channel record.
  std::size_t at = std::string::npos;
  for (std::size_t i = Find(bytes, "/quiet"); i != std::string::npos; i = Find(bytes, "/quiet", i + 1)) at = i;
  ASSERT_NE(at, std::string::npos);
  bytes[at + 1] = 'Q';
  Put(Path("summary.mcap"), bytes, bytes.size());
  auto topics = ListMcapTopics(Path("summary.mcap"));
  ASSERT_FALSE(topics);
  EXPECT_NE(topics.error().message.find("summary section's CRC"), std::string::npos) << topics.error().message;
}

TEST_F(McapBag, NotAnMcapFile) {
  {
    std::ofstream out(Path("text.mcap"));
    out << "time,gyro_x\n" << std::string(200, '0');
  }
  auto topics = ListMcapTopics(Path("text.mcap"));
  ASSERT_FALSE(topics);
  EXPECT_EQ(topics.error().code, ErrorCode::kInput);
  CollectingSink sink;
  const Status missing = ReadMcapImu(Path("absent.mcap"), "/imu", sink);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("absent.mcap"), std::string::npos);
}

}  // namespace
}  // namespace sn
