# The sensornoise executable: a thin front end, one file per subcommand.
# sn_cli_support holds the file formats the commands share (YAML, JSON,
# atomic writes) so tests can link them.
add_library(sn_cli_support STATIC
  params_yaml.cc
  model_json.cc
  presets.cc
  analysis_flags.cc
  channel_analysis.cc
  channel_fit.cc
  results_json.cc
  params_writer.cc
  fit_json.cc
  validation_json.cc
  validation_step.cc
  truth.cc
  file_digest.cc
)
target_link_libraries(sn_cli_support PUBLIC sensornoise::fitters sensornoise::analyzers sensornoise::kalman sensornoise::core yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE sn_warnings)
target_include_directories(sn_cli_support SYSTEM PUBLIC ${CLI11_INCLUDE_DIR})

add_subdirectory(report)

add_executable(sensornoise
  main.cc
  process_setup.cc
  simulate_command.cc
  info_command.cc
  import_command.cc
  analyze_command.cc
  fit_command.cc
  validate_command.cc
  export_command.cc
  report_command.cc
  run_command.cc
  pipeline.cc
)
target_compile_definitions(sensornoise PRIVATE SN_VERSION="${PROJECT_VERSION}")
target_link_libraries(sensornoise PRIVATE sn_cli_support sensornoise::bag sensornoise::report sensornoise::core sn_warnings fmt::fmt)
target_include_directories(sensornoise SYSTEM PRIVATE ${CLI11_INCLUDE_DIR})
