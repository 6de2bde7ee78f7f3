// ListRos2SqliteTopics / ReadRos2SqliteImu on .db3 files written with
// libsqlite3 in the rosbag2 sqlite3 schema (tests/bag/bag_writers.h), holding
// the CDR fixtures of tests/data/ros2.
#include "lib/bag/ros2_sqlite_reader.h"

#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>

#include "lib/temporary_folder.h"
#include "tests/bag/bag_writers.h"
#include "tests/bag/ros2_fixtures.h"

namespace sn {
namespace {

namespace fs = std::filesystem;
using test::CollectingSink;
using test::Exec;
using test::ImuFixture;
using test::MessageSpec;
using test::TopicSpec;

constexpr std::int64_t kStart = 1'700'000'000'000'000'000;  // ns
constexpr std::int64_t kStep = 10'000'000;                  // 10 ms: 100 Hz

class Ros2Sqlite : public ::testing::Test {
 protected:
  void SetUp() override {
    auto folder = TemporaryFolder::Create(::testing::TempDir(), "sn-ros2-sqlite-test");
    ASSERT_TRUE(folder) << folder.error().message;
    folder_.emplace(std::move(*folder));
    fixtures_ = test::LoadImuFixtures();
    // /imu: every fixture, 10 ms apart, inserted in reverse so that the
    // reader's timestamp order is not the insertion order. /chatter: another
    // type, 3 messages over 2 s. /quiet: an Imu topic without messages.
    for (std::size_t i = fixtures_.size(); i-- > 0;)
      messages_.push_back({1, kStart + static_cast<std::int64_t>(i) * kStep, fixtures_[i].bytes});
    for (int i = 0; i < 3; ++i)
      messages_.push_back({2, kStart + i * 1'000'000'000LL, {0x00, 0x01, 0x00, 0x00, 1, 0, 0, 0, 0}});
    topics_ = {{1, "/imu", "sensor_msgs/msg/Imu", "cdr"},
               {2, "/chatter", "std_msgs/msg/String", "cdr"},
               {3, "/quiet", "sensor_msgs/msg/Imu", "cdr"}};
  }
  std::string Path(const std::string& name) const { return (folder_->path() / name).string(); }
  std::string WriteDefault(const std::string& name = "bag.db3") {
    test::WriteSqliteBag(Path(name), topics_, messages_);
    return Path(name);
  }

  std::optional<TemporaryFolder> folder_;
  std::vector<ImuFixture> fixtures_;
  std::vector<TopicSpec> topics_;
  std::vector<MessageSpec> messages_;
};

std::string ErrorOf(const Status& s) { return s ? std::string("(no error)") : s.error().message; }

TEST_F(Ros2Sqlite, ListsTopicsWithCountsAndRates) {
  const std::string bag = WriteDefault();
  auto topics = ListRos2SqliteTopics(bag);
  ASSERT_TRUE(topics) << topics.error().message;
  ASSERT_EQ(topics->size(), 3u);
  EXPECT_EQ((*topics)[0].name, "/chatter");
  EXPECT_EQ((*topics)[0].type, "std_msgs/msg/String");
  EXPECT_EQ((*topics)[0].count, 3);
  EXPECT_DOUBLE_EQ((*topics)[0].rate_hz, 1.0);  // 2 intervals over 2 s
  EXPECT_EQ((*topics)[1].name, "/imu");
  EXPECT_EQ((*topics)[1].type, "sensor_msgs/msg/Imu");
  EXPECT_EQ((*topics)[1].count, static_cast<long long>(fixtures_.size()));
  EXPECT_NEAR((*topics)[1].rate_hz, 100.0, 1e-9);
  EXPECT_EQ((*topics)[2].name, "/quiet");
  EXPECT_EQ((*topics)[2].count, 0);
  EXPECT_EQ((*topics)[2].rate_hz, 0.0);
}

TEST_F(Ros2Sqlite, StreamsInTimestampOrderWithBothStamps) {
  const std::string bag = WriteDefault();
  const auto size = fs::file_size(bag);
  const auto mtime = fs::last_write_time(bag);
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(bag, "/imu", sink);
  ASSERT_TRUE(ok) << ErrorOf(ok);
  ASSERT_EQ(sink.received.size(), fixtures_.size());
  for (std::size_t i = 0; i < fixtures_.size(); ++i) {
    const auto& got = sink.received[i];
    EXPECT_EQ(got.message.receive_stamp_ns, kStart + static_cast<std::int64_t>(i) * kStep);
    test::ExpectImuEquals(fixtures_[i], got.message, got.frame_id);
  }
  // Read-only and immutable: the file unchanged, no journal or WAL beside it.
  EXPECT_EQ(fs::file_size(bag), size);
  EXPECT_EQ(fs::last_write_time(bag), mtime);
  EXPECT_FALSE(fs::exists(bag + "-journal"));
  EXPECT_FALSE(fs::exists(bag + "-wal"));
  EXPECT_FALSE(fs::exists(bag + "-shm"));
}

TEST_F(Ros2Sqlite, PathsThatNeedUriEscaping) {
  const std::string bag = WriteDefault("a bag?with#odd%chars.db3");
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(bag, "/imu", sink);
  ASSERT_TRUE(ok) << ErrorOf(ok);
  EXPECT_EQ(sink.received.size(), fixtures_.size());
}

TEST_F(Ros2Sqlite, EmptyTopicGivesNoMessages) {
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(WriteDefault(), "/quiet", sink);
  ASSERT_TRUE(ok) << ErrorOf(ok);
  EXPECT_TRUE(sink.received.empty());
}

TEST_F(Ros2Sqlite, MissingTopicNamesTheImuTopics) {
  const std::string bag = WriteDefault();
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(bag, "/imu_typo", sink);
  ASSERT_FALSE(ok);
  EXPECT_EQ(ok.error().code, ErrorCode::kInput);
  const std::string& why = ok.error().message;
  EXPECT_NE(why.find(bag), std::string::npos) << why;
  EXPECT_NE(why.find("'/imu_typo'"), std::string::npos) << why;
  EXPECT_NE(why.find("'/imu', '/quiet'"), std::string::npos) << why;
  EXPECT_EQ(why.find("/chatter"), std::string::npos) << why;

  test::WriteSqliteBag(Path("no_imu.db3"), {{2, "/chatter", "std_msgs/msg/String", "cdr"}}, {});
  const Status none = ReadRos2SqliteImu(Path("no_imu.db3"), "/imu", sink);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("no sensor_msgs/msg/Imu topic"), std::string::npos) << none.error().message;
}

TEST_F(Ros2Sqlite, TopicOfAnotherType) {
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(WriteDefault(), "/chatter", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("'std_msgs/msg/String', not sensor_msgs/msg/Imu"), std::string::npos)
      << ok.error().message;
}

TEST_F(Ros2Sqlite, SerializationFormatOtherThanCdr) {
  topics_[0].format = "rosbag2_test_json";
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(WriteDefault(), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("'rosbag2_test_json'; only cdr"), std::string::npos) << ok.error().message;
  EXPECT_TRUE(sink.received.empty());
}

TEST_F(Ros2Sqlite, GarbageMessageNamesItsIndexAndTheReason) {
  // The third message in timestamp order is garbage.
  for (MessageSpec& m : messages_)
    if (m.topic_id == 1 && m.timestamp == kStart + 2 * kStep) m.data = {0xde, 0xad, 0xbe, 0xef, 0x01};
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(WriteDefault(), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("topic '/imu' message 3: encapsulation header"), std::string::npos)
      << ok.error().message;
  EXPECT_EQ(sink.received.size(), 2u);
}

TEST_F(Ros2Sqlite, SinkErrorsPassUnchanged) {
  CollectingSink sink;
  sink.FailAt(4);
  const Status ok = ReadRos2SqliteImu(WriteDefault(), "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_EQ(ok.error().message, "sink refuses message 4");
}

TEST_F(Ros2Sqlite, TruncatedFileIsOneInputError) {
  const std::string bag = WriteDefault();
  const auto full = test::ReadBytes(bag);
  ASSERT_GT(full.size(), 4096u);
  for (const std::size_t cut :
       {std::size_t{0}, std::size_t{10}, std::size_t{100}, std::size_t{4096}, full.size() / 2, full.size() - 1}) {
    const std::string path = Path("cut_" + std::to_string(cut) + ".db3");
    {
      std::ofstream out(path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(full.data()), static_cast<std::streamsize>(cut));
    }
    auto topics = ListRos2SqliteTopics(path);
    CollectingSink sink;
    const Status read = ReadRos2SqliteImu(path, "/imu", sink);
    if (cut == 0) {
      // An empty file is an empty sqlite database: no rosbag2 tables.
      ASSERT_FALSE(topics);
      EXPECT_NE(topics.error().message.find("not a rosbag2 sqlite3 bag"), std::string::npos) << topics.error().message;
    } else {
      ASSERT_FALSE(topics) << "cut at " << cut;
      EXPECT_NE(topics.error().message.find("truncated"), std::string::npos) << topics.error().message;
    }
    ASSERT_FALSE(read) << "cut at " << cut;
    EXPECT_EQ(read.error().code, ErrorCode::kInput);
    EXPECT_EQ(read.error().message.find('\n'), std::string::npos);
    EXPECT_NE(read.error().message.find(path), std::string::npos);
  }
}

TEST_F(Ros2Sqlite, PageCountOfTheHeaderLargerThanTheFile) {
  // Whole pages, but fewer than the header's in-header database size says.
  const std::string bag = WriteDefault();
  const auto full = test::ReadBytes(bag);
  const std::size_t page = std::size_t{full[16]} << 8 | full[17];
  ASSERT_GT(full.size(), 2 * page);
  {
    std::ofstream out(Path("short.db3"), std::ios::binary);
    out.write(reinterpret_cast<const char*>(full.data()), static_cast<std::streamsize>(full.size() - page));
  }
  auto topics = ListRos2SqliteTopics(Path("short.db3"));
  ASSERT_FALSE(topics);
  EXPECT_NE(topics.error().message.find("a truncated sqlite3 file"), std::string::npos) << topics.error().message;
}

TEST_F(Ros2Sqlite, WriteAheadLogBesideTheBag) {
  const std::string bag = WriteDefault();
  {
    std::ofstream out(bag + "-wal", std::ios::binary);
    out << std::string(32, '\0');
  }
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(bag, "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("write-ahead log"), std::string::npos) << ok.error().message;
}

TEST_F(Ros2Sqlite, SqliteFileThatIsNoBag) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(Path("other.db3").c_str(), &db), SQLITE_OK);
  Exec(db, "CREATE TABLE readings(t INTEGER, v REAL); INSERT INTO readings VALUES (1, 2.5);");
  sqlite3_close(db);
  auto topics = ListRos2SqliteTopics(Path("other.db3"));
  ASSERT_FALSE(topics);
  EXPECT_NE(topics.error().message.find("not a rosbag2 sqlite3 bag"), std::string::npos) << topics.error().message;
  EXPECT_NE(topics.error().message.find("no such table: topics"), std::string::npos) << topics.error().message;
  CollectingSink sink;
  EXPECT_FALSE(ReadRos2SqliteImu(Path("other.db3"), "/imu", sink));
}

// A `messages` (or `topics`) that is a view is a query the file chooses: a
// recursive one once ran until the disk was full. Refused before any query.
TEST_F(Ros2Sqlite, ViewsInPlaceOfTheTablesAreRefusedAtOnce) {
  for (const char* table : {"messages", "topics"}) {
    const std::string bag = WriteDefault(std::string(table) + ".db3");
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(bag.c_str(), &db), SQLITE_OK);
    Exec(db, std::string("ALTER TABLE ") + table + " RENAME TO real_" + table + ";");
    Exec(db, std::string("CREATE VIEW ") + table +
                 " AS WITH RECURSIVE r(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM r) SELECT * FROM real_" + table +
                 ", r;");
    sqlite3_close(db);
    auto topics = ListRos2SqliteTopics(bag);
    ASSERT_FALSE(topics) << table;
    EXPECT_NE(topics.error().message.find(std::string("'") + table + "' is a view, not a table"), std::string::npos)
        << topics.error().message;
    CollectingSink sink;
    const Status read = ReadRos2SqliteImu(bag, "/imu", sink);
    ASSERT_FALSE(read);
    EXPECT_NE(read.error().message.find("is a view"), std::string::npos) << read.error().message;
    EXPECT_TRUE(sink.received.empty());
  }
}

TEST_F(Ros2Sqlite, NotAFileOrNotSqlite) {
  CollectingSink sink;
  const Status missing = ReadRos2SqliteImu(Path("absent.db3"), "/imu", sink);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos) << missing.error().message;
  {
    std::ofstream out(Path("text.db3"));
    out << "time,gyro_x\n0,0.1\n1,0.2\n" << std::string(2000, 'x');
  }
  auto topics = ListRos2SqliteTopics(Path("text.db3"));
  ASSERT_FALSE(topics);
  EXPECT_NE(topics.error().message.find("corrupt or truncated"), std::string::npos) << topics.error().message;
}

TEST_F(Ros2Sqlite, NonBlobDataAndNonIntegerTimestamp) {
  const std::string bag = WriteDefault();
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(bag.c_str(), &db), SQLITE_OK);
  Exec(db, "UPDATE messages SET data = 'text' WHERE topic_id = 1 AND timestamp = " + std::to_string(kStart) + ";");
  sqlite3_close(db);
  CollectingSink sink;
  const Status ok = ReadRos2SqliteImu(bag, "/imu", sink);
  ASSERT_FALSE(ok);
  EXPECT_NE(ok.error().message.find("message 1: data is not a blob"), std::string::npos) << ok.error().message;

  ASSERT_EQ(sqlite3_open(bag.c_str(), &db), SQLITE_OK);
  Exec(db, "UPDATE messages SET timestamp = 'soon' WHERE topic_id = 2;");
  sqlite3_close(db);
  auto topics = ListRos2SqliteTopics(bag);
  ASSERT_FALSE(topics);
  EXPECT_NE(topics.error().message.find("not an integer"), std::string::npos) << topics.error().message;
}

}  // namespace
}  // namespace sn
