# sensornoise::bag — ROS bags in: ROS 1 through Debian's librosbag, ROS 2
# sqlite3 (.db3) through libsqlite3 and MCAP through the vendored MCAP library
# (third_party/mcap, which needs liblz4 and libzstd for compressed chunks).
# Debian's rosbag.pc requires pluginlib.pc, which pluginlib-dev does not ship:
# the libraries are found one by one instead.
find_library(SN_ROSBAG_LIBRARY rosbag REQUIRED)
find_library(SN_ROSBAG_STORAGE_LIBRARY rosbag_storage REQUIRED)
find_library(SN_ROSTIME_LIBRARY rostime REQUIRED)
find_library(SN_CPP_COMMON_LIBRARY cpp_common REQUIRED)
find_library(SN_ROSCPP_SERIALIZATION_LIBRARY roscpp_serialization REQUIRED)
find_path(SN_ROSBAG_INCLUDE_DIR rosbag/bag.h REQUIRED)
find_path(SN_SENSOR_MSGS_INCLUDE_DIR sensor_msgs/Imu.h REQUIRED)
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
pkg_check_modules(LZ4 REQUIRED IMPORTED_TARGET liblz4)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)

add_library(sn_bag STATIC
  bag_import.cc
  imu_recording_sink.cc
  cdr_imu.cc
  ros2_sqlite_reader.cc
  mcap_bag_reader.cc
)
add_library(sensornoise::bag ALIAS sn_bag)
target_include_directories(sn_bag SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include
  ${SN_ROSBAG_INCLUDE_DIR} ${SN_SENSOR_MSGS_INCLUDE_DIR})
target_link_libraries(sn_bag PUBLIC sensornoise::core
  PRIVATE sn_warnings ${SN_ROSBAG_LIBRARY} ${SN_ROSBAG_STORAGE_LIBRARY} ${SN_ROSCPP_SERIALIZATION_LIBRARY} ${SN_ROSTIME_LIBRARY} ${SN_CPP_COMMON_LIBRARY} PkgConfig::SQLITE3 PkgConfig::LZ4 PkgConfig::ZSTD)
