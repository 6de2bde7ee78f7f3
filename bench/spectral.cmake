# Spectral benchmarks (Welch PSD, spectral lines on 10^8 samples); include from
# bench/CMakeLists.txt.
add_executable(sn_spectral_bench ${CMAKE_CURRENT_LIST_DIR}/spectral_bench.cc)
target_link_libraries(sn_spectral_bench PRIVATE sensornoise::analyzers benchmark::benchmark sn_warnings)
