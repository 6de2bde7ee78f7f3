// Spectral lines: sinusoidal tones (vibration, mains hum, dither) standing
// above the local noise floor of a long-segment spectrum.
//
// Method:
//  1. Welch spectrum G_k: FindSpectralLines makes one with long segments
//     (default: the whole record up to 2^17 samples, linear detrend, Hann);
//     FindSpectralLinesInPsd searches one the caller already has. Its noise
//     ordinates follow G_k ~ S_k chi^2_nu / nu, nu from analyzers/welch_edf.h
//     (nu = 2 for one segment).
//  2. Local floor S_k: running median of G over k +- floor_half_width ordinates,
//     divided by the chi^2_nu/nu median (ln 2 for nu = 2) so that it estimates
//     the mean; evaluated every few ordinates and interpolated geometrically.
//  3. Threshold: an ordinate is a detection when G_k / S_k > t with
//     P(chi^2_nu / nu > t * F) = false_alarm_probability / (ordinates searched)
//     (Bonferroni, so the probability that a record of pure Gaussian noise yields
//     any line is at most false_alarm_probability), averaged over the lognormal
//     error F of the median floor (relative sd 1 / (2 sqrt(m_eff) f(q50) q50),
//     m_eff the number of independent ordinates in the median window).
//  4. Lines are accepted strongest first; the leakage of accepted lines (the
//     window's kernel |W(x)|^2, x in bins) is subtracted before a weaker
//     candidate is tested, and ordinates within the main lobe of an accepted
//     line are not tested again, so one tone gives one line.
//  5. Frequency: the offset x of the tone from its peak ordinate solves
//     |W(-1-x)|^2 / |W(1-x)|^2 = (G_{k-1} - S) / (G_{k+1} - S) (exact for the
//     window's kernel; log-parabolic interpolation when a neighbour is at the
//     floor). Amplitude: the floor-subtracted power in the main lobe divided by
//     the kernel fraction it holds, A = sqrt(2 P); unlike the peak value scaled
//     by the coherent gain this does not depend on where the tone falls between
//     ordinates (no scalloping loss). SNR: P over the floor power in one
//     equivalent noise bandwidth (S_k * ENBW * fs / N).
// Measured false-alarm rate (tests/analyzers/spectral_lines_test.cc, 300 white
// records each, nominal 0.1 per record): 25/300 = 8.3 % for one periodogram,
// 22/300 = 7.3 % for 127 averaged segments; Bonferroni is slightly conservative
// because neighbouring ordinates are correlated.
// References: F. J. Harris, Proc. IEEE 66(1), 1978 (kernels, ENBW, scalloping);
// D. B. Percival, A. T. Walden, "Spectral Analysis for Physical Applications",
// 1993, section 10.9-10.10 (tests for periodicity against a coloured background).
#pragma once

#include <span>
#include <vector>

#include "analyzers/welch_psd.h"
#include "analyzers/window.h"
#include "lib/error.h"
#include "lib/fft_plan.h"
#include "lib/psd_estimate.h"

namespace sn {

/// What counts as a line (the spectrum it is searched in is set elsewhere).
struct LineDetectionOptions {
  /// Probability that pure Gaussian noise yields at least one line (family-wise).
  double false_alarm_probability = 1e-3;
  /// Ordinates on each side of k in the running-median floor (>= 16). Lines are
  /// searched only where at least 16 ordinates exist on both sides.
  int floor_half_width = 100;
  double min_freq_hz = 0.0;  ///< lower edge of the search band [Hz]
  double max_freq_hz = 0.0;  ///< upper edge [Hz]; 0 = Nyquist
  int max_lines = 64;        ///< strongest lines kept

  /// Names the field, its value and the rule it breaks (usage error).
  [[nodiscard]] Status Validate() const;
};

struct LineSearchOptions {
  /// Segment length [samples]; 0: segment_s, or the default min(2^17, record)
  /// (the whole record when it is shorter than 2^17 samples; longer segments
  /// resolve closer lines but cost ~3x more per sample once they leave the L2
  /// cache).
  long long segment_samples = 0;
  /// Segment length [s]; used when segment_samples == 0 and > 0.
  double segment_s = 0.0;
  WindowKind window = WindowKind::kHann;
  double overlap = 0.5;                ///< segment overlap, [0, 1)
  Detrend detrend = Detrend::kLinear;  ///< linear: drifting records leak less
  int threads = 1;                     ///< worker threads of the Welch pass
  FftRigor fft_rigor = FftRigor::kEstimate;
  LineDetectionOptions detection;

  /// Names the field, its value and the rule it breaks (usage error).
  [[nodiscard]] Status Validate() const;
};

/// Tones in `samples` (rate samples at `sample_rate_hz` [Hz], units u) standing
/// above the local noise floor: frequency [Hz], amplitude [u, peak], SNR [dB];
/// sorted by frequency. An empty vector when there is none. Computes its own
/// long-segment Welch spectrum (cost about that of ComputeWelchPsd).
/// Fails (usage error) on invalid options and (input error) like
/// ComputeWelchPsd: segment longer than the record, NaN/Inf samples, a bad
/// sample rate, or a segment too short for the floor (< 2 * (2 * 16 + 3) samples).
Expected<std::vector<SpectralLine>> FindSpectralLines(std::span<const double> samples, double sample_rate_hz,
                                                      const LineSearchOptions& options = {});

/// The same search in a Welch estimate already computed by ComputeWelchPsd
/// with segment overlap `overlap` (needed for the ordinates' degrees of
/// freedom): no second pass over the data. With the default 2^16 segments the
/// ordinates average thousands of segments, so lines far weaker than the
/// floor's single-periodogram spread are found, at resolution fs / 2^16.
/// Fails (input error) when `psd` is inconsistent or its segment is too short,
/// (usage error) on invalid options or an unknown psd.window.
Expected<std::vector<SpectralLine>> FindSpectralLinesInPsd(const PsdEstimate& psd, double overlap,
                                                           const LineDetectionOptions& options = {});

}  // namespace sn
