# Allan-family benchmark (included by bench/CMakeLists.txt when present).
add_executable(sn_allan_bench allan_bench.cc)
target_link_libraries(sn_allan_bench PRIVATE sensornoise::analyzers benchmark::benchmark sn_warnings)
