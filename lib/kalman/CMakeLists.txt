# sensornoise::kalman — exact discretisation, the bias Kalman filter, consistency
# tests, the verdict and the filter-parameter export.
add_library(sn_kalman STATIC
  flicker_fit.cc
  bias_model.cc
  bias_filter.cc
  consistency.cc
  verdict.cc
  validate_channel.cc
  filter_export.cc
  export_text.cc
  autopilot_ranges.cc
  export_kalibr.cc
  export_autopilot.cc
  export_gazebo.cc
  export_json.cc
)
add_library(sensornoise::kalman ALIAS sn_kalman)
target_link_libraries(sn_kalman PUBLIC sensornoise::core PRIVATE sn_warnings)
