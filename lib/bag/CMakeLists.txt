# sensornoise::bag — ROS bags in: ROS 1 through Debian's librosbag, ROS 2
# sqlite3 (.db3) through libsqlite3 and MCAP through the vendored MCAP library
# (third_party/mcap, which needs liblz4 and libzstd for compressed chunks).
# Debian's rosbag.pc requires pluginlib.pc, which pluginlib-dev does not ship,
# and its Cflags are escaped ("-I\${prefix}/include"): the ROS 1 pieces are
# found one by one instead. rosbag::Bag and rosbag::View live in
# librosbag_storage (librosbag is the recorder and player, which pull roscpp).
# rosbag/bag.h includes pluginlib/class_loader.hpp (its encryptor plugins),
# which Debian installs one level down (/usr/include/pluginlib/pluginlib) and
# which includes class_loader, ament_index_cpp, rcpputils and rcutils headers
# installed the same way.
find_library(SN_ROSBAG_STORAGE_LIBRARY rosbag_storage REQUIRED)
# The structure check decompresses a ROS 1 bag's bz2 and lz4 chunks with the
# libraries librosbag itself uses (libbz2, and roslz4 for its lz4 framing).
find_package(BZip2 REQUIRED)
find_library(SN_ROSLZ4_LIBRARY roslz4 REQUIRED)
find_path(SN_ROSLZ4_INCLUDE_DIR roslz4/lz4s.h REQUIRED)
add_library(sn_ros1_compression INTERFACE)
target_include_directories(sn_ros1_compression SYSTEM INTERFACE ${SN_ROSLZ4_INCLUDE_DIR})
target_link_libraries(sn_ros1_compression INTERFACE BZip2::BZip2 ${SN_ROSLZ4_LIBRARY})
find_library(SN_ROSTIME_LIBRARY rostime REQUIRED)
find_library(SN_CPP_COMMON_LIBRARY cpp_common REQUIRED)
find_library(SN_ROSCPP_SERIALIZATION_LIBRARY roscpp_serialization REQUIRED)
find_library(SN_CONSOLE_BRIDGE_LIBRARY console_bridge REQUIRED)
find_path(SN_ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
find_path(SN_SENSOR_MSGS_INCLUDE_DIR sensor_msgs/Imu.h REQUIRED)
find_path(SN_PLUGINLIB_INCLUDE_DIR pluginlib/class_loader.hpp PATH_SUFFIXES pluginlib REQUIRED)
find_path(SN_CLASS_LOADER_INCLUDE_DIR class_loader/class_loader.hpp PATH_SUFFIXES class_loader REQUIRED)
find_path(SN_AMENT_INDEX_INCLUDE_DIR ament_index_cpp/get_resource.hpp PATH_SUFFIXES ament_index_cpp REQUIRED)
find_path(SN_RCPPUTILS_INCLUDE_DIR rcpputils/shared_library.hpp PATH_SUFFIXES rcpputils REQUIRED)
find_path(SN_RCUTILS_INCLUDE_DIR rcutils/logging_macros.h PATH_SUFFIXES rcutils REQUIRED)
# What code that includes rosbag and the ROS 1 messages needs (sn_bag, and the
# tests that write bags). SYSTEM: warnings inside ROS headers are not ours.
add_library(sn_ros1 INTERFACE)
target_include_directories(sn_ros1 SYSTEM INTERFACE ${SN_ROSBAG_INCLUDE_DIR} ${SN_SENSOR_MSGS_INCLUDE_DIR}
  ${SN_PLUGINLIB_INCLUDE_DIR} ${SN_CLASS_LOADER_INCLUDE_DIR} ${SN_AMENT_INDEX_INCLUDE_DIR}
  ${SN_RCPPUTILS_INCLUDE_DIR} ${SN_RCUTILS_INCLUDE_DIR})
target_link_libraries(sn_ros1 INTERFACE ${SN_ROSBAG_STORAGE_LIBRARY} ${SN_ROSCPP_SERIALIZATION_LIBRARY}
  ${SN_ROSTIME_LIBRARY} ${SN_CPP_COMMON_LIBRARY} ${SN_CONSOLE_BRIDGE_LIBRARY})
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(sn_bag STATIC
  bag_import.cc
  imu_recording_sink.cc
  cdr_imu.cc
  ros2_sqlite_reader.cc
  mcap_bag_reader.cc
  ros1_bag_reader.cc
  ros1_bag_structure.cc
)
add_library(sensornoise::bag ALIAS sn_bag)
target_include_directories(sn_bag SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
target_link_libraries(sn_bag PUBLIC sensornoise::core
  PRIVATE sn_warnings sn_ros1 yaml-cpp sn_ros1_compression PkgConfig::SQLITE3 PkgConfig::LZ4 PkgConfig::ZSTD)
