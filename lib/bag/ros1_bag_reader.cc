#include "lib/bag/ros1_bag_reader.h"

#include <sys/stat.h>

#include <cstdint>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <new>
#include <set>
#include <string_view>
#include <utility>

#include <console_bridge/console.h>
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <rosbag/query.h>
#include <rosbag/view.h>

#include "lib/bag/ros1_bag_structure.h"
#include "lib/bag/ros1_message_types.h"
#include "lib/message_text.h"
#include "lib/upstream_parse_guard.h"

namespace sn {
namespace {

constexpr std::string_view kImuType = "sensor_msgs/Imu";

// rosbag_storage logs through console_bridge, not rosconsole: its
// CONSOLE_BRIDGE_logWarn/logError calls go to stderr by default (a corrupt
// index gives "Index entry for topic ... contains invalid time ..."). Library
// code does not print (lib/error.h), so console_bridge's process-wide level is
// set to LOG_NONE once, before the first bag is opened; what went wrong reaches
// the user through the exception rosbag throws instead.
void SilenceRosbagLog() {
  static std::once_flag once;
  std::call_once(once, [] { console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE); });
}

// ROS 1 time (sec, nsec) as nanoseconds: both are uint32, so the result fits
// int64 (at most 4.3e18) even for an nsec outside [0, 1e9) that a foreign
// writer left unnormalised.
std::int64_t Nanoseconds(std::uint32_t sec, std::uint32_t nsec) {
  return static_cast<std::int64_t>(sec) * 1'000'000'000 + static_cast<std::int64_t>(nsec);
}

std::string FileText(const std::string& path) { return EscapeControl(path); }

// "'/a', '/b'" for at most eight names.
std::string NameList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size() && i < 8; ++i) out += (i ? ", " : "") + Quote(names[i]);
  if (names.size() > 8) out += ", ...";
  return out;
}

// An exception text of rosbag (which may quote bytes of the file) as a clipped
// one-line piece of an error message.
std::string What(const std::exception& e) { return Clip(e.what(), 120); }

// rosbag reports problems only by throwing (rosbag/exceptions.h); they, and
// whatever ros::serialization or the allocator throw, stop at this boundary
// and become input errors that name the file.
template <class Body>
auto Guarded(const std::string& path, Body&& body) -> decltype(body()) {
  // librosbag trusts the offsets and sizes inside a bag's chunks: a crash
  // inside it on a corrupt file is reported as that file's input error
  // (lib/upstream_parse_guard.h).
  UpstreamParseScope parsing("librosbag", path.c_str());
  try {
    return body();
  } catch (const rosbag::BagUnindexedException&) {
    // The file header's index_pos is 0 until Bag::close writes the index
    // (ROS bag format 2.0, "Bag header"): the recorder did not end cleanly.
    return InputError(FileText(path) +
                      ": a ROS 1 bag without its index (the recording did not end cleanly; "
                      "'rosbag reindex' can rebuild it)");
  } catch (const rosbag::BagException& e) {
    // decompressChunk throws BagFormatException("Unknown compression: <name>")
    // for a chunk that is neither "none", "bz2" nor "lz4" (format 2.0, "Chunk").
    constexpr std::string_view kUnknown = "Unknown compression: ";
    constexpr std::string_view kNoOpen = "Error opening file";  // ChunkedFile::open: fopen failed
    const std::string_view what = e.what();
    if (what.starts_with(kNoOpen)) return InputError(FileText(path) + ": cannot open the file");
    if (what.starts_with(kUnknown))
      return InputError(FileText(path) + ": a chunk of unknown compression " + Quote(what.substr(kUnknown.size())) +
                        " (ROS 1 bags know none, bz2 and lz4)");
    return InputError(FileText(path) + ": not a readable ROS 1 bag (truncated or corrupt): " + What(e));
  } catch (const std::bad_alloc&) {
    return InputError(FileText(path) + ": a corrupt ROS 1 bag (a record larger than the memory available)");
  } catch (const std::exception& e) {
    return InputError(FileText(path) + ": a corrupt ROS 1 bag: " + What(e));
  }
}

// rosbag says neither why a file did not open nor that it is a folder (which
// fopen opens, and whose first read then fails as "Error reading version line").
Status CheckFile(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status))
    return InputError(FileText(path) + ": cannot open: " + (ec ? ec.message() : "no such file"));
  if (std::filesystem::is_directory(status)) return InputError(FileText(path) + ": a folder, not a ROS 1 bag");
  return {};
}

// Opened after construction, not through Bag(path): a constructor that throws
// runs no destructor, and by the time a truncated index makes Bag::openRead
// throw it has new'd a ConnectionInfo for each connection record read, which
// only Bag::close (called by ~Bag) deletes. A Bag that exists before open is
// destroyed, and its connections freed, whatever open throws.
void OpenForReading(rosbag::Bag& bag, const std::string& path) { bag.open(path, rosbag::bagmode::Read); }

// The Imu topics of the bag, sorted by name, for "no such topic" messages.
std::vector<std::string> ImuTopics(const rosbag::Bag& bag) {
  rosbag::View all(bag);
  std::set<std::string> names;
  for (const rosbag::ConnectionInfo* c : all.getConnections())
    if (c->datatype == kImuType) names.insert(c->topic);
  return {names.begin(), names.end()};
}

thread_local Ros1StructureMemo* t_memo = nullptr;

// The structure check, or, inside a Ros1StructureMemo, nothing for the file
// that passed it there, unchanged since (the same device, inode, size and
// modification time).
Status CheckStructureOnce(const std::string& path) {
  if (t_memo == nullptr) return CheckRos1BagStructure(path);
  const auto identify = [&]() -> std::optional<Ros1StructureMemo::Identity> {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
    return Ros1StructureMemo::Identity{
        static_cast<std::uint64_t>(st.st_dev), static_cast<std::uint64_t>(st.st_ino),
        static_cast<std::int64_t>(st.st_size),
        static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec};
  };
  const auto before = identify();
  if (before && t_memo->checked == before) return {};
  if (Status ok = CheckRos1BagStructure(path); !ok) return ok;
  if (before && identify() == before) t_memo->checked = before;
  return {};
}

}  // namespace

Ros1StructureMemo::Ros1StructureMemo() : previous_(std::exchange(t_memo, this)) {}
Ros1StructureMemo::~Ros1StructureMemo() { t_memo = previous_; }

Expected<std::vector<BagTopic>> ListRos1Topics(const std::string& path) {
  SilenceRosbagLog();
  if (Status ok = CheckFile(path); !ok) return std::unexpected(ok.error());
  if (Status ok = CheckStructureOnce(path); !ok) return std::unexpected(ok.error());
  return Guarded(path, [&]() -> Expected<std::vector<BagTopic>> {
    // Bag::open reads the connection records, the chunk infos and every
    // chunk's index records (format 2.0, "Index data"); no message is read or
    // deserialised below: View::size and the begin/end times come from that index.
    rosbag::Bag bag;
    OpenForReading(bag, path);
    rosbag::View all(bag);
    // One topic may have several connections (several publishers, or a type
    // that changed midway): they are one entry, with every type they carry.
    std::map<std::string, std::set<std::string>> types;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic].insert(c->datatype);
    std::vector<BagTopic> topics;
    topics.reserve(types.size());
    for (const auto& [name, datatypes] : types) {
      BagTopic topic;
      topic.name = name;
      for (const std::string& t : datatypes) topic.type += (topic.type.empty() ? "" : ",") + t;
      rosbag::View view(bag, rosbag::TopicQuery(name));
      topic.count = view.size();
      if (topic.count >= 2) {
        const ros::Time first = view.getBeginTime();
        const ros::Time last = view.getEndTime();
        const std::int64_t span_ns = Nanoseconds(last.sec, last.nsec) - Nanoseconds(first.sec, first.nsec);
        // All records at one instant give no rate (0, as for a single message).
        if (span_ns > 0) topic.rate_hz = static_cast<double>(topic.count - 1) / (static_cast<double>(span_ns) * 1e-9);
      }
      topics.push_back(std::move(topic));
    }
    return topics;
  });
}

Status ReadRos1Imu(const std::string& path, const std::string& topic, ImuMessageSink& sink) {
  SilenceRosbagLog();
  if (Status ok = CheckFile(path); !ok) return ok;
  if (Status ok = CheckStructureOnce(path); !ok) return ok;
  return Guarded(path, [&]() -> Status {
    // Memory: Bag::open loads the whole index, one std::multiset<IndexEntry>
    // node per message (about 64 bytes, no message data), and Bag keeps one
    // decompressed chunk at a time; the View iterator holds one
    // MessageInstance, and each message is deserialised, handed on and
    // dropped before the next.
    rosbag::Bag bag;
    OpenForReading(bag, path);
    rosbag::View view(bag, rosbag::TopicQuery(topic));
    const std::vector<const rosbag::ConnectionInfo*> connections = view.getConnections();
    if (connections.empty()) {
      const std::vector<std::string> imu = ImuTopics(bag);
      if (imu.empty())
        return InputError(FileText(path) + ": no topic " + Quote(topic) + " and no sensor_msgs/Imu topic in the bag");
      return InputError(FileText(path) + ": no topic " + Quote(topic) +
                        "; its sensor_msgs/Imu topics: " + NameList(imu));
    }
    for (const rosbag::ConnectionInfo* c : connections)
      if (c->datatype != kImuType)
        return InputError(FileText(path) + ": topic " + Quote(topic) + " is of type " + Quote(c->datatype) +
                          ", not sensor_msgs/Imu");

    long long index = 0;  // of the message in the topic, for messages
    for (const rosbag::MessageInstance& instance : view) {
      boost::shared_ptr<ros1::Imu> imu;
      try {
        // Null when the connection's md5sum is not sensor_msgs/Imu's: the
        // same type name with another definition (MessageInstance::isType).
        imu = instance.instantiate<ros1::Imu>();
      } catch (const rosbag::BagException&) {
        throw;  // the chunk, not the message: reported by Guarded
      } catch (const std::exception& e) {
        // ros::serialization::StreamOverrunException: the record is shorter
        // than a sensor_msgs/Imu.
        return InputError(FileText(path) + ": message " + std::to_string(index) + " of topic " + Quote(topic) +
                          " does not deserialise as sensor_msgs/Imu: " + What(e));
      }
      if (!imu)
        return InputError(FileText(path) + ": message " + std::to_string(index) + " of topic " + Quote(topic) +
                          " does not deserialise as sensor_msgs/Imu: its definition's md5sum " +
                          Quote(instance.getMD5Sum()) + " is not " +
                          Quote(ros::message_traits::MD5Sum<ros1::Imu>::value()));
      ImuMessage message;
      message.header_stamp_ns = Nanoseconds(imu->header.stamp.sec, imu->header.stamp.nsec);
      const ros::Time record = instance.getTime();
      message.receive_stamp_ns = Nanoseconds(record.sec, record.nsec);
      message.frame_id = std::string_view(imu->header.frame_id.data(), imu->header.frame_id.size());
      message.angular_velocity = {imu->angular_velocity.x, imu->angular_velocity.y, imu->angular_velocity.z};
      message.linear_acceleration = {imu->linear_acceleration.x, imu->linear_acceleration.y,
                                     imu->linear_acceleration.z};
      // sensor_msgs/Imu.msg: "If you have no estimate for one of the data
      // elements (e.g. your IMU doesn't produce an orientation estimate),
      // please set element 0 of the associated covariance matrix to -1".
      message.has_angular_velocity = imu->angular_velocity_covariance[0] != -1.0;
      message.has_linear_acceleration = imu->linear_acceleration_covariance[0] != -1.0;
      // The sink is our code: a crash there is ours, not librosbag's.
      Status added = [&] {
        UpstreamParseScope ours(nullptr, nullptr);
        return sink.Add(message);
      }();
      if (!added) return added;
      ++index;
    }
    return {};
  });
}

}  // namespace sn
