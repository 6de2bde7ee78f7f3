# sensornoise::kalman — exact discretisation, the bias Kalman filter, consistency tests.
add_library(sn_kalman INTERFACE)
add_library(sensornoise::kalman ALIAS sn_kalman)
target_link_libraries(sn_kalman INTERFACE sensornoise::core)
