# Fitter benchmarks (speed and the Monte-Carlo accuracy study);
# included from bench/CMakeLists.txt.
add_executable(sn_fit_bench ${CMAKE_CURRENT_LIST_DIR}/fit_bench.cc)
target_link_libraries(sn_fit_bench PRIVATE sensornoise::fitters benchmark::benchmark sn_warnings)
