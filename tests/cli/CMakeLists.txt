# Tests of the command line, run against the built executable.
sn_add_test(cli_foundation_test SOURCES cli_foundation_test.cc LIBS sensornoise::core nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES})
target_include_directories(cli_foundation_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
add_dependencies(cli_foundation_test sensornoise)
sn_add_test(cli_pipeline_test SOURCES cli_pipeline_test.cc LIBS sensornoise::core nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES}
  LABELS slow)
target_include_directories(cli_pipeline_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
add_dependencies(cli_pipeline_test sensornoise)
# Real recordings (found through SN_REAL_DATA_DIR; skipped with the reason when absent).
sn_add_test(real_sensor_test SOURCES real_sensor_test.cc LIBS sensornoise::result nlohmann_json::nlohmann_json LABELS heavy)
add_dependencies(real_sensor_test sensornoise)
sn_add_test(short_record_test SOURCES short_record_test.cc LIBS sensornoise::core nlohmann_json::nlohmann_json)
add_dependencies(short_record_test sensornoise)
# results.json against its JSON Schema (docs/results.schema.json), with Debian's python3 and python3-jsonschema.
find_program(SN_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SN_SYSTEM_PYTHON)
  add_test(NAME ResultsSchema.RunOutputsValidate
           COMMAND ${SN_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/validate_results_schema.py
                   $<TARGET_FILE:sensornoise> ${PROJECT_SOURCE_DIR}/docs/results.schema.json)
  set_tests_properties(ResultsSchema.RunOutputsValidate PROPERTIES SKIP_RETURN_CODE 77 LABELS slow)
endif()
# Hostile input through the command line.
sn_add_test(hostile_input_test SOURCES hostile_input_test.cc LIBS sensornoise::core nlohmann_json::nlohmann_json yaml-cpp ${HDF5_C_LIBRARIES})
target_include_directories(hostile_input_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
add_dependencies(hostile_input_test sensornoise)
sn_add_test(export_cli_test SOURCES export_cli_test.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(export_cli_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
add_dependencies(export_cli_test sensornoise)
sn_add_test(import_cli_test SOURCES import_cli_test.cc LIBS sensornoise::core ${HDF5_C_LIBRARIES})
target_include_directories(import_cli_test SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
add_dependencies(import_cli_test sensornoise)
# The fleet command, in one process and on MPI ranks.
# The fleet test runs 20 units four times over and checks verdicts against the
# truth statistically: heavy (Release speed; not repeated under the sanitizers).
# One ctest entry for the whole suite: its fixture simulates and runs the
# reference fleet once for all five tests (per-test discovery would redo it).
add_executable(fleet_cli_test fleet_cli_test.cc)
target_link_libraries(fleet_cli_test PRIVATE sensornoise::core nlohmann_json::nlohmann_json GTest::gtest_main sn_warnings)
target_compile_definitions(fleet_cli_test PRIVATE SN_EXECUTABLE="$<TARGET_FILE:sensornoise>")
add_test(NAME Fleet.EndToEnd COMMAND fleet_cli_test)
set_tests_properties(Fleet.EndToEnd PROPERTIES LABELS heavy)
add_dependencies(fleet_cli_test sensornoise)
if(SN_MPI)
  target_compile_definitions(fleet_cli_test PRIVATE SN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
sn_add_test(plan_cli_test SOURCES plan_cli_test.cc LIBS sensornoise::core nlohmann_json::nlohmann_json)
add_dependencies(plan_cli_test sensornoise)
