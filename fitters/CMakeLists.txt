# sensornoise::fitters — initial guess, Ceres cost functors, curve fits,
# covariance, model selection (Ceres only here).
add_library(sn_fitters
  parameter_layout.cc
  model_edf.cc
  allan_fit.cc
  psd_fit.cc
  classical_figures.cc
  bootstrap.cc
  fit_quality.cc
  model_selection.cc
  noise_fit.cc
  likelihood_fit.cc
  likelihood_selection.cc
  cramer_rao.cc
)
add_library(sensornoise::fitters ALIAS sn_fitters)
target_link_libraries(sn_fitters
  PUBLIC sensornoise::analyzers Ceres::ceres Threads::Threads
  PRIVATE sn_warnings)
