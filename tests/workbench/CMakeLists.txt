# Tests of the application layer (workbench/): the result and parameter files,
# spec screening, streaming and the report.
# The readers of user files (params.yaml, analysis.json).
sn_add_test(params_file_test SOURCES params_file_test.cc LIBS sensornoise::workbench)
# Spec screening (--spec): the library, and run --spec through the command line.
sn_add_test(spec_screening_test SOURCES spec_screening_test.cc LIBS sensornoise::workbench)
add_dependencies(spec_screening_test sensornoise)
# Streaming a recording larger than --max-memory (docs/streaming.md), forced on a small record.
sn_add_test(streaming_cli_test SOURCES streaming_cli_test.cc LIBS sensornoise::workbench)
add_dependencies(streaming_cli_test sensornoise)
include(report_tests.cmake)
# The one results.json codec: write, read, write gives the same bytes (the demo, a streamed run).
sn_add_test(run_result_test SOURCES run_result_test.cc LIBS sensornoise::result nlohmann_json::nlohmann_json)
add_dependencies(run_result_test sensornoise)
sn_add_test(channel_fit_test SOURCES channel_fit_test.cc LIBS sensornoise::workbench)
