#include "analyzers/log_binning.h"

#include <cmath>

namespace sn {

std::vector<OrdinateBin> MakeLogOrdinateBins(long long first_index, long long last_index, int bins_per_decade) {
  std::vector<OrdinateBin> bins;
  if (bins_per_decade <= 0 || first_index < 1 || last_index < first_index) return bins;
  // The small offset puts exact decade points (k = 10, 100, ...) into the bin
  // they start, independent of rounding in log10.
  auto bin_of = [bins_per_decade](long long k) {
    return static_cast<long long>(std::floor(bins_per_decade * std::log10(static_cast<double>(k)) + 1e-9));
  };
  long long current = bin_of(first_index);
  OrdinateBin run{first_index, 0};
  for (long long k = first_index; k <= last_index; ++k) {
    const long long b = bin_of(k);
    if (b != current) {
      bins.push_back(run);
      run = OrdinateBin{k, 0};
      current = b;
    }
    ++run.count;
  }
  bins.push_back(run);
  return bins;
}

}  // namespace sn
