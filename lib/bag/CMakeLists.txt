# sensornoise::bag — ROS bags in: ROS 1 through Debian's librosbag, ROS 2
# sqlite3 (.db3) through libsqlite3 and MCAP through the vendored MCAP library
# (third_party/mcap, which needs liblz4 and libzstd for compressed chunks).
pkg_check_modules(ROSBAG REQUIRED IMPORTED_TARGET rosbag)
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
target_include_directories(sn_bag SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
target_link_libraries(sn_bag PUBLIC sensornoise::core
  PRIVATE sn_warnings PkgConfig::ROSBAG PkgConfig::SQLITE3 PkgConfig::LZ4 PkgConfig::ZSTD)
