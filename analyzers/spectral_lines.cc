#include "analyzers/spectral_lines.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "analyzers/spectral_chi_square.h"
#include "analyzers/welch_edf.h"

namespace sn {
namespace {

constexpr int kMinFloorHalfWidth = 16;
// FFTs up to 2^17 doubles stay in a 1 MiB L2 cache: on this machine FFTW costs
// 3.3 ns/sample at 2^17 against 11 ns/sample at 2^20.
constexpr long long kMaxDefaultSegment = 1LL << 17;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// The chi^2_nu/nu statistics of one noise ordinate and the median floor.
struct FloorStatistics {
  double nu = 2.0;
  double median = std::log(2.0);    // median of chi^2_nu / nu
  double density_at_median = 0.5;   // its pdf there
  double correlation_factor = 1.0;  // N sum w^4 / (sum w^2)^2: ordinates per independent one
};

// Relative sd of the median of m ordinates (asymptotic sample-median variance
// 1 / (4 m f(q)^2), with m reduced to the independent ordinates).
double FloorRelativeSd(const FloorStatistics& st, long long m) {
  const double m_eff = static_cast<double>(m) / st.correlation_factor;
  return 1.0 / (2.0 * std::sqrt(m_eff) * st.density_at_median * st.median);
}

// P(X / F > t), X ~ chi^2_nu/nu, F = exp(s Z) lognormal floor error, Z ~ N(0, 1).
double FalseAlarm(double t, double s, double nu) {
  constexpr double kZMax = 8.0;
  constexpr int kSteps =
      80;  // dz = 0.2; the trapezoid rule on this smooth, fast-decaying integrand is accurate to << 1 %
  double sum = 0.0;
  double weight_sum = 0.0;
  for (int i = 0; i <= kSteps; ++i) {
    const double z = -kZMax + 2.0 * kZMax * i / kSteps;
    const double w = std::exp(-0.5 * z * z) * ((i == 0 || i == kSteps) ? 0.5 : 1.0);
    sum += w * ChiSquareSurvival(nu * t * std::exp(s * z), nu);
    weight_sum += w;
  }
  return sum / weight_sum;
}

// Threshold t on G_k / S_k with per-ordinate false-alarm probability p.
double SolveThreshold(double p, double s, double nu) {
  const double t0 = ChiSquareUpperQuantile(p, nu) / nu;
  double lo = std::log(t0);
  double hi = lo + 1.0;
  while (FalseAlarm(std::exp(hi), s, nu) > p && hi < lo + 60.0) hi += 1.0;
  for (int i = 0; i < 30; ++i) {  // 1e-9 relative in t
    const double mid = 0.5 * (lo + hi);
    if (FalseAlarm(std::exp(mid), s, nu) > p) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::exp(hi);
}

// Thresholds depend only on (p, s, nu); channels of one recording share them,
// so they are solved once per process.
double Threshold(double p, double s, double nu) {
  static std::mutex mutex;
  static std::map<std::tuple<double, double, double>, double> cache;
  const auto key = std::make_tuple(p, s, nu);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
  }
  const double t = SolveThreshold(p, s, nu);
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() > 4096) cache.clear();  // bound the memory of long-running callers
  cache.emplace(key, t);
  return t;
}

struct Line {
  long long peak = 0;     // ordinate of the peak
  double position = 0.0;  // peak + offset [ordinates]
  double power = 0.0;     // A^2 / 2 [u^2]
  double snr_db = 0.0;
};

}  // namespace

Status LineDetectionOptions::Validate() const {
  if (!(false_alarm_probability > 0.0 && false_alarm_probability < 1.0)) {
    return UsageError("LineDetectionOptions::false_alarm_probability = " + Num(false_alarm_probability) +
                      "; required in (0, 1)");
  }
  if (floor_half_width < kMinFloorHalfWidth) {
    return UsageError("LineDetectionOptions::floor_half_width = " + std::to_string(floor_half_width) +
                      "; required >= " + std::to_string(kMinFloorHalfWidth));
  }
  if (!std::isfinite(min_freq_hz) || min_freq_hz < 0.0) {
    return UsageError("LineDetectionOptions::min_freq_hz = " + Num(min_freq_hz) + "; required finite and >= 0");
  }
  if (!std::isfinite(max_freq_hz) || max_freq_hz < 0.0 || (max_freq_hz > 0.0 && max_freq_hz <= min_freq_hz)) {
    return UsageError("LineDetectionOptions::max_freq_hz = " + Num(max_freq_hz) +
                      "; required 0 (Nyquist) or > min_freq_hz = " + Num(min_freq_hz));
  }
  if (max_lines < 1) {
    return UsageError("LineDetectionOptions::max_lines = " + std::to_string(max_lines) + "; required >= 1");
  }
  return {};
}

Status LineSearchOptions::Validate() const {
  if (segment_samples < 0) {
    return UsageError("LineSearchOptions::segment_samples = " + std::to_string(segment_samples) +
                      "; required >= 0 (0 = default)");
  }
  if (!std::isfinite(segment_s) || segment_s < 0.0) {
    return UsageError("LineSearchOptions::segment_s = " + Num(segment_s) + "; required finite and >= 0 (0 = default)");
  }
  if (segment_samples > 0 && segment_s > 0.0) {
    return UsageError("LineSearchOptions: segment_samples and segment_s both set; set only one");
  }
  if (!(overlap >= 0.0 && overlap < 1.0)) {
    return UsageError("LineSearchOptions::overlap = " + Num(overlap) + "; required in [0, 1)");
  }
  if (threads < 1) {
    return UsageError("LineSearchOptions::threads = " + std::to_string(threads) + "; required >= 1");
  }
  return detection.Validate();
}

namespace {

// The search proper, on a Welch estimate made with `window` and hop `hop`.
Expected<std::vector<SpectralLine>> SearchLines(const PsdEstimate& psd_in, WindowKind window_kind, long long hop,
                                                const LineDetectionOptions& options) {
  const PsdEstimate* psd = &psd_in;
  const double sample_rate_hz = psd->sample_rate_hz;
  const long long n = psd->segment_samples;
  const long long kmax = n / 2;
  if (kmax < 2 * kMinFloorHalfWidth + 3) {
    return InputError("spectral lines: segment of " + std::to_string(n) +
                      " samples gives too few ordinates for the noise floor; required >= " +
                      std::to_string(2 * (2 * kMinFloorHalfWidth + 3)) + " samples");
  }
  const std::vector<double>& g_all = psd->density;
  auto G = [&](long long k) { return g_all[static_cast<std::size_t>(k - 1)]; };
  const double df = sample_rate_hz / static_cast<double>(n);

  if (static_cast<long long>(psd->density.size()) != kmax || psd->segments_averaged < 1 || !(sample_rate_hz > 0.0)) {
    return InputError("spectral lines: inconsistent PSD estimate (" + std::to_string(psd->density.size()) +
                      " ordinates for a segment of " + std::to_string(n) + " samples)");
  }
  const std::vector<double> window = MakeWindow(window_kind, n);
  const WindowGains gains = ComputeWindowGains(window);
  auto nu = WelchOrdinateEdf(window, hop, psd->segments_averaged);
  if (!nu) return std::unexpected(nu.error());

  FloorStatistics stats;
  stats.nu = *nu;
  stats.median = ChiSquareUpperQuantile(0.5, stats.nu) / stats.nu;
  stats.density_at_median = stats.nu * ChiSquarePdf(stats.nu * stats.median, stats.nu);
  {
    double s2 = 0.0;
    double s4 = 0.0;
    for (double w : window) {
      s2 += w * w;
      s4 += w * w * w * w;
    }
    stats.correlation_factor = static_cast<double>(n) * s4 / (s2 * s2);
  }

  // Search band in ordinates: at least kMinFloorHalfWidth ordinates on each side.
  long long k_lo = 1 + kMinFloorHalfWidth;
  long long k_hi = kmax - 1 - kMinFloorHalfWidth;
  if (options.min_freq_hz > 0.0) {
    k_lo = std::max(k_lo, static_cast<long long>(std::ceil(options.min_freq_hz / df)));
  }
  if (options.max_freq_hz > 0.0) {
    k_hi = std::min(k_hi, static_cast<long long>(std::floor(options.max_freq_hz / df)));
  }
  std::vector<SpectralLine> result;
  if (k_hi < k_lo) return result;
  const long long searched = k_hi - k_lo + 1;
  const double p_ordinate = options.false_alarm_probability / static_cast<double>(searched);

  // Floor nodes every h/4 ordinates; geometric interpolation in between.
  const long long width = options.floor_half_width;
  auto half_width = [&](long long k) { return std::min({width, k - 1, kmax - k}); };
  std::vector<long long> node_k;
  std::vector<double> node_log_floor;
  std::vector<double> node_threshold;
  std::map<long long, double> threshold_by_half_width;
  std::vector<double> scratch;
  for (long long k = k_lo;;) {
    const long long h = half_width(k);
    scratch.assign(g_all.begin() + (k - h - 1), g_all.begin() + (k + h));
    auto mid = scratch.begin() + h;
    std::nth_element(scratch.begin(), mid, scratch.end());
    node_k.push_back(k);
    node_log_floor.push_back(std::log(std::max(*mid, 1e-300) / stats.median));
    // Shrunken windows near the band edges use the threshold of the next smaller
    // half-width on a 1.25-ratio grid (a slightly higher threshold), so that only
    // a few thresholds are solved per call.
    long long h_grid = h;
    if (h < width) {
      h_grid = kMinFloorHalfWidth;
      while (h_grid * 5 / 4 <= h) h_grid = h_grid * 5 / 4;
    }
    auto it = threshold_by_half_width.find(h_grid);
    if (it == threshold_by_half_width.end()) {
      const double s = FloorRelativeSd(stats, 2 * h_grid + 1);
      it = threshold_by_half_width.emplace(h_grid, Threshold(p_ordinate, s, stats.nu)).first;
    }
    node_threshold.push_back(it->second);
    if (k == k_hi) break;
    k = std::min(k_hi, k + std::max<long long>(1, h / 4));
  }
  std::vector<double> floor(static_cast<std::size_t>(searched));
  std::vector<double> threshold(static_cast<std::size_t>(searched));
  for (std::size_t j = 0; j < node_k.size(); ++j) {
    const long long a = node_k[j];
    const long long b = j + 1 < node_k.size() ? node_k[j + 1] : a;
    for (long long k = a; k <= b; ++k) {
      const double u = b > a ? static_cast<double>(k - a) / static_cast<double>(b - a) : 0.0;
      const double lf =
          j + 1 < node_k.size() ? (1.0 - u) * node_log_floor[j] + u * node_log_floor[j + 1] : node_log_floor[j];
      const double th = j + 1 < node_k.size() ? std::max(node_threshold[j], node_threshold[j + 1]) : node_threshold[j];
      floor[static_cast<std::size_t>(k - k_lo)] = std::exp(lf);
      threshold[static_cast<std::size_t>(k - k_lo)] = th;
    }
  }
  auto S = [&](long long k) { return floor[static_cast<std::size_t>(k - k_lo)]; };
  auto T = [&](long long k) { return threshold[static_cast<std::size_t>(k - k_lo)]; };

  // Candidates: local maxima above the threshold, strongest (relative) first.
  std::vector<long long> candidates;
  for (long long k = k_lo; k <= k_hi; ++k) {
    if (G(k) > T(k) * S(k) && G(k) >= G(k - 1) && G(k) >= G(k + 1)) candidates.push_back(k);
  }
  std::sort(candidates.begin(), candidates.end(), [&](long long a, long long b) { return G(a) / S(a) > G(b) / S(b); });

  const int lobe = MainLobeHalfWidthBins(window_kind);
  const double bin_power = gains.enbw_bins * df;  // density -> power of one line ordinate
  std::vector<Line> lines;
  // Leakage of the accepted lines into ordinate k [u^2/Hz].
  auto leakage = [&](long long k) {
    double sum = 0.0;
    for (const Line& line : lines) {
      sum += line.power * WindowKernelPower(window_kind, static_cast<double>(k) - line.position) / bin_power;
    }
    return sum;
  };
  // Floor at k, also outside the search band (nearest searched value).
  auto floor_at = [&](long long k) { return S(std::clamp(k, k_lo, k_hi)); };
  for (long long k0 : candidates) {
    if (static_cast<int>(lines.size()) >= options.max_lines) break;
    bool in_lobe = false;
    for (const Line& line : lines) {
      if (std::abs(line.peak - k0) <= lobe) in_lobe = true;
    }
    if (in_lobe) continue;
    auto residual = [&](long long k) { return G(k) - leakage(k); };
    const double r0 = residual(k0);
    if (!(r0 > T(k0) * S(k0))) continue;

    // Offset of the tone from k0 from the neighbours' ratio.
    const double left = residual(k0 - 1) - floor_at(k0 - 1);
    const double right = residual(k0 + 1) - floor_at(k0 + 1);
    double offset = 0.0;
    if (left > 0.0 && right > 0.0) {
      const double target = std::log(left / right);
      double lo = -0.5;
      double hi = 0.5;
      // log K(-1-x) - log K(1-x) decreases with x.
      auto ratio = [&](double x) {
        return std::log(WindowKernelPower(window_kind, -1.0 - x)) - std::log(WindowKernelPower(window_kind, 1.0 - x));
      };
      if (target >= ratio(lo)) {
        offset = lo;
      } else if (target <= ratio(hi)) {
        offset = hi;
      } else {
        for (int i = 0; i < 60; ++i) {
          const double mid = 0.5 * (lo + hi);
          (ratio(mid) > target ? lo : hi) = mid;
        }
        offset = 0.5 * (lo + hi);
      }
    } else {
      const double gm = std::log(std::max(G(k0 - 1), 1e-300));
      const double g0 = std::log(std::max(G(k0), 1e-300));
      const double gp = std::log(std::max(G(k0 + 1), 1e-300));
      const double curvature = gm - 2.0 * g0 + gp;
      if (curvature < 0.0) offset = std::clamp(0.5 * (gm - gp) / curvature, -0.5, 0.5);
    }

    // Floor-subtracted power in the main lobe over the kernel fraction it holds.
    double excess = 0.0;
    double kernel = 0.0;
    for (long long k = std::max<long long>(1, k0 - lobe); k <= std::min(kmax, k0 + lobe); ++k) {
      excess += residual(k) - floor_at(k);
      kernel += WindowKernelPower(window_kind, static_cast<double>(k - k0) - offset);
    }
    const double power = excess * bin_power / kernel;
    if (!(power > 0.0)) continue;
    Line line;
    line.peak = k0;
    line.position = static_cast<double>(k0) + offset;
    line.power = power;
    line.snr_db = 10.0 * std::log10(power / (S(k0) * bin_power));
    lines.push_back(line);
  }

  result.reserve(lines.size());
  for (const Line& line : lines) {
    SpectralLine out;
    out.freq_hz = line.position * df;
    out.amplitude = std::sqrt(2.0 * line.power);
    out.snr_db = line.snr_db;
    result.push_back(out);
  }
  std::sort(result.begin(), result.end(),
            [](const SpectralLine& a, const SpectralLine& b) { return a.freq_hz < b.freq_hz; });
  return result;
}

}  // namespace

Expected<std::vector<SpectralLine>> FindSpectralLines(std::span<const double> samples, double sample_rate_hz,
                                                      const LineSearchOptions& options) {
  if (auto st = options.Validate(); !st) return std::unexpected(st.error());
  const long long record = static_cast<long long>(samples.size());
  WelchOptions welch;
  welch.segment_samples = options.segment_samples;
  welch.segment_s = options.segment_s;
  if (welch.segment_samples == 0 && welch.segment_s == 0.0) {
    welch.segment_samples = std::min(kMaxDefaultSegment, record);
  }
  welch.window = options.window;
  welch.overlap = options.overlap;
  welch.detrend = options.detrend;
  welch.bins_per_decade = 0;
  welch.threads = options.threads;
  welch.fft_rigor = options.fft_rigor;
  auto psd = ComputeWelchPsd(samples, sample_rate_hz, welch);
  if (!psd) return std::unexpected(psd.error().WithContext("spectral lines"));
  return SearchLines(*psd, options.window, WelchHopSamples(psd->segment_samples, options.overlap), options.detection);
}

Expected<std::vector<SpectralLine>> FindSpectralLinesInPsd(const PsdEstimate& psd, double overlap,
                                                           const LineDetectionOptions& options) {
  if (auto st = options.Validate(); !st) return std::unexpected(st.error());
  if (!(overlap >= 0.0 && overlap < 1.0)) {
    return UsageError("spectral lines: overlap = " + Num(overlap) + "; required in [0, 1)");
  }
  auto window = ParseWindowKind(psd.window);
  if (!window) return std::unexpected(window.error().WithContext("spectral lines"));
  return SearchLines(psd, *window, WelchHopSamples(psd.segment_samples, overlap), options);
}

}  // namespace sn
