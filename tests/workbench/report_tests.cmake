# Tests of the report writer (workbench/report). Included from tests/workbench/CMakeLists.txt.
# The browser check inside report_test renders report.html with headless
# Chromium (scripts/render_report_screenshot.sh); it skips when Chromium is
# absent, except under CI=true where it must run.
sn_add_test(report_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/report_test.cc
  LIBS sensornoise::report nlohmann_json::nlohmann_json
  LABELS report)
target_compile_definitions(report_test PRIVATE
  SN_REPORT_TEST_DATA="${CMAKE_CURRENT_LIST_DIR}/data")
