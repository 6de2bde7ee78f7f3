// ROS 1 bags (format 2.0) through Debian's librosbag (rosbag::Bag, rosbag::View).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lib/bag/imu_message.h"
#include "lib/error.h"

namespace sn {

/// Every connection's topic with its type, message count and rate, sorted by name.
/// Input error (one line naming the file) for a file that is not a readable bag.
Expected<std::vector<BagTopic>> ListRos1Topics(const std::string& path);

/// Streams the messages of `topic` to `sink` in record-time order, one at a
/// time (memory does not grow with the bag). Input errors: no such topic (the
/// message names the Imu topics there are), a topic whose type is not
/// sensor_msgs/Imu, a message that does not deserialise, a truncated or
/// corrupt bag, unknown chunk compression. The sink's errors are passed on.
Status ReadRos1Imu(const std::string& path, const std::string& topic, ImuMessageSink& sink);

/// While one exists on the calling thread, a bag that passed the structure
/// check (lib/bag/ros1_bag_structure.h) is not checked again unless it
/// changed: an import lists the topics, then reads one, and the check reads
/// (and decompresses) the whole bag each time.
class Ros1StructureMemo {
 public:
  Ros1StructureMemo();
  ~Ros1StructureMemo();
  Ros1StructureMemo(const Ros1StructureMemo&) = delete;
  Ros1StructureMemo& operator=(const Ros1StructureMemo&) = delete;

  struct Identity {
    std::uint64_t device = 0, inode = 0;
    std::int64_t size = 0, modified_ns = 0;
    bool operator==(const Identity&) const = default;
  };
  std::optional<Identity> checked;  ///< the file that passed

 private:
  Ros1StructureMemo* previous_;
};

}  // namespace sn
