// Writes the seed corpus of fuzz_bag_reader (tests/fuzz/corpus/bag_reader):
// small bags with four sensor_msgs/Imu messages in each layout the readers
// take a different path for (corpus/bag_reader/README.md).
// Usage: make_bag_seeds OUTDIR
#include <rosbag/bag.h>
#include <sqlite3.h>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <mcap/writer.hpp>
#include <string>
#include <utility>
#include <vector>
#include "lib/bag/ros1_message_types.h"
int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string out = argv[1];
  // ROS 1: uncompressed, bz2 and lz4 chunks (the structure check decompresses
  // the last two); two messages a chunk, so that there are several.
  for (const auto& [name, compression] :
       {std::pair<const char*, rosbag::CompressionType>{"ros1.bag", rosbag::compression::Uncompressed},
        {"ros1_bz2.bag", rosbag::compression::BZ2},
        {"ros1_lz4.bag", rosbag::compression::LZ4}}) {
    rosbag::Bag bag(out + "/" + name, rosbag::bagmode::Write);
    bag.setCompression(compression);
    if (compression != rosbag::compression::Uncompressed) bag.setChunkThreshold(600);
    for (int k = 0; k < 4; ++k) {
      sn::ros1::Imu m;
      m.header.stamp.fromNSec(1700000000000000000ULL + k * 5000000ULL);
      m.header.frame_id = "imu";
      m.angular_velocity.x = 0.01 * k;
      m.linear_acceleration.z = 9.81;
      ros::Time t;
      t.fromNSec(1700000000001000000ULL + k * 5000000ULL);
      bag.write("/imu0", t, m);
    }
    bag.close();
  }
  std::ifstream f(SN_SOURCE_DIR "/tests/data/ros2/imu_typical.cdr", std::ios::binary);
  std::vector<char> cdr((std::istreambuf_iterator<char>(f)), {});
  // MCAP: one uncompressed chunk; zstd and lz4 chunks of two messages with
  // message indexes, chunk indexes and statistics (the indexed reader, the
  // message counts); no summary (the scan); channels only inside the chunks
  // (the summary completed by a scan).
  struct McapLayout {
    const char* name;
    mcap::Compression compression;
    std::uint64_t chunk_size;
    bool summary, summary_channels;
  };
  for (const McapLayout& l : {McapLayout{"ros2.mcap", mcap::Compression::None, 1024 * 768, true, true},
                              McapLayout{"ros2_zstd_indexed.mcap", mcap::Compression::Zstd, 600, true, true},
                              McapLayout{"ros2_lz4_indexed.mcap", mcap::Compression::Lz4, 600, true, true},
                              McapLayout{"ros2_no_summary.mcap", mcap::Compression::Zstd, 600, false, true},
                              McapLayout{"ros2_channels_in_chunks.mcap", mcap::Compression::Zstd, 600, true, false}}) {
    mcap::McapWriterOptions o("ros2");
    o.compression = l.compression;
    o.chunkSize = l.chunk_size;
    o.forceCompression = l.compression != mcap::Compression::None;
    o.noSummary = !l.summary;
    o.noRepeatedSchemas = o.noRepeatedChannels = !l.summary_channels;
    mcap::McapWriter w;
    if (!w.open(out + "/" + l.name, o).ok()) return 1;
    mcap::Schema s("sensor_msgs/msg/Imu", "ros2msg", std::string("# Imu\n"));
    w.addSchema(s);
    mcap::Channel c("/imu0", "cdr", s.id);
    w.addChannel(c);
    for (int k = 0; k < 4; ++k) {
      mcap::Message m;
      m.channelId = c.id;
      m.sequence = k;
      m.logTime = 1700000000001000000ULL + k * 5000000ULL;
      m.publishTime = m.logTime;
      m.data = reinterpret_cast<const std::byte*>(cdr.data());
      m.dataSize = cdr.size();
      (void)w.write(m);
    }
    w.close();
  }
  // rosbag2 sqlite3: the Humble schema; the Jazzy one (a schema table, type
  // hashes, message definitions); and one whose messages is a view, which the
  // reader refuses before any query.
  const std::string humble =
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, serialization_format "
      "TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);";
  const std::string jazzy =
      "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY, ros_distro TEXT NOT NULL);"
      "INSERT INTO schema VALUES (4, 'jazzy');"
      "CREATE TABLE metadata(id INTEGER PRIMARY KEY, metadata_version INTEGER NOT NULL, metadata TEXT NOT NULL);"
      "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, serialization_format "
      "TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL, type_description_hash TEXT NOT NULL);"
      "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY, topic_type TEXT NOT NULL, encoding TEXT NOT NULL, "
      "encoded_message_definition TEXT NOT NULL, type_description_hash TEXT NOT NULL);";
  const std::string messages =
      "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
      "data BLOB NOT NULL);";
  struct Db3Layout {
    const char* name;
    std::string schema, topic_row, after;
  };
  for (const Db3Layout& l :
       {Db3Layout{"ros2.db3", humble + messages,
                  "INSERT INTO topics VALUES (1, '/imu0', 'sensor_msgs/msg/Imu', 'cdr', '');", ""},
        Db3Layout{"ros2_jazzy.db3", jazzy + messages,
                  "INSERT INTO topics VALUES (1, '/imu0', 'sensor_msgs/msg/Imu', 'cdr', '', 'RIHS01_00');", ""},
        Db3Layout{"ros2_view.db3", humble + messages,
                  "INSERT INTO topics VALUES (1, '/imu0', 'sensor_msgs/msg/Imu', 'cdr', '');",
                  "ALTER TABLE messages RENAME TO stored; CREATE VIEW messages AS SELECT * FROM stored;"}}) {
    sqlite3* db = nullptr;
    sqlite3_open((out + "/" + l.name).c_str(), &db);
    sqlite3_exec(db, ("PRAGMA page_size=512;" + l.schema + l.topic_row).c_str(), nullptr, nullptr, nullptr);
    sqlite3_stmt* st = nullptr;
    sqlite3_prepare_v2(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (1, ?1, ?2)", -1, &st, nullptr);
    for (int k = 0; k < 4; ++k) {
      sqlite3_bind_int64(st, 1, 1700000000001000000LL + k * 5000000LL);
      sqlite3_bind_blob(st, 2, cdr.data(), static_cast<int>(cdr.size()), SQLITE_STATIC);
      sqlite3_step(st);
      sqlite3_reset(st);
    }
    sqlite3_finalize(st);
    if (!l.after.empty()) sqlite3_exec(db, l.after.c_str(), nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  return 0;
}
