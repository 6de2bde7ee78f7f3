# Spectral sources of sn_analyzers: Welch PSD, windows, FFT lines, PSD bands.
list(APPEND SN_SPECTRAL_SOURCES
  window.cc
  log_binning.cc
  welch_edf.cc
  welch_psd.cc
  spectral_chi_square.cc
  spectral_lines.cc
  psd_bands.cc
  sample_screening.cc
)
