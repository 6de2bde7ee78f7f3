// Writes the inputs of the bag-import benchmark: N sensor_msgs/Imu messages on
// /imu0 at 200 Hz (header stamps 5 ms apart from 1700000000 s; record/log time
// 1 ms after the header stamp), the same samples in every format.
// Usage: make_imu_bags OUTDIR N [FORMAT...]
//   FORMAT: ros1 ros1lz4 mcapzstd mcapnone db3 csv (default: all six)
// Files: OUTDIR/imu_N_<format>.{bag,mcap,db3,csv}. The CSV has the columns
// time,gx,gy,gz,ax,ay,az (time in seconds from the first sample, values %.17g,
// so the doubles are identical to the bags').
#include <rosbag/bag.h>
#include <sqlite3.h>
#include <mcap/writer.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "lib/bag/ros1_message_types.h"

namespace {

constexpr std::uint64_t kStart = 1700000000000000000ULL;
constexpr std::uint64_t kPeriod = 5000000ULL;  // 5 ms
constexpr std::uint64_t kRecordDelay = 1000000ULL;

struct Sample {
  std::uint64_t stamp;
  double g[3];
  double a[3];
};

// Deterministic noise: xorshift64* and a sum of four uniforms (roughly Gaussian).
struct Rng {
  std::uint64_t s = 0x9E3779B97F4A7C15ULL;
  double Uniform() {
    s ^= s >> 12;
    s ^= s << 25;
    s ^= s >> 27;
    return static_cast<double>((s * 2685821657736338717ULL) >> 11) * 0x1.0p-53;
  }
  double Noise() { return (Uniform() + Uniform() + Uniform() + Uniform() - 2.0) * 1.7320508075688772; }
};

Sample MakeSample(Rng& r, std::uint64_t k) {
  Sample s;
  s.stamp = kStart + k * kPeriod;
  const double bias_g[3] = {0.002, -0.001, 0.0005};
  const double bias_a[3] = {0.05, -0.03, 9.81};
  for (int i = 0; i < 3; ++i) s.g[i] = bias_g[i] + 0.004 * r.Noise();
  for (int i = 0; i < 3; ++i) s.a[i] = bias_a[i] + 0.02 * r.Noise();
  return s;
}

// sensor_msgs/msg/Imu in little-endian CDR (lib/bag/cdr_imu.h): encapsulation
// 00 01 00 00, stamp sec/nanosec, frame_id (uint32 length with NUL, chars, NUL),
// padding to 8 (counted after the encapsulation), 37 doubles.
class CdrImu {
 public:
  std::span<const std::uint8_t> Encode(const Sample& s) {
    n_ = 0;
    const std::uint8_t encap[4] = {0, 1, 0, 0};
    Bytes(encap, 4);
    Put<std::int32_t>(static_cast<std::int32_t>(s.stamp / 1000000000ULL));
    Put<std::uint32_t>(static_cast<std::uint32_t>(s.stamp % 1000000000ULL));
    const char frame[] = "imu_link";
    Put<std::uint32_t>(sizeof frame);
    Bytes(frame, sizeof frame);
    while ((n_ - 4) % 8 != 0) b_[n_++] = 0;
    const double orientation[4] = {0, 0, 0, 1};
    for (double v : orientation) Put(v);
    for (int i = 0; i < 9; ++i) Put(i == 0 ? -1.0 : 0.0);  // orientation unknown
    for (double v : s.g) Put(v);
    for (int i = 0; i < 9; ++i) Put(i % 4 == 0 ? 1.6e-5 : 0.0);
    for (double v : s.a) Put(v);
    for (int i = 0; i < 9; ++i) Put(i % 4 == 0 ? 4e-4 : 0.0);
    return {b_.data(), n_};
  }

 private:
  void Bytes(const void* p, std::size_t k) {
    std::memcpy(b_.data() + n_, p, k);
    n_ += k;
  }
  template <class T>
  void Put(T v) {
    Bytes(&v, sizeof(T));
  }
  std::array<std::uint8_t, 512> b_{};  // the message is 324 bytes
  std::size_t n_ = 0;
};

int WriteRos1(const std::string& path, std::uint64_t n, bool lz4) {
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  if (lz4) bag.setCompression(rosbag::compression::LZ4);
  Rng r;
  sn::ros1::Imu m;
  m.header.frame_id = "imu_link";
  m.orientation.w = 1.0;
  m.orientation_covariance[0] = -1.0;
  for (int i = 0; i < 9; i += 4) {
    m.angular_velocity_covariance[i] = 1.6e-5;
    m.linear_acceleration_covariance[i] = 4e-4;
  }
  for (std::uint64_t k = 0; k < n; ++k) {
    const Sample s = MakeSample(r, k);
    m.header.seq = static_cast<std::uint32_t>(k);
    m.header.stamp.fromNSec(s.stamp);
    m.angular_velocity.x = s.g[0];
    m.angular_velocity.y = s.g[1];
    m.angular_velocity.z = s.g[2];
    m.linear_acceleration.x = s.a[0];
    m.linear_acceleration.y = s.a[1];
    m.linear_acceleration.z = s.a[2];
    ros::Time t;
    t.fromNSec(s.stamp + kRecordDelay);
    bag.write("/imu0", t, m);
  }
  bag.close();
  return 0;
}

int WriteMcap(const std::string& path, std::uint64_t n, bool zstd) {
  mcap::McapWriterOptions o("ros2");
  o.compression = zstd ? mcap::Compression::Zstd : mcap::Compression::None;
  mcap::McapWriter w;
  if (!w.open(path, o).ok()) return 1;
  mcap::Schema schema("sensor_msgs/msg/Imu", "ros2msg", std::string("# sensor_msgs/msg/Imu\n"));
  w.addSchema(schema);
  mcap::Channel c("/imu0", "cdr", schema.id);
  w.addChannel(c);
  Rng r;
  CdrImu enc;
  for (std::uint64_t k = 0; k < n; ++k) {
    const Sample s = MakeSample(r, k);
    const auto bytes = enc.Encode(s);
    mcap::Message m;
    m.channelId = c.id;
    m.sequence = static_cast<std::uint32_t>(k);
    m.logTime = s.stamp + kRecordDelay;
    m.publishTime = m.logTime;
    m.data = reinterpret_cast<const std::byte*>(bytes.data());
    m.dataSize = bytes.size();
    if (!w.write(m).ok()) return 1;
  }
  w.close();
  return 0;
}

int WriteDb3(const std::string& path, std::uint64_t n) {
  std::remove(path.c_str());
  sqlite3* db = nullptr;
  if (sqlite3_open(path.c_str(), &db) != SQLITE_OK) return 1;
  // The rosbag2 sqlite3 storage schema (topics, messages) as rosbag2 writes it.
  sqlite3_exec(db,
               "PRAGMA journal_mode=OFF; PRAGMA synchronous=OFF;"
               "CREATE TABLE topics(id INTEGER PRIMARY KEY, name TEXT NOT NULL, type TEXT NOT NULL, "
               "serialization_format TEXT NOT NULL, offered_qos_profiles TEXT NOT NULL);"
               "CREATE TABLE messages(id INTEGER PRIMARY KEY, topic_id INTEGER NOT NULL, "
               "timestamp INTEGER NOT NULL, data BLOB NOT NULL);"
               "CREATE INDEX timestamp_idx ON messages (timestamp ASC);"
               "INSERT INTO topics VALUES (1, '/imu0', 'sensor_msgs/msg/Imu', 'cdr', '');"
               "BEGIN;",
               nullptr, nullptr, nullptr);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "INSERT INTO messages (topic_id, timestamp, data) VALUES (1, ?1, ?2)", -1, &st, nullptr);
  Rng r;
  CdrImu enc;
  for (std::uint64_t k = 0; k < n; ++k) {
    const Sample s = MakeSample(r, k);
    const auto bytes = enc.Encode(s);
    sqlite3_bind_int64(st, 1, static_cast<sqlite3_int64>(s.stamp + kRecordDelay));
    sqlite3_bind_blob(st, 2, bytes.data(), static_cast<int>(bytes.size()), SQLITE_STATIC);
    if (sqlite3_step(st) != SQLITE_DONE) return 1;
    sqlite3_reset(st);
  }
  sqlite3_finalize(st);
  sqlite3_exec(db, "COMMIT;", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  return 0;
}

int WriteCsv(const std::string& path, std::uint64_t n) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return 1;
  std::fputs("time,gx,gy,gz,ax,ay,az\n", f);
  Rng r;
  for (std::uint64_t k = 0; k < n; ++k) {
    const Sample s = MakeSample(r, k);
    const std::uint64_t ms = k * 5;
    std::fprintf(f, "%llu.%03llu,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", static_cast<unsigned long long>(ms / 1000),
                 static_cast<unsigned long long>(ms % 1000), s.g[0], s.g[1], s.g[2], s.a[0], s.a[1], s.a[2]);
  }
  return std::fclose(f) == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: make_imu_bags OUTDIR N [ros1|ros1lz4|mcapzstd|mcapnone|db3|csv...]\n");
    return 2;
  }
  const std::string out = argv[1];
  const std::uint64_t n = std::stoull(argv[2]);
  std::set<std::string> formats;
  for (int i = 3; i < argc; ++i) formats.insert(argv[i]);
  if (formats.empty()) formats = {"ros1", "ros1lz4", "mcapzstd", "mcapnone", "db3", "csv"};
  const std::string base = out + "/imu_" + std::to_string(n) + "_";
  int rc = 0;
  for (const std::string& f : formats) {
    if (f == "ros1")
      rc |= WriteRos1(base + "ros1.bag", n, false);
    else if (f == "ros1lz4")
      rc |= WriteRos1(base + "ros1lz4.bag", n, true);
    else if (f == "mcapzstd")
      rc |= WriteMcap(base + "mcapzstd.mcap", n, true);
    else if (f == "mcapnone")
      rc |= WriteMcap(base + "mcapnone.mcap", n, false);
    else if (f == "db3")
      rc |= WriteDb3(base + "db3.db3", n);
    else if (f == "csv")
      rc |= WriteCsv(base + "csv.csv", n);
    else {
      std::fprintf(stderr, "unknown format %s\n", f.c_str());
      return 2;
    }
  }
  return rc;
}
