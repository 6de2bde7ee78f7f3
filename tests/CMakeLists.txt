include(GoogleTest)
# Reference data is read in place, never copied (its licences are not ours).
set(SN_REFERENCE_DIR "${PROJECT_SOURCE_DIR}/tests/data" CACHE PATH "reference data folder (tests/data: the allantools Stable32/NBS14 files, LGPL-3.0-or-later)")

# sn_add_test(NAME SOURCES a.cc b.cc LIBS lib1 lib2 [LABELS slow])
function(sn_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main sn_warnings)
  target_compile_definitions(${name} PRIVATE
    SN_REFERENCE_DIR="${SN_REFERENCE_DIR}"
    SN_EXECUTABLE="$<TARGET_FILE:sensornoise>"
    SN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}")
endfunction()

add_subdirectory(architecture)
add_subdirectory(lib)
add_subdirectory(kalman)
add_subdirectory(analyzers)
add_subdirectory(fitters)
add_subdirectory(exports)
add_subdirectory(workbench)
add_subdirectory(cli)
add_subdirectory(hostile)
add_subdirectory(bag)
add_subdirectory(consumers)
add_subdirectory(python)
