# sensornoise::workbench — the jobs the command line, the Python module and the
# fleet runner all run: one channel through the analysers and the fitter, the
# validation step, the whole pipeline, and the result files (params.yaml,
# results.json, the simulator's presets and truth). Never prints: progress goes
# to a caller's callback (progress_note.h).
add_library(sn_workbench STATIC
  tool_version.cc
  model_file_json.cc
  run_result_start.cc
  params_yaml.cc
  presets.cc
  model_simulation.cc
  analysis_settings.cc
  channel_analysis.cc
  channel_fit.cc
  params_writer.cc
  validation_json.cc
  validation_step.cc
  truth.cc
  file_digest.cc
  spec_screening.cc
  record_plan.cc
  stream_feed.cc
  streamed_analysis.cc
  streamed_validation.cc
  pipeline.cc
  demo.cc
)
add_library(sensornoise::workbench ALIAS sn_workbench)
target_compile_definitions(sn_workbench PRIVATE SN_VERSION="${PROJECT_VERSION}")
target_link_libraries(sn_workbench
  PUBLIC sensornoise::fitters sensornoise::analyzers sensornoise::exports sensornoise::kalman sensornoise::report sensornoise::result sensornoise::core
         yaml-cpp nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE sn_warnings)
