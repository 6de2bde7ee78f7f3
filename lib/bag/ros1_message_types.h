// The ROS 1 message types the bag reader and its tests instantiate.
//
// The headers that Debian's libsensor-msgs-dev and libstd-msgs-dev generated
// (genmsg/gencpp) spell every string field as
//   std::basic_string<char, std::char_traits<char>,
//                     typename ContainerAllocator::template rebind<char>::other>
// and the default message typedefs (sensor_msgs::Imu = Imu_<std::allocator<void>>)
// therefore need std::allocator<void>::rebind, which C++20 removed (P0619R4;
// allocator_traits::rebind_alloc took its place). This project builds as C++23,
// so the messages are instantiated with RebindAllocator: std::allocator plus
// the member rebind the generated code asks for. The allocator changes neither
// the wire format (ros::serialization is templated on the allocator) nor the
// md5sum and datatype traits that rosbag matches connections against.
#pragma once

#include <memory>

#include <sensor_msgs/Imu.h>

namespace sn::ros1 {

template <class T>
struct RebindAllocator : std::allocator<T> {
  RebindAllocator() noexcept = default;
  template <class U>
  RebindAllocator(const RebindAllocator<U>&) noexcept {}
  template <class U>
  struct rebind {
    using other = RebindAllocator<U>;
  };
};

using Imu = sensor_msgs::Imu_<RebindAllocator<void>>;

}  // namespace sn::ros1
