# Allan-family tests.
find_package(ZLIB REQUIRED)  # the reference files include gzip text (read in place)
sn_add_test(allan_stable32_test
  SOURCES allan_stable32_test.cc
  LIBS sensornoise::analyzers ZLIB::ZLIB)
sn_add_test(allan_nbs14_test
  SOURCES allan_nbs14_test.cc
  LIBS sensornoise::analyzers)
sn_add_test(chi_square_test
  SOURCES chi_square_test.cc
  LIBS sensornoise::analyzers)
sn_add_test(edf_test
  SOURCES edf_test.cc
  LIBS sensornoise::analyzers)
sn_add_test(noise_identification_test
  SOURCES noise_identification_test.cc
  LIBS sensornoise::analyzers ZLIB::ZLIB)
sn_add_test(allan_precision_test
  SOURCES allan_precision_test.cc
  LIBS sensornoise::analyzers)
sn_add_test(allan_bounded_memory_test
  SOURCES allan_bounded_memory_test.cc
  LIBS sensornoise::analyzers)
# Monte Carlo (800 simulated records): 'heavy' = run in Release only, not again under ASan.
sn_add_test(allan_coverage_test
  SOURCES allan_coverage_test.cc
  LIBS sensornoise::analyzers
  LABELS heavy)
sn_add_test(tau_grid_test
  SOURCES tau_grid_test.cc
  LIBS sensornoise::analyzers)
# The streamed analysers (docs/streaming.md) against the in-memory ones, and a
# Monte Carlo of the strided OADEV's EDF (3000 records of 8192 samples, ~2 s).
sn_add_test(streaming_test
  SOURCES streaming_test.cc
  LIBS sensornoise::analyzers sensornoise::kalman)
