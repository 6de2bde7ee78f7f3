# Tests of the fitters layer, and of the closed forms in lib/noise_theory.h
# (registered here rather than in tests/lib so the fitter work owns them).
sn_add_test(noise_theory_test
  SOURCES ${PROJECT_SOURCE_DIR}/tests/lib/noise_theory_test.cc
  LIBS sensornoise::core)
sn_add_test(allan_fit_test
  SOURCES allan_fit_test.cc
  LIBS sensornoise::fitters)
sn_add_test(noise_fit_test
  SOURCES noise_fit_test.cc
  LIBS sensornoise::fitters)
sn_add_test(likelihood_fit_test
  SOURCES likelihood_fit_test.cc
  LIBS sensornoise::fitters)
sn_add_test(robust_fit_test
  SOURCES robust_fit_test.cc
  LIBS sensornoise::fitters)
sn_add_test(cramer_rao_test
  SOURCES cramer_rao_test.cc
  LIBS sensornoise::fitters)
sn_add_test(likelihood_selection_test
  SOURCES likelihood_selection_test.cc
  LIBS sensornoise::fitters)
