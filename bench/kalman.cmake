# Kalman bias-filter benchmarks (1e8-sample filter passes, consistency
# statistics); include from bench/CMakeLists.txt.
add_executable(sn_kalman_bench ${CMAKE_CURRENT_LIST_DIR}/kalman_bench.cc)
target_link_libraries(sn_kalman_bench PRIVATE sensornoise::kalman benchmark::benchmark sn_warnings)
