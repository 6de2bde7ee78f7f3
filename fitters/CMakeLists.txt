# sensornoise::fitters — initial guess, Ceres cost functors, curve fits,
# covariance, model selection (Ceres only here).
add_library(sn_fitters INTERFACE)
add_library(sensornoise::fitters ALIAS sn_fitters)
target_link_libraries(sn_fitters INTERFACE sensornoise::analyzers Ceres::ceres)
