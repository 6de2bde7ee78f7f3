# sensornoise::kalman — exact discretisation, the bias Kalman filter, consistency
# tests and the verdict.
add_library(sn_kalman STATIC
  bias_model.cc
  bias_filter.cc
  consistency.cc
  verdict.cc
  validate_channel.cc
)
add_library(sensornoise::kalman ALIAS sn_kalman)
target_link_libraries(sn_kalman PUBLIC sensornoise::core PRIVATE sn_warnings)
