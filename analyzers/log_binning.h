// Log-spaced grouping of evenly spaced spectral ordinates, for plots and fits.
//
// Ordinate k (frequency k * df) goes into bin floor(bins_per_decade * log10(k)),
// so bin edges are 10^(b / bins_per_decade) in units of df and every bin spans
// the same ratio of frequencies (10^(1/20) = 1.122 for 20 per decade). Bins that
// would hold no ordinate are skipped, so the lowest ordinates (k <= 8 at 20 per
// decade) stay individual values.
#pragma once

#include <vector>

namespace sn {

/// A run of consecutive ordinates [first, first + count).
struct OrdinateBin {
  long long first = 0;
  long long count = 0;
};

/// Bins covering ordinates first_index .. last_index (inclusive, first_index >= 1)
/// in increasing order. Empty when bins_per_decade <= 0 or the range is empty.
std::vector<OrdinateBin> MakeLogOrdinateBins(long long first_index, long long last_index, int bins_per_decade);

}  // namespace sn
