#include "analyzers/welch_edf.h"

#include <algorithm>
#include <complex>
#include <string>

#include "lib/fft_plan.h"

namespace sn {
namespace {

Status CheckInputs(std::span<const double> window, long long hop, long long segments) {
  if (window.empty()) return InputError("Welch edf: empty window");
  if (hop < 1) return InputError("Welch edf: hop = " + std::to_string(hop) + "; required >= 1");
  if (segments < 1) {
    return InputError("Welch edf: segments = " + std::to_string(segments) + "; required >= 1");
  }
  return {};
}

// Number of segment lags j >= 1 whose windows overlap, limited by the segment count.
long long OverlappingLags(long long n, long long hop, long long segments) {
  const long long lags = (n - 1) / hop;  // j with j * hop < n
  return std::min(lags, segments - 1);
}

double SumSquares(std::span<const double> w) {
  double s = 0.0;
  for (double v : w) s += v * v;
  return s;
}

}  // namespace

Expected<double> WelchOrdinateEdf(std::span<const double> window, long long hop_samples, long long segments) {
  if (auto st = CheckInputs(window, hop_samples, segments); !st) return std::unexpected(st.error());
  const long long n = static_cast<long long>(window.size());
  const double norm = SumSquares(window);
  const double k = static_cast<double>(segments);
  double v = 1.0;  // j = 0 term, divided by K
  for (long long j = 1; j <= OverlappingLags(n, hop_samples, segments); ++j) {
    double c = 0.0;
    for (long long t = 0; t + j * hop_samples < n; ++t) {
      c += window[static_cast<std::size_t>(t)] * window[static_cast<std::size_t>(t + j * hop_samples)];
    }
    const double rho = (c / norm) * (c / norm);
    v += 2.0 * (1.0 - static_cast<double>(j) / k) * rho;
  }
  return 2.0 * k / v;
}

Expected<std::vector<double>> WelchBinEdf(std::span<const double> window, long long hop_samples, long long segments,
                                          std::span<const long long> counts) {
  if (auto st = CheckInputs(window, hop_samples, segments); !st) return std::unexpected(st.error());
  const long long n = static_cast<long long>(window.size());
  long long max_count = 1;
  for (long long m : counts) {
    if (m < 1 || m > std::max<long long>(1, n / 2)) {
      return InputError("Welch edf: bin of " + std::to_string(m) + " ordinates; required 1 .. " +
                        std::to_string(n / 2));
    }
    max_count = std::max(max_count, m);
  }
  std::vector<double> variance(counts.size(), 0.0);  // sum over j of (K-|j|) * (d sum)
  if (n < 2) {
    // A one-sample segment has a single ordinate (DC); only the overlap term.
    auto edf = WelchOrdinateEdf(window, hop_samples, segments);
    if (!edf) return std::unexpected(edf.error());
    return std::vector<double>(counts.size(), *edf);
  }
  auto plan = RealFftPlan::Get(n);
  if (!plan) return std::unexpected(plan.error());
  const double norm = SumSquares(window);
  AlignedBuffer<double> product(static_cast<std::size_t>(n));
  AlignedBuffer<std::complex<double>> spectrum(static_cast<std::size_t>(n / 2 + 1));
  // prefix0[M] = sum_{d=1}^{M-1} rho(j, d), prefix1[M] = sum_{d=1}^{M-1} d rho(j, d)
  std::vector<double> prefix0(static_cast<std::size_t>(max_count) + 1, 0.0);
  std::vector<double> prefix1(static_cast<std::size_t>(max_count) + 1, 0.0);
  const double k = static_cast<double>(segments);
  const long long lags = OverlappingLags(n, hop_samples, segments);
  for (long long j = 0; j <= lags; ++j) {
    for (long long t = 0; t < n; ++t) {
      const long long u = t + j * hop_samples;
      product[static_cast<std::size_t>(t)] =
          u < n ? window[static_cast<std::size_t>(t)] * window[static_cast<std::size_t>(u)] : 0.0;
    }
    (*plan)->Forward(product.span(), spectrum.span());
    auto rho = [&](long long d) { return std::norm(spectrum[static_cast<std::size_t>(d)]) / (norm * norm); };
    for (long long m = 1; m <= max_count; ++m) {
      prefix0[static_cast<std::size_t>(m)] = m == 1 ? 0.0 : prefix0[static_cast<std::size_t>(m - 1)] + rho(m - 1);
      prefix1[static_cast<std::size_t>(m)] =
          m == 1 ? 0.0 : prefix1[static_cast<std::size_t>(m - 1)] + static_cast<double>(m - 1) * rho(m - 1);
    }
    const double weight = (j == 0 ? 1.0 : 2.0) * (k - static_cast<double>(j));
    for (std::size_t i = 0; i < counts.size(); ++i) {
      const auto m = static_cast<std::size_t>(counts[i]);
      const double md = static_cast<double>(counts[i]);
      variance[i] += weight * (md * rho(0) + 2.0 * (md * prefix0[m] - prefix1[m]));
    }
  }
  std::vector<double> edf(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) {
    const double km = k * static_cast<double>(counts[i]);
    edf[i] = 2.0 * km * km / variance[i];
  }
  return edf;
}

}  // namespace sn
