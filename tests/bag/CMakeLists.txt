# Bag readers: the ROS 2 CDR decoder, the sqlite3 (.db3) and MCAP storage, and ROS 1 bags.
sn_add_test(cdr_imu_test SOURCES cdr_imu_test.cc LIBS sensornoise::bag)
# The sqlite3 test writes its bags with libsqlite3.
pkg_check_modules(SN_TEST_SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
sn_add_test(ros2_sqlite_test SOURCES ros2_sqlite_test.cc LIBS sensornoise::bag PkgConfig::SN_TEST_SQLITE3)
# bag_writers.h, which it writes its bags with, includes the MCAP writer too.
target_include_directories(ros2_sqlite_test SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
# The MCAP test writes its bags with the vendored library's writer (its
# implementation is compiled into sn_bag, in mcap_bag_reader.cc).
sn_add_test(mcap_bag_test SOURCES mcap_bag_test.cc LIBS sensornoise::bag)
target_include_directories(mcap_bag_test SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
# ROS 1: the test writes its bags with rosbag::Bag (sn_ros1: rosbag and the
# message headers, included as SYSTEM).
sn_add_test(ros1_bag_test SOURCES ros1_bag_test.cc LIBS sensornoise::bag sn_ros1 sn_ros1_compression)
# The recording sink fed by hand, read back with the HDF5 C API.
sn_add_test(imu_recording_sink_test SOURCES imu_recording_sink_test.cc LIBS sensornoise::bag ${HDF5_C_LIBRARIES})
target_include_directories(imu_recording_sink_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
# `import BAG` through the built executable, on bags of each format this test
# writes (rosbag::Bag, libsqlite3, the MCAP writer).
sn_add_test(bag_import_cli_test SOURCES bag_import_cli_test.cc
  LIBS sensornoise::bag sn_ros1 PkgConfig::SN_TEST_SQLITE3 ${HDF5_C_LIBRARIES})
target_include_directories(bag_import_cli_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS}
  ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
add_dependencies(bag_import_cli_test sensornoise)
