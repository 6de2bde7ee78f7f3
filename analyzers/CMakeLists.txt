# sensornoise::analyzers — tau grids, the Allan family, confidence/EDF, windows,
# Welch PSD, FFT lines. The source lists live in two files so the Allan and the
# spectral halves can grow independently.
set(SN_ALLAN_SOURCES)
set(SN_SPECTRAL_SOURCES)
include(allan_sources.cmake)
include(spectral_sources.cmake)
add_library(sn_analyzers ${SN_ALLAN_SOURCES} ${SN_SPECTRAL_SOURCES})
add_library(sensornoise::analyzers ALIAS sn_analyzers)
target_link_libraries(sn_analyzers PUBLIC sensornoise::core PRIVATE sn_warnings)
