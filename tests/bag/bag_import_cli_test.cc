// `sensornoise import BAG` run as a user runs it (the built executable), for
// each storage it reads (docs/commands.md, "Importing ROS bags"): a ROS 1 bag
// written with rosbag::Bag, a ROS 2 .db3 and an MCAP file written with
// tests/bag/bag_writers.h, and a ROS 2 bag folder (metadata.yaml beside one
// .mcap). The recording is read back with the HDF5 C API and compared with
// what the test wrote (docs/formats.md, "Recordings from ROS bags"); every
// refusal is one stderr line, the documented exit code, and nothing left in
// the output folder.
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <std_msgs/String.h>
#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "lib/bag/ros1_message_types.h"
#include "tests/bag/bag_writers.h"
#include "tests/bag/h5_read.h"
#include "tests/bag/ros2_fixtures.h"
#include "tests/support/h5_fixture.h"
#include "tests/support/run_command.h"

namespace sn {
namespace {

namespace fs = std::filesystem;
using test::RunSensornoise;
using String1 = std_msgs::String_<ros1::RebindAllocator<void>>;

constexpr std::int64_t kEpoch = 1'700'000'000'123'456'789;  // ns, a header stamp of November 2023
constexpr std::int64_t kPeriod = 5'000'000;                 // 5 ms: 200 Hz
constexpr std::int64_t kSecond = 1'000'000'000;

// One sensor_msgs/Imu message as the test writes it.
struct Sample {
  std::int64_t header_ns = 0, record_ns = 0;
  std::string frame_id;
  std::array<double, 3> gyro{}, accel{};
  bool has_gyro = true, has_accel = true;
};

// A topic of the bag: sensor_msgs/Imu samples, or std_msgs/String messages at
// the given record times. An Imu topic without samples is a connection (ROS 1),
// channel (MCAP) or topics row (sqlite3) without messages.
struct Topic {
  std::string name;
  bool imu = true;
  std::vector<Sample> samples;
  std::vector<std::int64_t> strings;
};

// n messages with header stamps exactly 5 ms apart from `start`; each record
// time 1.5 ms after its header stamp plus up to 1 us of jitter, so that the
// two time sources give different /time.
std::vector<Sample> MakeSamples(int n, std::int64_t start, const std::string& frame, double scale,
                                bool has_accel = true) {
  std::vector<Sample> out;
  for (int i = 0; i < n; ++i) {
    Sample s;
    s.header_ns = start + i * kPeriod;
    s.record_ns = s.header_ns + 1'500'000 + (i * 7919) % 1000;
    s.frame_id = frame;
    s.gyro = {scale * (0.1 + 0.001 * i), -scale * 0.5 + 1e-4 * i, scale * (3.25 - 0.01 * i)};
    s.accel = {0.01 * i, 9.80665 - 1e-3 * i, -scale * 0.2 * i};
    s.has_accel = has_accel;
    out.push_back(s);
  }
  return out;
}

// The default content: /imu (40 messages at 200 Hz) and /status
// (std_msgs/String, 3 messages 1 s apart).
std::vector<Topic> StandardTopics() {
  return {{"/imu", true, MakeSamples(40, kEpoch, "imu_link", 1.0), {}},
          {"/status", false, {}, {kEpoch, kEpoch + kSecond, kEpoch + 2 * kSecond}}};
}

std::uint32_t Sec(std::int64_t ns) { return static_cast<std::uint32_t>(ns / kSecond); }
std::uint32_t Nsec(std::int64_t ns) { return static_cast<std::uint32_t>(ns % kSecond); }

std::vector<char> ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void WriteFile(const fs::path& p, const std::vector<char>& bytes, std::size_t size) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(size));
}
std::vector<std::size_t> FindAll(const std::vector<char>& bytes, std::string_view needle) {
  std::vector<std::size_t> at;
  for (auto it = bytes.begin(); (it = std::search(it, bytes.end(), needle.begin(), needle.end())) != bytes.end(); ++it)
    at.push_back(static_cast<std::size_t>(it - bytes.begin()));
  return at;
}

// One message of any topic, for writing in record-time order.
struct Item {
  std::int64_t record_ns;
  std::size_t topic;
  const Sample* sample;  // null for a std_msgs/String
};
std::vector<Item> InRecordOrder(const std::vector<Topic>& topics) {
  std::vector<Item> items;
  for (std::size_t t = 0; t < topics.size(); ++t) {
    for (const Sample& s : topics[t].samples) items.push_back({s.record_ns, t, &s});
    for (std::int64_t ns : topics[t].strings) items.push_back({ns, t, nullptr});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.record_ns < b.record_ns; });
  return items;
}

// ---------------------------------------------------------------- ROS 1

ros1::Imu ToRos1(const Sample& s) {
  ros1::Imu m;
  m.header.stamp.sec = Sec(s.header_ns);
  m.header.stamp.nsec = Nsec(s.header_ns);
  m.header.frame_id = s.frame_id.c_str();
  m.angular_velocity.x = s.gyro[0];
  m.angular_velocity.y = s.gyro[1];
  m.angular_velocity.z = s.gyro[2];
  m.linear_acceleration.x = s.accel[0];
  m.linear_acceleration.y = s.accel[1];
  m.linear_acceleration.z = s.accel[2];
  // sensor_msgs/Imu.msg: element 0 of a covariance = -1 marks the field absent.
  m.orientation_covariance[0] = -1;
  m.angular_velocity_covariance[0] = s.has_gyro ? 1e-6 : -1;
  m.linear_acceleration_covariance[0] = s.has_accel ? 2e-4 : -1;
  return m;
}

void WriteRos1(const fs::path& p, const std::vector<Topic>& topics) {
  const std::vector<Item> items = InRecordOrder(topics);
  // rosbag::Bag writes a connection record with the connection's first
  // message only. An empty Imu topic is therefore written with one message
  // whose index entry then gets time 0: Bag::open drops index entries before
  // ros::TIME_MIN, which leaves the connection with no message.
  std::vector<std::int64_t> placeholders;
  {
    rosbag::Bag bag;
    bag.open(p.string(), rosbag::bagmode::Write);
    for (const Item& item : items) {
      const ros::Time time(Sec(item.record_ns), Nsec(item.record_ns));
      if (item.sample) {
        bag.write(topics[item.topic].name, time, ToRos1(*item.sample));
      } else {
        String1 s;
        s.data = "ok";
        bag.write(topics[item.topic].name, time, s);
      }
    }
    // Inside the span of the other messages (so no chunk's start or end time)
    // and at an odd nanosecond no other message has.
    const std::int64_t middle = (items.front().record_ns + items.back().record_ns) / 2 + 333;
    for (const Topic& t : topics)
      if (t.imu && t.samples.empty()) {
        const std::int64_t ns = middle + 2 * static_cast<std::int64_t>(placeholders.size());
        placeholders.push_back(ns);
        // Its header stamp 1 ns earlier, so that the record time's 8 bytes occur only where rosbag put them.
        bag.write(t.name, ros::Time(Sec(ns), Nsec(ns)), ToRos1(MakeSamples(1, ns - 1, "x", 1.0)[0]));
      }
    bag.close();
  }
  if (placeholders.empty()) return;
  std::vector<char> bytes = ReadFile(p);
  for (std::int64_t ns : placeholders) {
    // The record time as rosbag stores it (sec, nsec, little endian): in the
    // message record's header after "time=", and in the index entry.
    std::string stamp(8, '\0');
    for (int i = 0; i < 4; ++i) {
      stamp[static_cast<std::size_t>(i)] = static_cast<char>((Sec(ns) >> (8 * i)) & 0xff);
      stamp[static_cast<std::size_t>(4 + i)] = static_cast<char>((Nsec(ns) >> (8 * i)) & 0xff);
    }
    int patched = 0;
    for (std::size_t a : FindAll(bytes, stamp)) {
      if (a >= 5 && std::string_view(bytes.data() + a - 5, 5) == "time=") continue;
      std::fill(bytes.begin() + static_cast<long>(a), bytes.begin() + static_cast<long>(a + 8), '\0');
      ++patched;
    }
    ASSERT_EQ(patched, 1) << "the index entry of the empty topic's placeholder";
  }
  WriteFile(p, bytes, bytes.size());
}

// ---------------------------------------------------------------- ROS 2

std::vector<std::uint8_t> ToCdr(const Sample& s) {
  std::array<double, 37> v{};
  v[3] = 1.0;   // orientation w
  v[4] = -1.0;  // orientation_covariance[0]: no orientation
  for (int i = 0; i < 3; ++i) {
    v[13 + static_cast<std::size_t>(i)] = s.gyro[static_cast<std::size_t>(i)];
    v[25 + static_cast<std::size_t>(i)] = s.accel[static_cast<std::size_t>(i)];
  }
  v[16] = s.has_gyro ? 1e-6 : -1.0;
  v[28] = s.has_accel ? 2e-4 : -1.0;
  return test::CdrImu(static_cast<std::int32_t>(s.header_ns / kSecond), Nsec(s.header_ns), s.frame_id, v);
}

std::string Ros2Type(const Topic& t) { return t.imu ? "sensor_msgs/msg/Imu" : "std_msgs/msg/String"; }

void WriteDb3(const fs::path& p, const std::vector<Topic>& topics) {
  std::vector<test::TopicSpec> specs;
  for (std::size_t t = 0; t < topics.size(); ++t)
    specs.push_back({static_cast<int>(t) + 1, topics[t].name, Ros2Type(topics[t]), "cdr"});
  std::vector<test::MessageSpec> messages;
  for (const Item& item : InRecordOrder(topics))
    messages.push_back(
        {static_cast<int>(item.topic) + 1, item.record_ns, item.sample ? ToCdr(*item.sample) : test::CdrString("ok")});
  test::WriteSqliteBag(p, specs, messages);
}

void WriteMcap(const fs::path& p, const std::vector<Topic>& topics) {
  std::vector<std::pair<std::string, std::string>> channels;
  for (const Topic& t : topics) channels.emplace_back(t.name, Ros2Type(t));
  std::vector<test::McapMessage> messages;
  for (const Item& item : InRecordOrder(topics))
    messages.push_back({item.topic, static_cast<std::uint64_t>(item.record_ns),
                        item.sample ? ToCdr(*item.sample) : test::CdrString("ok")});
  test::WriteMcapBag(p.string(), channels, messages);
}

// metadata.yaml as rosbag2 (Humble, version 5) writes it beside its storage.
void WriteMetadata(const fs::path& folder, const std::string& storage, const std::vector<Topic>& topics) {
  const std::vector<Item> items = InRecordOrder(topics);
  const std::int64_t start = items.front().record_ns, duration = items.back().record_ns - start;
  std::ofstream y(folder / "metadata.yaml");
  y << "rosbag2_bagfile_information:\n  version: 5\n  storage_identifier: mcap\n"
    << "  duration:\n    nanoseconds: " << duration << "\n  starting_time:\n    nanoseconds_since_epoch: " << start
    << "\n  message_count: " << items.size() << "\n  topics_with_message_count:\n";
  for (const Topic& t : topics)
    y << "    - topic_metadata:\n        name: " << t.name << "\n        type: " << Ros2Type(t)
      << "\n        serialization_format: cdr\n        offered_qos_profiles: \"\"\n      message_count: "
      << t.samples.size() + t.strings.size() << "\n";
  y << "  compression_format: \"\"\n  compression_mode: \"\"\n  relative_file_paths:\n    - " << storage
    << "\n  files:\n    - path: " << storage << "\n      starting_time:\n        nanoseconds_since_epoch: " << start
    << "\n      duration:\n        nanoseconds: " << duration << "\n      message_count: " << items.size() << "\n";
}

// ---------------------------------------------------------------- the fixture

enum class Format { kRos1, kDb3, kMcap, kFolder };
const char* FormatText(Format f) {
  switch (f) {
    case Format::kRos1:
      return "ros1";
    case Format::kDb3:
      return "db3";
    case Format::kMcap:
      return "mcap";
    case Format::kFolder:
      return "folder";
  }
  return "unknown";
}
void PrintTo(Format f, std::ostream* os) { *os << FormatText(f); }

struct Bag {
  fs::path arg;      // what the user passes to import
  fs::path storage;  // the file holding the messages
};

class BagImportCli : public ::testing::TestWithParam<Format> {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string("bagcli-") + info->test_suite_name() + "-" + info->name();
    std::replace(name.begin(), name.end(), '/', '-');
    dir_ = test::ScratchDir(name);
    out_ = dir_ / "out";
    fs::create_directories(out_);
    fs::create_directories(dir_ / "bags");
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  Bag Write(const std::vector<Topic>& topics, const std::string& stem = "rec") {
    const fs::path bags = dir_ / "bags";
    switch (GetParam()) {
      case Format::kRos1:
        WriteRos1(bags / (stem + ".bag"), topics);
        return {bags / (stem + ".bag"), bags / (stem + ".bag")};
      case Format::kDb3:
        WriteDb3(bags / (stem + ".db3"), topics);
        return {bags / (stem + ".db3"), bags / (stem + ".db3")};
      case Format::kMcap:
        WriteMcap(bags / (stem + ".mcap"), topics);
        return {bags / (stem + ".mcap"), bags / (stem + ".mcap")};
      case Format::kFolder: {
        const fs::path folder = bags / stem;
        fs::create_directories(folder);
        const std::string storage = stem + "_0.mcap";
        WriteMcap(folder / storage, topics);
        WriteMetadata(folder, storage, topics);
        return {folder, folder / storage};
      }
    }
    return {};
  }

  std::string Out(const std::string& name = "rec.h5") const { return (out_ / name).string(); }

  std::vector<std::string> OutputFolder() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(out_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  // A refusal: the exit code, one line on stderr (naming the storage file for
  // an input error), nothing on stdout, nothing in the output folder but `keep`.
  void ExpectRefused(const test::CommandResult& r, int exit_code, const Bag& bag, const std::string& why,
                     const std::vector<std::string>& keep = {}) const {
    EXPECT_EQ(r.exit_code, exit_code) << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    if (exit_code == 3) {
      EXPECT_NE(r.err.find(bag.storage.filename().string()), std::string::npos) << r.err;
    }
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(OutputFolder(), keep);
  }

  fs::path dir_, out_;
};

std::string Q(const fs::path& p) { return "'" + p.string() + "'"; }

void ExpectSamples(const test::H5Reader& h5, const std::vector<Sample>& want) {
  const test::H5Doubles gyro = h5.Doubles("/gyro");
  ASSERT_TRUE(gyro.found);
  ASSERT_EQ(gyro.dims, (std::vector<hsize_t>{want.size(), 3}));
  EXPECT_EQ(gyro.units, "rad/s");
  const bool accel_written = want.front().has_accel;
  const test::H5Doubles accel = h5.Doubles("/accel");
  ASSERT_EQ(accel.found, accel_written);
  if (accel_written) {
    ASSERT_EQ(accel.dims, (std::vector<hsize_t>{want.size(), 3}));
    EXPECT_EQ(accel.units, "m/s^2");
  }
  for (std::size_t i = 0; i < want.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(gyro.values[3 * i + k], want[i].gyro[k]) << "gyro row " << i << " axis " << k;
      if (accel_written) {
        EXPECT_EQ(accel.values[3 * i + k], want[i].accel[k]) << "accel row " << i << " axis " << k;
      }
    }
}

std::string RootAttribute(const test::H5Reader& h5, const std::string& name) {
  std::string value;
  EXPECT_TRUE(h5.RootAttribute(name, value)) << name;
  return value;
}

// /time: the seconds since the first stamp, exact to double precision
// (docs/formats.md): the double nearest to (stamp - first) / 1e9, which is
// what IEEE 754 division of the two exactly representable numbers gives.
void ExpectTime(const test::H5Reader& h5, const std::vector<std::int64_t>& stamps) {
  const test::H5Doubles time = h5.Doubles("/time");
  ASSERT_TRUE(time.found);
  ASSERT_EQ(time.dims, (std::vector<hsize_t>{stamps.size()}));
  EXPECT_FALSE(time.has_units) << "no units, so it is never taken for a signal";
  for (std::size_t i = 0; i < stamps.size(); ++i)
    EXPECT_EQ(time.values[i], static_cast<double>(stamps[i] - stamps.front()) / 1e9) << "row " << i;
}

TEST_P(BagImportCli, ListShowsEveryTopicWithTypeCountAndRate) {
  const std::vector<Topic> topics = StandardTopics();
  const Bag bag = Write(topics);
  const auto r = RunSensornoise("import " + Q(bag.arg) + " --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(OutputFolder(), std::vector<std::string>{});
  const bool ros1 = GetParam() == Format::kRos1;
  std::istringstream lines(r.out);
  std::string line;
  int imu_lines = 0, status_lines = 0;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> w{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (w.empty()) continue;
    if (w[0] == "/imu") {
      ++imu_lines;
      ASSERT_EQ(w.size(), 5u) << line;
      EXPECT_EQ(w[1], ros1 ? "sensor_msgs/Imu" : "sensor_msgs/msg/Imu");
      EXPECT_EQ(w[2], "40");
      // (count - 1) over the span of the record times, printed with 6 digits.
      const auto& s = topics[0].samples;
      const double rate = 39.0 / (static_cast<double>(s.back().record_ns - s.front().record_ns) * 1e-9);
      EXPECT_NEAR(std::strtod(w[3].c_str(), nullptr), rate, 1e-3) << line;
      EXPECT_EQ(w[4], "(importable)");
    } else if (w[0] == "/status") {
      ++status_lines;
      ASSERT_EQ(w.size(), 4u) << line << ": not importable";
      EXPECT_EQ(w[1], ros1 ? "std_msgs/String" : "std_msgs/msg/String");
      EXPECT_EQ(w[2], "3");
      EXPECT_EQ(w[3], "1");
    }
  }
  EXPECT_EQ(imu_lines, 1) << r.out;
  EXPECT_EQ(status_lines, 1) << r.out;
  EXPECT_NE(r.out.find("2 topics"), std::string::npos) << r.out;
}

TEST_P(BagImportCli, ImportWritesTheRecordingWithHeaderStamps) {
  const std::vector<Topic> topics = StandardTopics();
  const Bag bag = Write(topics);
  const auto r = RunSensornoise("import " + Q(bag.arg) + " -o " + Out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(OutputFolder(), std::vector<std::string>{"rec.h5"});
  {
    const test::H5Reader h5(Out());
    ASSERT_TRUE(h5.ok());
    const auto& want = topics[0].samples;
    ExpectSamples(h5, want);
    std::vector<std::int64_t> stamps;
    for (const Sample& s : want) stamps.push_back(s.header_ns);
    ExpectTime(h5, stamps);
    // Stamps exactly 5 ms apart: row i is i / 200 s, rounded once.
    const test::H5Doubles time = h5.Doubles("/time");
    ASSERT_EQ(time.values.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(time.values[i], static_cast<double>(i) / 200.0) << i;
    EXPECT_EQ(RootAttribute(h5, "ros_topic"), "/imu");
    EXPECT_EQ(RootAttribute(h5, "frame_id"), "imu_link");
    EXPECT_EQ(RootAttribute(h5, "time_source"), "header.stamp");
    EXPECT_EQ(RootAttribute(h5, "time_origin_ns"), std::to_string(kEpoch));
    EXPECT_EQ(RootAttribute(h5, "source"), bag.storage.string());
  }
  const auto info = RunSensornoise("info " + Out());
  EXPECT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("200 Hz"), std::string::npos) << info.out;
}

class PipedBagImportCli : public BagImportCli {};
class BagFolderImportCli : public BagImportCli {};

// A FIFO at `fifo` fed with the bytes of `file` by a background writer: what
// `import <(zcat bag.gz)` or `cat bag | import /dev/stdin` hands the tool,
// a stream that can be read once and never reopened or rewound.
void FeedFifo(const fs::path& fifo, const fs::path& file) {
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0) << fifo;
  ASSERT_EQ(std::system(("cat " + Q(file) + " > " + Q(fifo) + " &").c_str()), 0);
}

TEST_P(PipedBagImportCli, APipedBagIsImportedWhole) {
  const std::vector<Topic> topics = StandardTopics();
  const Bag bag = Write(topics);
  const fs::path fifo = dir_ / "piped";
  FeedFifo(fifo, bag.storage);
  const auto r = RunSensornoise("import " + Q(fifo) + " -o " + Out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(OutputFolder(), std::vector<std::string>{"rec.h5"}) << "the bag's copy is removed";
  const test::H5Reader h5(Out());
  ASSERT_TRUE(h5.ok());
  ExpectSamples(h5, topics[0].samples);
  EXPECT_EQ(RootAttribute(h5, "source"), fifo.string());
}

TEST_P(PipedBagImportCli, APipedTruncatedBagIsRefusedByItsOwnName) {
  const Bag bag = Write(StandardTopics());
  fs::resize_file(bag.storage, fs::file_size(bag.storage) * 2 / 3);
  const fs::path fifo = dir_ / "piped";
  FeedFifo(fifo, bag.storage);
  const auto r = RunSensornoise("import " + Q(fifo) + " -o " + Out());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_EQ(r.err.rfind("sensornoise import: " + fifo.string() + ": ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find("import-spool"), std::string::npos) << "the temporary copy is not the user's name: " << r.err;
  EXPECT_EQ(OutputFolder(), std::vector<std::string>{});
}

// metadata.yaml, the folder's own account of its storage, with the storage
// file named `name` in relative_file_paths.
void RenameStorageInMetadata(const fs::path& folder, const std::string& from, const std::string& to) {
  std::string text = test::Slurp(folder / "metadata.yaml");
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  std::ofstream(folder / "metadata.yaml") << text;
}

TEST_P(BagFolderImportCli, AFolderWhoseMetadataNamesAMissingFileIsRefused) {
  const Bag bag = Write(StandardTopics());
  RenameStorageInMetadata(bag.arg, bag.storage.filename().string(), "rec_1.mcap");
  const auto r = RunSensornoise("import " + Q(bag.arg) + " -o " + Out());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("metadata.yaml: names the storage file 'rec_1.mcap', which is not in the folder"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(OutputFolder(), std::vector<std::string>{});
}

TEST_P(BagFolderImportCli, AFolderIsReadByTheFileItsMetadataNames) {
  const std::vector<Topic> topics = StandardTopics();
  const Bag bag = Write(topics);
  // Another storage file beside it (a copy left by a tool) is not the bag's;
  // bags of format version 1 to 3 name their file with the folder in front.
  fs::copy_file(bag.storage, bag.arg / "backup.mcap");
  const std::string name = bag.storage.filename().string();
  RenameStorageInMetadata(bag.arg, "- " + name, "- rec/" + name);
  const auto r = RunSensornoise("import " + Q(bag.arg) + " -o " + Out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::H5Reader h5(Out());
  ASSERT_TRUE(h5.ok());
  ExpectSamples(h5, topics[0].samples);
  EXPECT_EQ(RootAttribute(h5, "source"), bag.storage.string());
}

TEST_P(BagFolderImportCli, AFolderWhoseMetadataIsNotABagsIsRefused) {
  const Bag bag = Write(StandardTopics());
  for (const std::string text : {"rosbag2_bagfile_information: [1, 2\n", "other: 1\n"}) {
    std::ofstream(bag.arg / "metadata.yaml") << text;
    const auto r = RunSensornoise("import " + Q(bag.arg) + " -o " + Out());
    EXPECT_EQ(r.exit_code, 3) << text << r.err;
    EXPECT_EQ(r.ErrLines(), 1) << r.err;
    EXPECT_NE(r.err.find("metadata.yaml: "), std::string::npos) << r.err;
    EXPECT_EQ(OutputFolder(), std::vector<std::string>{});
  }
}

TEST_P(BagImportCli, StampReceiveTakesTheRecordTimes) {
  const std::vector<Topic> topics = StandardTopics();
  const Bag bag = Write(topics);
  const auto r = RunSensornoise("import " + Q(bag.arg) + " --stamp receive -o " + Out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::H5Reader h5(Out());
  ASSERT_TRUE(h5.ok());
  const auto& want = topics[0].samples;
  ExpectSamples(h5, want);
  std::vector<std::int64_t> stamps;
  for (const Sample& s : want) stamps.push_back(s.record_ns);
  ExpectTime(h5, stamps);
  EXPECT_EQ(RootAttribute(h5, "time_source"), "record time");
  EXPECT_EQ(RootAttribute(h5, "time_origin_ns"), std::to_string(want.front().record_ns));
}

TEST_P(BagImportCli, TopicChoosesAmongTwoImuTopics) {
  std::vector<Topic> topics = StandardTopics();
  // /imu_b: another sensor, without accelerometer (linear_acceleration_covariance[0] = -1).
  topics.push_back({"/imu_b", true, MakeSamples(10, kEpoch + 1'000'000, "imu_b_link", -2.0, false), {}});
  const Bag bag = Write(topics);
  const auto r = RunSensornoise("import " + Q(bag.arg) + " --topic /imu_b -o " + Out());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  {
    const test::H5Reader h5(Out());
    ASSERT_TRUE(h5.ok());
    ExpectSamples(h5, topics[2].samples);
    EXPECT_FALSE(h5.Exists("/accel")) << "a field the messages mark absent is not written";
    EXPECT_EQ(RootAttribute(h5, "ros_topic"), "/imu_b");
    EXPECT_EQ(RootAttribute(h5, "frame_id"), "imu_b_link");
  }
  fs::remove(Out());
  const auto two = RunSensornoise("import " + Q(bag.arg) + " -o " + Out());
  ExpectRefused(two, 3, bag, "--topic");
  EXPECT_NE(two.err.find("'/imu'"), std::string::npos) << two.err;
  EXPECT_NE(two.err.find("'/imu_b'"), std::string::npos) << two.err;
}

TEST_P(BagImportCli, TruncatedBag) {
  const Bag bag = Write(StandardTopics());
  const std::vector<char> bytes = ReadFile(bag.storage);
  WriteFile(bag.storage, bytes, bytes.size() / 2);
  ExpectRefused(RunSensornoise("import " + Q(bag.arg) + " -o " + Out()), 3, bag, "truncated");
}

TEST_P(BagImportCli, TopicOfAnotherType) {
  const Bag bag = Write(StandardTopics());
  const auto r = RunSensornoise("import " + Q(bag.arg) + " --topic /status -o " + Out());
  ExpectRefused(r, 3, bag, GetParam() == Format::kRos1 ? "'std_msgs/String'" : "'std_msgs/msg/String'");
}

TEST_P(BagImportCli, MissingTopic) {
  const Bag bag = Write(StandardTopics());
  const auto r = RunSensornoise("import " + Q(bag.arg) + " --topic /nope -o " + Out());
  ExpectRefused(r, 3, bag, "'/nope'");
  EXPECT_NE(r.err.find("'/imu'"), std::string::npos) << "names the Imu topics: " << r.err;
}

TEST_P(BagImportCli, EmptyImuTopic) {
  std::vector<Topic> topics = StandardTopics();
  topics.push_back({"/quiet", true, {}, {}});
  const Bag bag = Write(topics);
  const auto list = RunSensornoise("import " + Q(bag.arg) + " --list");
  ASSERT_EQ(list.exit_code, 0) << list.err;
  const auto r = RunSensornoise("import " + Q(bag.arg) + " --topic /quiet -o " + Out());
  if (GetParam() == Format::kRos1) {
    // rosbag's View knows a connection by its index entries: one without any
    // is no topic to rosbag (nor to `rosbag info`), so it is not listed and
    // the message is that of a missing topic.
    EXPECT_EQ(list.out.find("/quiet"), std::string::npos) << list.out;
    ExpectRefused(r, 3, bag, "no topic '/quiet'");
  } else {
    EXPECT_NE(list.out.find("/quiet"), std::string::npos) << list.out;
    ExpectRefused(r, 3, bag, "'/quiet' has no messages");
  }
}

TEST_P(BagImportCli, HeaderStampsGoingBackwards) {
  std::vector<Topic> topics = StandardTopics();
  // Message 8 (index 7) carries the header stamp of message 6; record times still increase.
  auto& s = topics[0].samples;
  s[7].header_ns = s[5].header_ns;
  const Bag bag = Write(topics);
  const auto r = RunSensornoise("import " + Q(bag.arg) + " -o " + Out());
  ExpectRefused(r, 3, bag, "message 8: header.stamp");
  EXPECT_NE(r.err.find("--stamp receive"), std::string::npos) << r.err;
  // The record times increase, so --stamp receive imports every message.
  const auto receive = RunSensornoise("import " + Q(bag.arg) + " --stamp receive -o " + Out());
  ASSERT_EQ(receive.exit_code, 0) << receive.err;
  const test::H5Reader h5(Out());
  EXPECT_EQ(h5.Doubles("/time").dims, std::vector<hsize_t>{40});
}

TEST_P(BagImportCli, ExistingOutputIsKeptWithoutForce) {
  const Bag bag = Write(StandardTopics());
  const std::string before = "not a recording, and not to be lost\n";
  std::ofstream(Out(), std::ios::binary) << before;
  const auto r = RunSensornoise("import " + Q(bag.arg) + " -o " + Out());
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("rec.h5"), std::string::npos) << r.err;
  EXPECT_EQ(test::Slurp(Out()), before);
  EXPECT_EQ(OutputFolder(), std::vector<std::string>{"rec.h5"});
  const auto forced = RunSensornoise("import " + Q(bag.arg) + " --force -o " + Out());
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  const test::H5Reader h5(Out());
  ASSERT_TRUE(h5.ok());
  EXPECT_EQ(h5.Doubles("/gyro").dims, (std::vector<hsize_t>{40, 3}));
}

TEST_P(BagImportCli, CsvFlagsOnABagAreAUsageError) {
  const Bag bag = Write(StandardTopics());
  ExpectRefused(RunSensornoise("import " + Q(bag.arg) + " --units deg/s -o " + Out()), 2, bag, "--units");
}

// Chunked storage only: rosbag2's sqlite3 storage has no chunks.
class ChunkedBagImportCli : public BagImportCli {};

TEST_P(ChunkedBagImportCli, UnknownChunkCompression) {
  const Bag bag = Write(StandardTopics());
  std::vector<char> bytes = ReadFile(bag.storage);
  if (GetParam() == Format::kRos1) {
    // Every chunk header's "compression=none" (format 2.0, "Chunk"), same length.
    const auto at = FindAll(bytes, "compression=none");
    ASSERT_FALSE(at.empty());
    for (std::size_t a : at) std::copy_n("zzzz", 4, bytes.begin() + static_cast<long>(a + 12));
  } else {
    // The first "zstd" of the file is the first Chunk record's compression
    // (the Chunk Index records follow the Data section).
    const auto at = FindAll(bytes, "zstd");
    ASSERT_FALSE(at.empty());
    bytes[at.front() + 3] = 'X';
  }
  WriteFile(bag.storage, bytes, bytes.size());
  ExpectRefused(RunSensornoise("import " + Q(bag.arg) + " -o " + Out()), 3, bag,
                GetParam() == Format::kRos1 ? "unknown compression 'zzzz'" : "unknown chunk compression");
}

std::string FormatName(const ::testing::TestParamInfo<Format>& info) { return FormatText(info.param); }

INSTANTIATE_TEST_SUITE_P(Formats, BagImportCli,
                         ::testing::Values(Format::kRos1, Format::kDb3, Format::kMcap, Format::kFolder), FormatName);
// A pipe holds one file; metadata.yaml belongs to a bag folder.
INSTANTIATE_TEST_SUITE_P(Formats, PipedBagImportCli, ::testing::Values(Format::kRos1, Format::kDb3, Format::kMcap),
                         FormatName);
INSTANTIATE_TEST_SUITE_P(Formats, BagFolderImportCli, ::testing::Values(Format::kFolder), FormatName);
INSTANTIATE_TEST_SUITE_P(Formats, ChunkedBagImportCli, ::testing::Values(Format::kRos1, Format::kMcap, Format::kFolder),
                         FormatName);

// ---------------------------------------------------------------- not bags

class ImportNotABag : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::ScratchDir(std::string("bagcli-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(ImportNotABag, ListOnATextLogIsAUsageError) {
  const fs::path csv = dir_ / "log.csv";
  std::ofstream(csv) << "time,gx\n0,1\n0.005,2\n";
  const auto r = RunSensornoise("import " + Q(csv) + " --list");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
  EXPECT_NE(r.err.find("--list"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(ImportNotABag, AFileOfNoBagFormatIsImportedAsText) {
  // Named like a bag, but its first bytes are no bag's: a text log.
  const fs::path csv = dir_ / "log.bag";
  std::ofstream(csv) << "time,gx,gy,gz\n0,0.5,-0.25,1\n0.005,0.75,-0.5,2\n0.01,1,-0.75,3\n";
  const fs::path rec = dir_ / "rec.h5";
  const auto r = RunSensornoise("import " + Q(csv) + " --units rad/s -o " + Q(rec));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = RunSensornoise("info " + Q(rec) + " --json");
  ASSERT_EQ(info.exit_code, 0) << info.err;
  EXPECT_NE(info.out.find("\"gx\""), std::string::npos) << info.out;
  const test::H5Reader h5(rec.string());
  ASSERT_TRUE(h5.ok());
  std::string topic;
  EXPECT_FALSE(h5.RootAttribute("ros_topic", topic)) << "not imported as a bag";
}

TEST_F(ImportNotABag, APipedTextLogLosesNoRow) {
  // Longer than any stream buffer, so that a reader reopening the pipe after
  // sniffing its first bytes would lose rows and take a data row for the header.
  const fs::path csv = dir_ / "log.csv";
  const int rows = 3000;
  {
    std::ofstream out(csv);
    out << "time,gx,gy,gz\n";
    for (int i = 0; i < rows; ++i) out << i * 0.01 << "," << i << ",0.5,-0.25\n";
  }
  const fs::path fifo = dir_ / "piped.csv";
  FeedFifo(fifo, csv);
  const fs::path rec = dir_ / "rec.h5";
  const auto r = RunSensornoise("import " + Q(fifo) + " --units rad/s -o " + Q(rec));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const test::H5Reader h5(rec.string());
  ASSERT_TRUE(h5.ok());
  const test::H5Doubles gyro = h5.Doubles("/gyro");
  ASSERT_TRUE(gyro.found);
  ASSERT_EQ(gyro.dims, (std::vector<hsize_t>{static_cast<hsize_t>(rows), 3}));
  for (int i = 0; i < rows; ++i) ASSERT_EQ(gyro.values[3 * i], i) << "row " << i;
  EXPECT_EQ(RootAttribute(h5, "source"), fifo.string());
}

TEST_F(ImportNotABag, ListOfAPipedTextLogIsAUsageError) {
  const fs::path csv = dir_ / "log.csv";
  std::ofstream(csv) << "time,gx\n0,1\n0.005,2\n";
  const fs::path fifo = dir_ / "piped";
  FeedFifo(fifo, csv);
  const auto r = RunSensornoise("import " + Q(fifo) + " --list");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.ErrLines(), 1) << r.err;
}

// The CDR encoder of tests/bag/bag_writers.h against the fixture bytes that
// @foxglove/rosmsg2-serialization wrote (tests/data/ros2): the ROS 2 bags above
// are only as right as it is.
TEST(BagWriters, CdrImuEncodesTheFixturesByteForByte) {
  const auto fixtures = test::LoadImuFixtures();
  ASSERT_FALSE(fixtures.empty());
  for (const auto& f : fixtures) EXPECT_EQ(test::CdrImu(f.sec, f.nanosec, f.frame_id, f.values), f.bytes) << f.name;
}

}  // namespace
}  // namespace sn
