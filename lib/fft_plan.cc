// FFTW plans (the only file that includes fftw3.h); written by the spectral work.
