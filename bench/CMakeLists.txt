# Benchmarks (Google Benchmark targets). Run them with scripts/bench.sh, which
# also times the real commands end to end; report medians of several runs.
add_executable(sn_foundation_bench foundation_bench.cc)
target_link_libraries(sn_foundation_bench PRIVATE sensornoise::core benchmark::benchmark sn_warnings)

# Each stage keeps its benchmark list in a file of its own.
foreach(stage allan spectral fit kalman)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}.cmake)
    include(${stage}.cmake)
  endif()
endforeach()

# Inputs of the bag-import benchmark (bench/make_imu_bags.cc): N Imu messages
# as ROS 1 (plain, lz4), MCAP (zstd, uncompressed), rosbag2 .db3 and CSV.
pkg_check_modules(SN_BENCH_SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_executable(make_imu_bags make_imu_bags.cc)
target_link_libraries(make_imu_bags PRIVATE sensornoise::bag sn_ros1 PkgConfig::SN_BENCH_SQLITE3)
target_include_directories(make_imu_bags SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
