# Spectral sources of sn_analyzers: Welch PSD, windows, FFT lines.
list(APPEND SN_SPECTRAL_SOURCES)
