// Writers of ROS 2 bags for the tests, independent of the readers under test:
// sensor_msgs/msg/Imu and std_msgs/msg/String encoded in CDR by hand, rosbag2
// sqlite3 files through libsqlite3, and MCAP files through the vendored MCAP
// library's writer (its implementation is compiled into sn_bag). A test that
// includes this header links PkgConfig::SN_TEST_SQLITE3 and adds
// third_party/mcap/include.
#pragma once

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <mcap/writer.hpp>

#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace sn::test {

// ---------------------------------------------------------------- CDR

/// Little-endian CDR (encapsulation 0x00 0x01, OMG CORBA 3.0 15.3): each
/// primitive aligned to its own size, counted from the end of the 4-byte
/// encapsulation header.
class CdrWriter {
 public:
  CdrWriter() : bytes_{0x00, 0x01, 0x00, 0x00} {}
  void U32(std::uint32_t v) {
    Align(4);
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void I32(std::int32_t v) { U32(static_cast<std::uint32_t>(v)); }
  void F64(double v) {
    Align(8);
    const auto bits = std::bit_cast<std::uint64_t>(v);
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  /// A CDR string: its length with the terminating NUL, the bytes, the NUL.
  void String(std::string_view s) {
    U32(static_cast<std::uint32_t>(s.size() + 1));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    bytes_.push_back(0);
  }
  const std::vector<std::uint8_t>& bytes() const { return bytes_; }

 private:
  void Align(std::size_t n) {
    while ((bytes_.size() - 4) % n != 0) bytes_.push_back(0);
  }
  std::vector<std::uint8_t> bytes_;
};

/// sensor_msgs/msg/Imu: std_msgs/Header (builtin_interfaces/Time stamp: int32
/// sec, uint32 nanosec; string frame_id), then 37 float64 in declaration order:
/// orientation[4], orientation_covariance[9], angular_velocity[3],
/// angular_velocity_covariance[9], linear_acceleration[3],
/// linear_acceleration_covariance[9].
inline std::vector<std::uint8_t> CdrImu(std::int32_t sec, std::uint32_t nanosec, std::string_view frame_id,
                                        const std::array<double, 37>& values) {
  CdrWriter w;
  w.I32(sec);
  w.U32(nanosec);
  w.String(frame_id);
  for (double v : values) w.F64(v);
  return w.bytes();
}

/// std_msgs/msg/String.
inline std::vector<std::uint8_t> CdrString(std::string_view data) {
  CdrWriter w;
  w.String(data);
  return w.bytes();
}

// ---------------------------------------------------------------- sqlite3

struct TopicSpec {
  int id;
  std::string name, type, format;
};
struct MessageSpec {
  int topic_id;
  std::int64_t timestamp;
  std::vector<std::uint8_t> data;
};

inline void Exec(sqlite3* db, const std::string& sql) {
  char* error = nullptr;
  ASSERT_EQ(sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK) << (error ? error : "") << "\n" << sql;
}

/// A .db3 in the rosbag2 sqlite3 schema (rosbag2_storage_sqlite3,
/// sqlite_storage.cpp: tables schema, topics, messages and the timestamp index).
inline void WriteSqliteBag(const std::filesystem::path& path, const std::vector<TopicSpec>& topics,
                           const std::vector<MessageSpec>& messages) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  // One transaction without fsync: the tests' files need no durability.
  Exec(db, "PRAGMA synchronous = OFF; BEGIN;");
  Exec(db,
       "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
       "INSERT INTO schema VALUES (3, 'humble');"
       "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
       "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
       "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
       "data BLOB NOT NULL);"
       "CREATE INDEX timestamp_idx ON messages (timestamp ASC);");
  sqlite3_stmt* stmt = nullptr;
  ASSERT_EQ(sqlite3_prepare_v2(db, "INSERT INTO topics VALUES (?1, ?2, ?3, ?4, '')", -1, &stmt, nullptr), SQLITE_OK);
  for (const TopicSpec& t : topics) {
    sqlite3_bind_int(stmt, 1, t.id);
    sqlite3_bind_text(stmt, 2, t.name.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(stmt, 3, t.type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(stmt, 4, t.format.c_str(), -1, SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(stmt), SQLITE_DONE);
    sqlite3_reset(stmt);
  }
  sqlite3_finalize(stmt);
  ASSERT_EQ(sqlite3_prepare_v2(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (?1, ?2, ?3)", -1, &stmt,
                               nullptr),
            SQLITE_OK);
  for (const MessageSpec& m : messages) {
    sqlite3_bind_int(stmt, 1, m.topic_id);
    sqlite3_bind_int64(stmt, 2, m.timestamp);
    sqlite3_bind_blob(stmt, 3, m.data.data(), static_cast<int>(m.data.size()), SQLITE_TRANSIENT);
    ASSERT_EQ(sqlite3_step(stmt), SQLITE_DONE);
    sqlite3_reset(stmt);
  }
  sqlite3_finalize(stmt);
  Exec(db, "COMMIT;");
  ASSERT_EQ(sqlite3_close(db), SQLITE_OK);
}

// ---------------------------------------------------------------- MCAP

/// The text rosbag2_storage_mcap stores as a schema (the .msg definitions);
/// the reader does not parse it.
constexpr std::string_view kImuMsgDefinition =
    "std_msgs/Header header\ngeometry_msgs/Quaternion orientation\nfloat64[9] orientation_covariance\n"
    "geometry_msgs/Vector3 angular_velocity\nfloat64[9] angular_velocity_covariance\n"
    "geometry_msgs/Vector3 linear_acceleration\nfloat64[9] linear_acceleration_covariance\n";
constexpr std::string_view kStringMsgDefinition = "string data\n";

/// An MCAP file as rosbag2_storage_mcap writes it (profile "ros2", schema
/// encoding "ros2msg", message encoding "cdr"): one channel per topic of
/// `topics` (name, type; a type seen twice shares its schema), the messages
/// (topic index into `topics`, log time, CDR bytes) in the order given, in
/// zstd chunks of about `chunk_size` bytes. A channel without messages is
/// only in the summary.
struct McapMessage {
  std::size_t topic;
  std::uint64_t log_time_ns;
  std::vector<std::uint8_t> data;
};
inline void WriteMcapBag(const std::string& path, const std::vector<std::pair<std::string, std::string>>& topics,
                         const std::vector<McapMessage>& messages, std::uint64_t chunk_size = 1024) {
  mcap::McapWriterOptions options("ros2");
  options.compression = mcap::Compression::Zstd;
  options.chunkSize = chunk_size;
  options.forceCompression = true;
  mcap::McapWriter writer;
  ASSERT_TRUE(writer.open(path, options).ok()) << path;
  std::map<std::string, mcap::SchemaId> schemas;
  std::vector<mcap::ChannelId> channels;
  for (const auto& [name, type] : topics) {
    if (!schemas.contains(type)) {
      const std::string_view text = type == "sensor_msgs/msg/Imu" ? kImuMsgDefinition : kStringMsgDefinition;
      mcap::Schema schema(type, "ros2msg", std::string(text));
      writer.addSchema(schema);
      schemas[type] = schema.id;
    }
    mcap::Channel channel(name, "cdr", schemas[type]);
    writer.addChannel(channel);
    channels.push_back(channel.id);
  }
  std::uint32_t sequence = 0;
  for (const McapMessage& m : messages) {
    mcap::Message out;
    out.channelId = channels.at(m.topic);
    out.sequence = sequence++;
    out.logTime = m.log_time_ns;
    out.publishTime = m.log_time_ns;
    out.dataSize = m.data.size();
    out.data = reinterpret_cast<const std::byte*>(m.data.data());
    ASSERT_TRUE(writer.write(out).ok());
  }
  writer.close();
}

}  // namespace sn::test
