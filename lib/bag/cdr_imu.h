// sensor_msgs/msg/Imu in CDR, the ROS 2 wire and bag encoding (OMG DDS-XTYPES
// 1.3 / CDR of OMG CORBA 3.0 chapter 15, as used by rmw through Fast-CDR): a
// 4-byte encapsulation header (0x00 0x00 big-endian CDR, 0x00 0x01 little-
// endian), then the fields in declaration order, each primitive aligned to its
// own size counted from the end of the encapsulation header.
#pragma once

#include <cstdint>
#include <span>

#include "lib/bag/imu_message.h"
#include "lib/error.h"

namespace sn {

/// Decodes `bytes` into `out` (stamps: header.stamp only; frame_id points into
/// `bytes`). Input error, naming the field, for a buffer that ends early, an
/// unknown encapsulation, a frame_id without its terminating NUL, or bytes left
/// over that cannot be alignment padding.
Status DecodeCdrImu(std::span<const std::uint8_t> bytes, ImuMessage& out);

}  // namespace sn
