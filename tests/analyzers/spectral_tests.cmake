# Spectral tests (Welch PSD, windows, FFT lines).
