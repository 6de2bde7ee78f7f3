// Welch power spectral density: one-sided density in units^2/Hz, full
// resolution and log-frequency binned with each bin's degrees of freedom.
//
// Method (Welch 1967; Percival & Walden 1993, section 6.17): the record y_t is
// cut into K segments of N samples that start every D = N - round(overlap * N)
// samples (samples after the last whole segment are not used). Each segment is
// detrended, multiplied by the window w, transformed (X_k, FFTW r2c), and
//   G(f_k) = (2 / (fs * sum_t w_t^2)) * mean over segments of |X_k|^2,
//   f_k = k fs / N, k = 1 .. N/2
// This is the one-sided density of docs/theory.md, Conventions: white noise with
// coefficient N_w (AV = N_w^2/tau) has G = 2 N_w^2 at every ordinate, the
// Nyquist one included, and the trapezoidal sum_k G(f_k) fs/N (half weight at
// k = N/2) equals the variance of the detrended, windowed segments (Parseval).
// scipy.signal.welch(..., scaling="density") gives the same values except at
// the Nyquist ordinate, which it halves.
// Detrending removes power near DC: with the Hann window the mean removal lowers
// the expected k = 1 ordinate of white noise by |W(1)|^2 / (N sum w^2) = 1/6,
// and linear detrend lowers k = 1 further; use ordinates k >= 2 (mean) or
// k >= 3 (linear) for fits.
//
// Memory is O(N) per thread: the input span is read segment by segment and no
// segment matrix is ever formed. Threads split the segments into contiguous
// blocks; the result depends on the thread count only through rounding
// (about 1e-15 relative).
//
// References: P. D. Welch, "The use of fast Fourier transform for the
// estimation of power spectra", IEEE Trans. Audio Electroacoust. AU-15(2),
// pp. 70-73, 1967; D. B. Percival, A. T. Walden, "Spectral Analysis for Physical
// Applications", Cambridge 1993, eqs. (289)-(292b).
#pragma once

#include <cstddef>
#include <memory>
#include <span>
#include <string_view>

#include "analyzers/window.h"
#include "lib/error.h"
#include "lib/fft_plan.h"
#include "lib/psd_estimate.h"

namespace sn {

/// Per-segment trend removal before windowing.
enum class Detrend { kNone, kMean, kLinear };

/// Table names: none, mean, linear.
std::string_view ToString(Detrend detrend);
/// Parses a table name; fails (usage error) naming the accepted values.
Expected<Detrend> ParseDetrend(std::string_view name);

/// Default segment length when WelchOptions gives none: the largest power of
/// two <= 2^16 that leaves at least 16 half-overlapping segments
/// (N <= 2 n / 17), so the ordinates have about 30 degrees of freedom on short
/// records and fs / 2^16 resolution on long ones; records too short for that
/// get the largest power of two <= n (at least 16). Returns 0 when n < 16.
long long DefaultWelchSegmentSamples(long long record_samples);

/// Hop D = N - round(overlap * N) between segment starts, at least 1.
long long WelchHopSamples(long long segment_samples, double overlap);

struct WelchOptions {
  /// Segment length N [samples]; 0: use segment_s, or the default when both are 0.
  long long segment_samples = 0;
  /// Segment length [s] (rounded to whole samples); used when segment_samples == 0.
  double segment_s = 0.0;
  WindowKind window = WindowKind::kHann;
  /// Fraction of a segment shared by consecutive segments, in [0, 1).
  double overlap = 0.5;
  Detrend detrend = Detrend::kMean;
  /// Log-frequency bins per decade for the binned output; 0: no binned output.
  int bins_per_decade = 20;
  /// Worker threads over segments (>= 1).
  int threads = 1;
  FftRigor fft_rigor = FftRigor::kEstimate;

  /// Names the field, its value and the rule it breaks (usage error).
  [[nodiscard]] Status Validate() const;
};

/// Welch PSD of `samples` (rate samples at `sample_rate_hz` [Hz], units u):
/// density [u^2/Hz] at f_k = k fs/N, k = 1 .. N/2, and its log-binned version
/// (mean frequency, mean density, ordinate count and edf of each bin,
/// analyzers/welch_edf.h). The relative standard deviation of a bin is
/// sqrt(2 / edf).
/// Fails with a usage error on invalid options, and with an input error when
/// sample_rate_hz is not positive and finite, the segment is longer than the
/// record ("PSD segment of N samples (x s) is longer than the record ..."), the
/// record is shorter than 16 samples, or the samples contain NaN/Inf.
Expected<PsdEstimate> ComputeWelchPsd(std::span<const double> samples, double sample_rate_hz,
                                      const WelchOptions& options = {});

/// The Welch PSD of a record that arrives in blocks and is never held whole
/// (docs/streaming.md): the segment length follows from the whole record's
/// length as in ComputeWelchPsd, segments straddle the blocks, and the result
/// equals ComputeWelchPsd's on the joined blocks within the rounding of the
/// periodogram sum. Memory: about five segments.
class WelchStream {
 public:
  /// Fails as ComputeWelchPsd would on a record of record_samples samples.
  static Expected<WelchStream> Create(long long record_samples, double sample_rate_hz, const WelchOptions& options);
  WelchStream();
  ~WelchStream();
  WelchStream(WelchStream&&) noexcept;
  WelchStream& operator=(WelchStream&&) noexcept;

  /// The next samples, in order.
  void Add(std::span<const double> samples);
  /// The PSD of everything added. Input error when no whole segment was added
  /// or the sums are not finite.
  [[nodiscard]] Expected<PsdEstimate> Finish() const;
  [[nodiscard]] std::size_t bytes() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sn
