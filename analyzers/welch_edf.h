// Equivalent degrees of freedom of Welch PSD ordinates and of bins of adjacent
// ordinates, accounting for the correlation that segment overlap and the
// window's frequency kernel introduce.
//
// For a locally white Gaussian process, the periodogram of segment a at
// ordinate k and of segment b at ordinate l have (away from DC and Nyquist)
//   corr = rho(j, d) = |sum_t w_t w_{t+jD} exp(-2 pi i d t / N)|^2 / (sum_t w_t^2)^2,
// j = b - a, d = l - k, D the hop between segments, N the segment length. The
// mean of K segments and M adjacent ordinates then has relative variance
//   V = (1/(K M)^2) sum_{|j|<K} (K - |j|) sum_{|d|<M} (M - |d|) rho(j, d)
// and edf = 2 / V. For M = 1 this is Welch's (1967) formula, Percival & Walden
// (1993) eq. (292b), which for a Hann window with 50 % overlap reduces to their
// approximation nu = 36 K^2 / (19 K - 1) (p. 294). The d sum is the same
// construction across frequency (their section 6.6 on smoothing the
// periodogram).
//
// References: P. D. Welch, IEEE Trans. Audio Electroacoust. AU-15(2), 1967;
// D. B. Percival, A. T. Walden, "Spectral Analysis for Physical Applications",
// Cambridge 1993, section 6.17 (pp. 289-295).
#pragma once

#include <span>
#include <vector>

#include "lib/error.h"

namespace sn {

/// edf of one Welch ordinate: K segments of window `window`, hop `hop_samples`.
/// Fails (input error) for an empty window, hop < 1 or segments < 1.
Expected<double> WelchOrdinateEdf(std::span<const double> window, long long hop_samples, long long segments);

/// edf of the mean of counts[i] adjacent ordinates, for every i (same inputs as
/// WelchOrdinateEdf; counts[i] in 1 .. N/2). Costs one FFT of size N per
/// overlapping segment lag. Fails (input error) on invalid inputs.
Expected<std::vector<double>> WelchBinEdf(std::span<const double> window, long long hop_samples, long long segments,
                                          std::span<const long long> counts);

}  // namespace sn
