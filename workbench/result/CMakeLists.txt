# sensornoise::result — the run result (run_result.h) and its one results.json
# codec: the hand-off between the pipeline and every reader of its files (the
# report, the fleet, the Python module).
add_library(sn_result STATIC
  spec_check.cc
  model_json.cc
  results_json.cc
  fit_json.cc
  run_result_json.cc
)
add_library(sensornoise::result ALIAS sn_result)
target_link_libraries(sn_result
  PUBLIC sensornoise::fitters sensornoise::analyzers sensornoise::kalman sensornoise::core nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt sn_warnings)
target_compile_features(sn_result PUBLIC cxx_std_23)
