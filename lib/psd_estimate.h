// One-sided power spectral density estimate (units^2/Hz), the hand-off from the
// Welch analyser to the fitters and the report. Convention (docs/theory.md,
// section 2): white noise of coefficient N has one-sided level 2 N^2.
#pragma once

#include <string>
#include <vector>

namespace sn {

struct PsdEstimate {
  std::string window = "hann";
  long long segment_samples = 0;    ///< Welch segment length [samples]
  long long segments_averaged = 0;  ///< number of (overlapping) segments averaged
  double sample_rate_hz = 0.0;
  /// Full-resolution Welch ordinates (k = 1 .. segment/2; DC excluded).
  std::vector<double> freq_hz;
  std::vector<double> density;  ///< one-sided [units^2/Hz]
  /// Log-frequency binned version for plots and fits.
  std::vector<double> binned_freq_hz;  ///< mean frequency of the ordinates in the bin
  std::vector<double> binned_density;  ///< mean density of the bin [units^2/Hz]
  /// Number of Welch ordinates averaged in the bin; with the segment count this
  /// gives each bin's relative variance (about 1 / (ordinates * effective segments)).
  std::vector<long long> binned_count;
  /// Equivalent degrees of freedom of each binned value (chi-square), accounting
  /// for window overlap correlation; relative variance of the bin = 2 / edf.
  std::vector<double> binned_edf;
};

/// A spectral line (tone) standing above the local noise floor.
struct SpectralLine {
  double freq_hz = 0.0;
  double amplitude = 0.0;  ///< sinusoid amplitude [units] (peak, not rms)
  double snr_db = 0.0;     ///< line power over the local floor in the same bin width
};

}  // namespace sn
