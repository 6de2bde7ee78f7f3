#include "analyzers/psd_bands.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace sn {

std::vector<SpectralLine> FindPsdBands(const PsdEstimate& psd, double min_ratio) {
  std::vector<SpectralLine> out;
  const std::size_t K = psd.binned_freq_hz.size();
  if (K < 5 || psd.binned_density.size() != K) return out;
  std::vector<double> excess(K, 0.0), floor(K, 0.0);
  for (std::size_t k = 0; k < K; ++k) {
    // Floor: the median of the bins within a factor 2 in frequency, i.e. a
    // smooth background one octave either side.
    std::vector<double> near;
    for (std::size_t i = 0; i < K; ++i)
      if (std::abs(std::log2(psd.binned_freq_hz[i] / psd.binned_freq_hz[k])) <= 1.0)
        near.push_back(psd.binned_density[i]);
    std::nth_element(near.begin(), near.begin() + static_cast<long>(near.size() / 2), near.end());
    floor[k] = near[near.size() / 2];
    excess[k] = psd.binned_density[k] / floor[k];
  }
  for (std::size_t k = 1; k + 1 < K; ++k) {
    if (!(excess[k] >= min_ratio) || excess[k] < excess[k - 1] || excess[k] < excess[k + 1]) continue;
    // Excess power of the contiguous run of bins above the floor around k.
    std::size_t a = k, b = k;
    while (a > 0 && excess[a - 1] > 1.2) --a;
    while (b + 1 < K && excess[b + 1] > 1.2) ++b;
    double power = 0.0;
    for (std::size_t i = a; i <= b; ++i) {
      const double lo = i > 0 ? std::sqrt(psd.binned_freq_hz[i - 1] * psd.binned_freq_hz[i]) : psd.binned_freq_hz[i];
      const double hi =
          i + 1 < K ? std::sqrt(psd.binned_freq_hz[i] * psd.binned_freq_hz[i + 1]) : psd.binned_freq_hz[i];
      power += (psd.binned_density[i] - floor[i]) * (hi - lo);
    }
    if (power > 0.0)
      out.push_back(SpectralLine{psd.binned_freq_hz[k], std::sqrt(2.0 * power), 10.0 * std::log10(excess[k])});
  }
  return out;
}

}  // namespace sn
