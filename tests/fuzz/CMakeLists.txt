# libFuzzer targets (SN_FUZZ=ON with clang >= 16, in their own build folder;
# scripts/fuzz.sh builds and runs them). Every object is built with
# -fsanitize=fuzzer-no-link (coverage) plus ASan/UBSan; only these link libFuzzer's main.
function(sn_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${F_SOURCES})
  target_link_libraries(${name} PRIVATE ${F_LIBS} sn_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

sn_add_fuzzer(fuzz_recording_reader SOURCES recording_reader_fuzzer.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(fuzz_recording_reader SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
sn_add_fuzzer(fuzz_csv_import SOURCES csv_import_fuzzer.cc LIBS sensornoise::core)
# The two readers of workbench are compiled in directly: they need nothing
# else of sensornoise::workbench, which would bring the fitters, the Kalman layer and Ceres
# into this build for nothing.
sn_add_fuzzer(fuzz_params_yaml SOURCES params_yaml_fuzzer.cc ${PROJECT_SOURCE_DIR}/workbench/params_yaml.cc
  LIBS sensornoise::core yaml-cpp)
sn_add_fuzzer(fuzz_analysis_json SOURCES analysis_json_fuzzer.cc ${PROJECT_SOURCE_DIR}/workbench/result/results_json.cc
  LIBS sensornoise::core nlohmann_json::nlohmann_json)
# The results.json codec, with the few fitters/ and analysers' sources its section codecs call.
sn_add_fuzzer(fuzz_run_result SOURCES run_result_fuzzer.cc
  ${PROJECT_SOURCE_DIR}/workbench/result/run_result_json.cc ${PROJECT_SOURCE_DIR}/workbench/result/results_json.cc
  ${PROJECT_SOURCE_DIR}/workbench/result/fit_json.cc ${PROJECT_SOURCE_DIR}/workbench/result/model_json.cc
  ${PROJECT_SOURCE_DIR}/workbench/result/spec_check.cc ${PROJECT_SOURCE_DIR}/fitters/classical_figures.cc
  LIBS sensornoise::core nlohmann_json::nlohmann_json fmt::fmt)

# The ROS bag readers, every format behind one input (detection by content).
sn_add_fuzzer(fuzz_bag_reader SOURCES bag_reader_fuzzer.cc LIBS sensornoise::bag)
# Writes that target's seed corpus (corpus/bag_reader/README.md); the MCAP
# writer's implementation comes with sn_bag.
pkg_check_modules(SN_SEED_SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
add_executable(make_bag_seeds make_bag_seeds.cc)
target_link_libraries(make_bag_seeds PRIVATE sensornoise::bag sn_ros1 PkgConfig::SN_SEED_SQLITE3)
target_include_directories(make_bag_seeds SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/mcap/include)
target_compile_definitions(make_bag_seeds PRIVATE SN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# All six: `cmake --build build-fuzz --target sn_fuzzers`.
add_custom_target(sn_fuzzers DEPENDS fuzz_recording_reader fuzz_csv_import fuzz_params_yaml fuzz_analysis_json
  fuzz_run_result fuzz_bag_reader)
