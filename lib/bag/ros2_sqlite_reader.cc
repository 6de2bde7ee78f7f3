#include "lib/bag/ros2_sqlite_reader.h"

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <span>

#include "lib/bag/cdr_imu.h"
#include "lib/message_text.h"

namespace sn {
namespace {

// rosbag2_storage_sqlite3 (sqlite_storage.cpp) names the ROS 2 type of an Imu
// topic this way and writes only CDR ("cdr", the rmw serialization format).
constexpr std::string_view kImuType = "sensor_msgs/msg/Imu";
constexpr std::string_view kCdr = "cdr";

struct DbClose {
  void operator()(sqlite3* db) const { sqlite3_close(db); }
};
struct StmtFinalize {
  void operator()(sqlite3_stmt* stmt) const { sqlite3_finalize(stmt); }
};
using Db = std::unique_ptr<sqlite3, DbClose>;
using Stmt = std::unique_ptr<sqlite3_stmt, StmtFinalize>;

std::string Where(const std::string& path) { return EscapeControl(path) + ": "; }

// One line for what sqlite reported on `db`. A damaged or cut file shows as
// SQLITE_CORRUPT ("database disk image is malformed": sqlite compares the page
// count of the database header with the file's size when it opens the btree)
// or SQLITE_NOTADB; a sound database without the rosbag2 tables as
// SQLITE_ERROR ("no such table").
std::unexpected<Error> SqliteError(const std::string& path, sqlite3* db, std::string_view doing) {
  const int code = sqlite3_errcode(db) & 0xff;
  const std::string why = std::string(doing) + " (sqlite: " + EscapeControl(sqlite3_errmsg(db)) + ")";
  if (code == SQLITE_CORRUPT || code == SQLITE_NOTADB || code == SQLITE_IOERR)
    return InputError(Where(path) + "a corrupt or truncated sqlite3 file: " + why);
  if (code == SQLITE_ERROR)
    return InputError(Where(path) + "not a rosbag2 sqlite3 bag (tables topics and messages): " + why);
  return InputError(Where(path) + why);
}

// file: URI of `path` with immutable=1 (https://sqlite.org/uri.html): sqlite
// then takes no lock and never looks for or writes a journal or WAL, so a bag
// on read-only media or one another process holds open is read as it is.
std::string ImmutableUri(const std::string& path) {
  std::error_code ec;
  std::string absolute = std::filesystem::absolute(path, ec).string();
  if (ec) absolute = path;
  std::string uri = "file://";  // empty authority, so the path may start with "//"
  for (const char c : absolute) {
    const auto u = static_cast<unsigned char>(c);
    if ((u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || (u >= '0' && u <= '9') || c == '/' || c == '-' ||
        c == '_' || c == '.' || c == '~') {
      uri += c;
    } else {
      char buf[4];
      std::snprintf(buf, sizeof buf, "%%%02X", u);
      uri += buf;
    }
  }
  return uri + "?immutable=1";
}

std::uint32_t BigEndian(const unsigned char* p, int n) {
  std::uint32_t v = 0;
  for (int i = 0; i < n; ++i) v = v << 8 | p[i];
  return v;
}

// sqlite reads a page that the file cuts short as if its missing bytes were
// zeros, so a cut inside the last page could change a message unnoticed. The
// database file format (https://sqlite.org/fileformat.html, 1.3) fixes the
// page size (offset 16, 1 meaning 65536) and, when the change counter at 24
// equals the version-valid-for number at 92, the page count (offset 28): the
// file must hold whole pages, at least that many.
Status CheckWholePages(const std::string& path, std::uintmax_t size) {
  if (size == 0) return {};  // sqlite: an empty file is an empty database
  std::ifstream in(path, std::ios::binary);
  std::array<unsigned char, 100> header{};
  in.read(reinterpret_cast<char*>(header.data()), header.size());
  if (in.gcount() != static_cast<std::streamsize>(header.size()) ||
      std::memcmp(header.data(), "SQLite format 3", 16) != 0)
    return InputError(Where(path) + "a corrupt or truncated sqlite3 file: no complete sqlite3 header");
  std::uint32_t page = BigEndian(&header[16], 2);
  if (page == 1) page = 65536;
  if (page < 512 || (page & (page - 1)) != 0)
    return InputError(Where(path) + "a corrupt sqlite3 file: page size " + std::to_string(page));
  if (size % page != 0)
    return InputError(Where(path) + "a truncated sqlite3 file: " + std::to_string(size) +
                      " bytes are not a whole number of " + std::to_string(page) + "-byte pages");
  const std::uint64_t pages = BigEndian(&header[28], 4);
  if (BigEndian(&header[24], 4) == BigEndian(&header[92], 4) && pages * page > size)
    return InputError(Where(path) + "a truncated sqlite3 file: " + std::to_string(size / page) + " of its " +
                      std::to_string(pages) + " pages");
  return {};
}

Expected<Db> Open(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return InputError(Where(path) + "cannot open: not a file");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return InputError(Where(path) + "cannot open: " + ec.message());
  if (auto ok = CheckWholePages(path, size); !ok) return std::unexpected(ok.error());
  // immutable=1 ignores a write-ahead log; one beside the bag holds messages
  // that the recorder had not yet moved into the database.
  if (const std::uintmax_t wal = std::filesystem::file_size(path + "-wal", ec); !ec && wal > 0)
    return InputError(Where(path) + "has a write-ahead log beside it (" + EscapeControl(path) +
                      "-wal: the recorder did not close the bag); sqlite3 on a copy of both files merges it");
  sqlite3* raw = nullptr;
  const int rc = sqlite3_open_v2(ImmutableUri(path).c_str(), &raw, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr);
  Db db(raw);
  if (rc != SQLITE_OK) {
    if (!db) return InputError(Where(path) + "cannot open as sqlite3 (out of memory)");
    return SqliteError(path, db.get(), "cannot open");
  }
  return db;
}

Expected<Stmt> Prepare(const std::string& path, sqlite3* db, const char* sql, std::string_view doing) {
  sqlite3_stmt* raw = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &raw, nullptr) != SQLITE_OK) {
    sqlite3_finalize(raw);
    return SqliteError(path, db, doing);
  }
  return Stmt(raw);
}

std::string_view ColumnText(sqlite3_stmt* stmt, int column) {
  const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, column));
  if (!text) return {};
  return {text, static_cast<std::size_t>(sqlite3_column_bytes(stmt, column))};
}

// rosbag2's sqlite3 storage creates `topics` and `messages` as tables
// (rosbag2_storage_default_plugins, SqliteStorage::initialize). A view of the
// same name is a query the file chooses: a recursive one never ends, and a
// zeroblob one produces gigabytes from a few kilobytes. Only tables are read,
// and their size is bounded by the file's pages (CheckWholePages).
Status CheckTablesAreTables(const std::string& path, sqlite3* db) {
  for (const char* name : {"topics", "messages"}) {
    auto stmt = Prepare(path, db, "SELECT type FROM sqlite_master WHERE name = ?1", "cannot read the schema");
    if (!stmt) return std::unexpected(stmt.error());
    sqlite3_bind_text(stmt->get(), 1, name, -1, SQLITE_STATIC);
    const int rc = sqlite3_step(stmt->get());
    if (rc == SQLITE_DONE)
      return InputError(Where(path) + "is not a rosbag2 sqlite3 bag (no such table: " + name + ")");
    if (rc != SQLITE_ROW) return SqliteError(path, db, "cannot read the schema");
    const std::string_view type = ColumnText(stmt->get(), 0);
    if (type != "table")
      return InputError(Where(path) + "'" + name + "' is a " + EscapeControl(type) +
                        ", not a table: rosbag2 writes tables, and a view is a query the file chooses (it may "
                        "never end); refused");
  }
  return {};
}

// The bag opened read-only, its two tables checked.
Expected<Db> OpenBag(const std::string& path) {
  auto db = Open(path);
  if (!db) return db;
  if (auto ok = CheckTablesAreTables(path, db->get()); !ok) return std::unexpected(ok.error());
  return db;
}

struct TopicRow {
  std::int64_t id = 0;
  std::string name, type, format;
};

// Every row of `topics`. A NULL name, type or format is not what rosbag2 writes
// (its schema declares them TEXT NOT NULL).
Expected<std::vector<TopicRow>> ReadTopics(const std::string& path, sqlite3* db) {
  auto stmt = Prepare(path, db, "SELECT id, name, type, serialization_format FROM topics ORDER BY id",
                      "cannot read the topics table");
  if (!stmt) return std::unexpected(stmt.error());
  std::vector<TopicRow> rows;
  for (;;) {
    const int rc = sqlite3_step(stmt->get());
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) return SqliteError(path, db, "cannot read the topics table");
    TopicRow row;
    row.id = sqlite3_column_int64(stmt->get(), 0);
    for (int c = 1; c <= 3; ++c)
      if (sqlite3_column_type(stmt->get(), c) != SQLITE_TEXT)
        return InputError(Where(path) + "not a rosbag2 sqlite3 bag: topic id " + std::to_string(row.id) + " has a " +
                          (c == 1   ? "name"
                           : c == 2 ? "type"
                                    : "serialization_format") +
                          " that is not text");
    row.name = ColumnText(stmt->get(), 1);
    row.type = ColumnText(stmt->get(), 2);
    row.format = ColumnText(stmt->get(), 3);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string ImuTopicList(const std::vector<TopicRow>& topics) {
  std::vector<std::string> names;
  for (const TopicRow& t : topics)
    if (t.type == kImuType) names.push_back(t.name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  if (names.empty()) return "the bag has no sensor_msgs/msg/Imu topic";
  std::string text = "its sensor_msgs/msg/Imu topics: ";
  for (std::size_t i = 0; i < names.size() && i < 8; ++i) text += (i ? ", " : "") + Quote(names[i]);
  if (names.size() > 8) text += ", ...";
  return text;
}

}  // namespace

Expected<std::vector<BagTopic>> ListRos2SqliteTopics(const std::string& path) {
  auto db = OpenBag(path);
  if (!db) return std::unexpected(db.error());
  auto topics = ReadTopics(path, db->get());
  if (!topics) return std::unexpected(topics.error());

  // One pass over the messages for every topic's count and span.
  auto stmt = Prepare(path, db->get(),
                      "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp), "
                      "SUM(typeof(timestamp) != 'integer') FROM messages GROUP BY topic_id",
                      "cannot read the messages table");
  if (!stmt) return std::unexpected(stmt.error());
  struct Span {
    long long count = 0;
    std::int64_t first = 0, last = 0;
  };
  std::map<std::int64_t, Span> spans;
  for (;;) {
    const int rc = sqlite3_step(stmt->get());
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) return SqliteError(path, db->get(), "cannot read the messages table");
    const std::int64_t id = sqlite3_column_int64(stmt->get(), 0);
    if (sqlite3_column_int64(stmt->get(), 4) != 0)
      return InputError(Where(path) + "not a rosbag2 sqlite3 bag: messages of topic id " + std::to_string(id) +
                        " with a timestamp that is not an integer");
    spans[id] = Span{sqlite3_column_int64(stmt->get(), 1), sqlite3_column_int64(stmt->get(), 2),
                     sqlite3_column_int64(stmt->get(), 3)};
  }

  std::vector<BagTopic> out;
  for (const TopicRow& row : *topics) {
    BagTopic topic{row.name, row.type, 0, 0.0};
    if (const auto it = spans.find(row.id); it != spans.end()) {
      topic.count = it->second.count;
      // In double: the stamps are the file's, and last - first of two int64
      // stamps can overflow (INT64_MAX - INT64_MIN).
      const double seconds = (static_cast<double>(it->second.last) - static_cast<double>(it->second.first)) * 1e-9;
      if (topic.count >= 2 && seconds > 0) topic.rate_hz = static_cast<double>(topic.count - 1) / seconds;
    }
    out.push_back(std::move(topic));
  }
  std::sort(out.begin(), out.end(), [](const BagTopic& a, const BagTopic& b) { return a.name < b.name; });
  return out;
}

Status ReadRos2SqliteImu(const std::string& path, const std::string& topic, ImuMessageSink& sink) {
  auto db = OpenBag(path);
  if (!db) return std::unexpected(db.error());
  auto topics = ReadTopics(path, db->get());
  if (!topics) return std::unexpected(topics.error());

  bool found = false;
  for (const TopicRow& row : *topics) {
    if (row.name != topic) continue;
    found = true;
    if (row.type != kImuType)
      return InputError(Where(path) + "topic " + Quote(topic) + " is of type " + Quote(row.type) +
                        ", not sensor_msgs/msg/Imu");
    if (row.format != kCdr)
      return InputError(Where(path) + "topic " + Quote(topic) + " is serialized as " + Quote(row.format) +
                        "; only cdr is read");
  }
  if (!found) return InputError(Where(path) + "no topic " + Quote(topic) + " (" + ImuTopicList(*topics) + ")");

  // Step by step in timestamp order (rosbag2 indexes messages by timestamp),
  // one row in memory at a time; id orders messages of equal timestamp as
  // they were written.
  auto stmt = Prepare(path, db->get(),
                      "SELECT timestamp, data FROM messages WHERE topic_id IN "
                      "(SELECT id FROM topics WHERE name = ?1) ORDER BY timestamp, id",
                      "cannot read the messages table");
  if (!stmt) return std::unexpected(stmt.error());
  if (sqlite3_bind_text(stmt->get(), 1, topic.data(), static_cast<int>(topic.size()), SQLITE_TRANSIENT) != SQLITE_OK)
    return SqliteError(path, db->get(), "cannot select the topic's messages");

  const std::string where = Where(path) + "topic " + Quote(topic) + " message ";
  long long number = 0;  // from 1, in timestamp order
  for (;;) {
    const int rc = sqlite3_step(stmt->get());
    if (rc == SQLITE_DONE) break;
    if (rc != SQLITE_ROW) return SqliteError(path, db->get(), "cannot read the messages table");
    ++number;
    if (sqlite3_column_type(stmt->get(), 0) != SQLITE_INTEGER)
      return InputError(where + std::to_string(number) + ": timestamp is not an integer");
    if (sqlite3_column_type(stmt->get(), 1) != SQLITE_BLOB)
      return InputError(where + std::to_string(number) + ": data is not a blob");
    const auto* data = static_cast<const std::uint8_t*>(sqlite3_column_blob(stmt->get(), 1));
    const auto size = static_cast<std::size_t>(sqlite3_column_bytes(stmt->get(), 1));
    ImuMessage message;
    if (auto ok = DecodeCdrImu(std::span<const std::uint8_t>(data, data ? size : 0), message); !ok)
      return InputError(where + std::to_string(number) + ": " + ok.error().message);
    // messages.timestamp is the time the recorder received the message, in ns
    // since the epoch (rosbag2's record time, which its player replays by).
    message.receive_stamp_ns = sqlite3_column_int64(stmt->get(), 0);
    if (auto ok = sink.Add(message); !ok) return ok;
  }
  return {};
}

}  // namespace sn
