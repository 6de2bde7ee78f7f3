# Allan-family sources of sn_analyzers (owned by the Allan work), relative to analyzers/.
set(SN_ALLAN_OWN_SOURCES
  allan_statistic.cc
  tau_grid.cc
  allan_kernels.cc
  blocked_phase.cc
  edf.cc
  noise_identification.cc
  allan_deviation.cc
  streaming_allan.cc
)
list(APPEND SN_ALLAN_SOURCES ${SN_ALLAN_OWN_SOURCES})
# The inner loops carry `#pragma omp simd reduction`: -fopenmp-simd honours the
# pragmas (vectorised reductions without it are latency bound, ~4x slower)
# without linking the OpenMP runtime.
set_source_files_properties(allan_kernels.cc streaming_allan.cc PROPERTIES COMPILE_OPTIONS "-fopenmp-simd")
