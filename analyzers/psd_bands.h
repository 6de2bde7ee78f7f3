// Bands of excess noise in a binned Welch PSD (welch_psd.h): what the FFT line
// search (spectral_lines.h) misses because the excess is too broad to be a line,
// e.g. a MEMS front end's resonance or an aliased vibration band. The fitter
// seeds sinusoidal terms from them as from the lines (docs/theory.md).
#pragma once

#include <vector>

#include "analyzers/spectral_lines.h"
#include "lib/psd_estimate.h"

namespace sn {

/// Bands of excess noise in a binned Welch PSD: local maxima standing at least
/// `min_ratio` above the median of the bins within an octave either side (a
/// front end's resonance or an aliased vibration band, too broad to be a line).
/// Returned as lines (centre frequency, amplitude of a tone of the band's excess
/// power, excess in dB as snr_db) so that they seed tones like the FFT lines.
std::vector<SpectralLine> FindPsdBands(const PsdEstimate& psd, double min_ratio = 1.5);

}  // namespace sn
