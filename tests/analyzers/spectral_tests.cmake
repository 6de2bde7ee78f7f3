# Spectral tests (Welch PSD, windows, FFT lines), and the FFT plan test of lib/.
sn_add_test(welch_psd_test SOURCES welch_psd_test.cc LIBS sensornoise::analyzers)
sn_add_test(spectral_lines_test SOURCES spectral_lines_test.cc LIBS sensornoise::analyzers)
sn_add_test(fft_plan_test SOURCES ../lib/fft_plan_test.cc LIBS sensornoise::core)
