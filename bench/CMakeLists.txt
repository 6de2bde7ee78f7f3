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
