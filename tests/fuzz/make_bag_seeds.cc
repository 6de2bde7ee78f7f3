// Writes the seed corpus of fuzz_bag_reader (tests/fuzz/corpus/bag_reader):
// one small bag of each format with four sensor_msgs/Imu messages.
// Usage: make_bag_seeds OUTDIR
#include <rosbag/bag.h>
#include <sqlite3.h>
#include <fstream>
#include <iterator>
#include <mcap/writer.hpp>
#include <vector>
#include "lib/bag/ros1_message_types.h"
int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string out = argv[1];
  {
    rosbag::Bag bag(out + "/ros1.bag", rosbag::bagmode::Write);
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
  {
    mcap::McapWriterOptions o("ros2");
    o.compression = mcap::Compression::None;
    mcap::McapWriter w;
    if (!w.open(out + "/ros2.mcap", o).ok()) return 1;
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
  sqlite3* db = nullptr;
  sqlite3_open((out + "/ros2.db3").c_str(), &db);
  sqlite3_exec(db,
               "PRAGMA page_size=512; CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT "
               "NULL, serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, timestamp INTEGER NOT NULL, "
               "data BLOB NOT NULL);"
               "INSERT INTO topics VALUES (1, '/imu0', 'sensor_msgs/msg/Imu', 'cdr', '');",
               nullptr, nullptr, nullptr);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (1, ?1, ?2)", -1, &st, nullptr);
  for (int k = 0; k < 4; ++k) {
    sqlite3_bind_int64(st, 1, 1700000000001000000LL + k * 5000000LL);
    sqlite3_bind_blob(st, 2, cdr.data(), static_cast<int>(cdr.size()), SQLITE_STATIC);
    sqlite3_step(st);
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_close(db);
  return 0;
}
