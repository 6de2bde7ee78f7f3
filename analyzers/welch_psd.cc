#include "analyzers/welch_psd.h"
#include "lib/message_text.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <sstream>
#include <string>
#include <vector>

#include "analyzers/log_binning.h"
#include "analyzers/welch_edf.h"
#include "lib/interrupt.h"
#include "lib/parallel.h"

namespace sn {
namespace {

struct DetrendName {
  Detrend detrend;
  std::string_view name;
};
constexpr std::array<DetrendName, 3> kDetrendNames{{
    {Detrend::kNone, "none"},
    {Detrend::kMean, "mean"},
    {Detrend::kLinear, "linear"},
}};

constexpr long long kMaxDefaultSegment = 1LL << 16;
constexpr long long kMinSegment = 4;
constexpr long long kMinRecord = 16;

std::string FormatSeconds(double s) {
  std::ostringstream os;
  os.precision(6);
  os << s;
  return os.str();
}

// Transforms of the detrending basis: the segment's DFT after removing
// a + b (t - c) is DFT(w x) - a DFT(w) - b DFT(w (t - c)) (linearity), so the
// trend is removed in the frequency domain and the time-domain pass over the
// samples is a single fused multiply-and-sum. DFT(w) of a cosine-sum window is
// zero beyond its last coefficient, so mean removal touches a few ordinates.
struct DetrendBasis {
  std::vector<std::complex<double>> window_dft;  // DFT(w), k = 0 .. n/2
  long long window_dft_last = 0;                 // last k with DFT(w)_k != 0
  std::vector<std::complex<double>> ramp_dft;    // DFT(w (t - c)); kLinear only
};

DetrendBasis MakeDetrendBasis(std::span<const double> window, Detrend detrend, const RealFftPlan& plan) {
  DetrendBasis basis;
  if (detrend == Detrend::kNone) return basis;
  const long long n = static_cast<long long>(window.size());
  const auto half = static_cast<std::size_t>(n / 2 + 1);
  AlignedBuffer<double> in(static_cast<std::size_t>(n));
  AlignedBuffer<std::complex<double>> out(half);
  for (long long t = 0; t < n; ++t) in[static_cast<std::size_t>(t)] = window[static_cast<std::size_t>(t)];
  plan.Forward(in.span(), out.span());
  basis.window_dft.assign(out.data(), out.data() + half);
  const double w0 = std::abs(basis.window_dft[0]);
  for (std::size_t k = 0; k < half; ++k) {
    if (std::abs(basis.window_dft[k]) > 1e-13 * w0) basis.window_dft_last = static_cast<long long>(k);
  }
  if (detrend == Detrend::kLinear) {
    const double centre = 0.5 * static_cast<double>(n - 1);
    for (long long t = 0; t < n; ++t) {
      in[static_cast<std::size_t>(t)] = window[static_cast<std::size_t>(t)] * (static_cast<double>(t) - centre);
    }
    plan.Forward(in.span(), out.span());
    basis.ramp_dft.assign(out.data(), out.data() + half);
  }
  return basis;
}

// Sums |X_k|^2 over segments [first, last) into acc (size N/2 + 1).
void AccumulateSegments(std::span<const double> samples, std::span<const double> window, long long hop, Detrend detrend,
                        const DetrendBasis& basis, const RealFftPlan& plan, long long first, long long last,
                        std::vector<double>& acc) {
  const long long n = static_cast<long long>(window.size());
  AlignedBuffer<double> buffer(static_cast<std::size_t>(n));
  AlignedBuffer<std::complex<double>> spectrum(static_cast<std::size_t>(n / 2 + 1));
  const double centre = 0.5 * static_cast<double>(n - 1);
  const double nd = static_cast<double>(n);
  const double tt = nd * (nd * nd - 1.0) / 12.0;  // sum_t (t - centre)^2
  double* buf = buffer.data();
  const double* w = window.data();
  const long long half = n / 2 + 1;
  for (long long s = first; s < last; ++s) {
    ThrowIfInterrupted();
    const double* x = samples.data() + s * hop;
    // Four independent partial sums held in registers: a single accumulator
    // chain would make this loop latency-bound (measured 4x slower).
    double sx0 = 0.0, sx1 = 0.0, sx2 = 0.0, sx3 = 0.0;
    double st0 = 0.0, st1 = 0.0, st2 = 0.0, st3 = 0.0;
    long long t = 0;
    if (detrend == Detrend::kNone) {
      for (; t < n; ++t) buf[t] = w[t] * x[t];
    } else {
      double td = 0.0;
      for (; t + 4 <= n; t += 4, td += 4.0) {
        const double v0 = x[t];
        const double v1 = x[t + 1];
        const double v2 = x[t + 2];
        const double v3 = x[t + 3];
        buf[t] = w[t] * v0;
        buf[t + 1] = w[t + 1] * v1;
        buf[t + 2] = w[t + 2] * v2;
        buf[t + 3] = w[t + 3] * v3;
        sx0 += v0;
        sx1 += v1;
        sx2 += v2;
        sx3 += v3;
        st0 += td * v0;
        st1 += (td + 1.0) * v1;
        st2 += (td + 2.0) * v2;
        st3 += (td + 3.0) * v3;
      }
      for (; t < n; ++t) {
        buf[t] = w[t] * x[t];
        sx0 += x[t];
        st0 += static_cast<double>(t) * x[t];
      }
    }
    const double sum_x = (sx0 + sx1) + (sx2 + sx3);
    const double sum_tx = (st0 + st1) + (st2 + st3);
    plan.Forward(buffer.span(), spectrum.span());
    const std::complex<double>* z = spectrum.data();
    double* out = acc.data();
    if (detrend == Detrend::kNone) {
      for (long long k = 0; k < half; ++k) out[k] += std::norm(z[k]);
      continue;
    }
    const double a = sum_x / nd;
    const std::complex<double>* wd = basis.window_dft.data();
    if (detrend == Detrend::kMean) {
      const long long lo = std::min(half, basis.window_dft_last + 1);
      for (long long k = 0; k < lo; ++k) out[k] += std::norm(z[k] - a * wd[k]);
      for (long long k = lo; k < half; ++k) out[k] += std::norm(z[k]);
      continue;
    }
    // sum (t - c) x = sum t x - c sum x
    const double b = (sum_tx - centre * sum_x) / tt;
    const std::complex<double>* rd = basis.ramp_dft.data();
    for (long long k = 0; k < half; ++k) out[k] += std::norm(z[k] - a * wd[k] - b * rd[k]);
  }
}

Expected<long long> ResolveSegment(const WelchOptions& options, long long record, double sample_rate_hz) {
  long long segment = options.segment_samples;
  if (segment == 0 && options.segment_s > 0.0) {
    segment = std::llround(options.segment_s * sample_rate_hz);
  }
  if (segment == 0) segment = DefaultWelchSegmentSamples(record);
  if (segment < kMinSegment) {
    return InputError("PSD segment of " + std::to_string(segment) + " samples is too short; " +
                      "required >= " + std::to_string(kMinSegment));
  }
  if (segment > record) {
    return InputError("PSD segment of " + std::to_string(segment) + " samples (" +
                      FormatSeconds(static_cast<double>(segment) / sample_rate_hz) + " s) is longer than the record (" +
                      std::to_string(record) + " samples, " +
                      FormatSeconds(static_cast<double>(record) / sample_rate_hz) + " s)");
  }
  if (segment > (1LL << 30)) {
    return InputError("PSD segment of " + std::to_string(segment) + " samples is too long; required <= 2^30");
  }
  return segment;
}

// The density of the summed periodograms `acc` of `segments` segments
// (the normalisation and binning of ComputeWelchPsd).
Expected<PsdEstimate> PsdFromSums(std::span<const double> acc, long long segments, std::span<const double> window,
                                  long long hop, double sample_rate_hz, const WelchOptions& options) {
  const auto n = static_cast<long long>(window.size());

  double sum_w2 = 0.0;
  for (double v : window) sum_w2 += v * v;
  const double scale = 2.0 / (sample_rate_hz * sum_w2 * static_cast<double>(segments));

  PsdEstimate psd;
  psd.window = std::string(ToString(options.window));
  psd.segment_samples = n;
  psd.segments_averaged = segments;
  psd.sample_rate_hz = sample_rate_hz;
  const long long last = n / 2;
  psd.freq_hz.resize(static_cast<std::size_t>(last));
  psd.density.resize(static_cast<std::size_t>(last));
  const double df = sample_rate_hz / static_cast<double>(n);
  for (long long k = 1; k <= last; ++k) {
    // The Nyquist ordinate of an even N keeps the factor 2 too, so that it is an
    // unbiased density like the others (scipy halves it instead); a Parseval sum
    // then gives it half weight.
    const double g = scale * acc[static_cast<std::size_t>(k)];
    if (!std::isfinite(g)) {
      return InputError("PSD: the samples contain NaN or Inf");
    }
    psd.freq_hz[static_cast<std::size_t>(k - 1)] = df * static_cast<double>(k);
    psd.density[static_cast<std::size_t>(k - 1)] = g;
  }

  const std::vector<OrdinateBin> bins = MakeLogOrdinateBins(1, last, options.bins_per_decade);
  if (!bins.empty()) {
    std::vector<long long> counts;
    counts.reserve(bins.size());
    for (const auto& bin : bins) counts.push_back(bin.count);
    auto edf = WelchBinEdf(window, hop, segments, counts);
    if (!edf) return std::unexpected(edf.error());
    for (std::size_t b = 0; b < bins.size(); ++b) {
      double f = 0.0;
      double g = 0.0;
      for (long long k = bins[b].first; k < bins[b].first + bins[b].count; ++k) {
        f += psd.freq_hz[static_cast<std::size_t>(k - 1)];
        g += psd.density[static_cast<std::size_t>(k - 1)];
      }
      const double m = static_cast<double>(bins[b].count);
      psd.binned_freq_hz.push_back(f / m);
      psd.binned_density.push_back(g / m);
      psd.binned_count.push_back(bins[b].count);
      psd.binned_edf.push_back((*edf)[b]);
    }
  }
  return psd;
}

}  // namespace

std::string_view ToString(Detrend detrend) {
  for (const auto& row : kDetrendNames) {
    if (row.detrend == detrend) return row.name;
  }
  return "unknown";
}

Expected<Detrend> ParseDetrend(std::string_view name) {
  std::string accepted;
  for (const auto& row : kDetrendNames) {
    if (row.name == name) return row.detrend;
    accepted += (accepted.empty() ? "" : ", ") + std::string(row.name);
  }
  return UsageError("unknown detrend " + Quote(name) + "; expected one of " + accepted);
}

long long DefaultWelchSegmentSamples(long long record_samples) {
  if (record_samples < kMinRecord) return 0;
  // 16 segments at 50 % overlap span 17 N / 2 samples.
  const long long limit = std::min(kMaxDefaultSegment, 2 * record_samples / 17);
  long long n = 1;
  while (2 * n <= limit) n *= 2;
  if (n >= kMinRecord) return n;
  n = 1;
  while (2 * n <= record_samples) n *= 2;
  return n;
}

long long WelchHopSamples(long long segment_samples, double overlap) {
  const long long shared = std::llround(overlap * static_cast<double>(segment_samples));
  return std::max<long long>(1, segment_samples - shared);
}

Status WelchOptions::Validate() const {
  if (segment_samples < 0) {
    return UsageError("WelchOptions::segment_samples = " + std::to_string(segment_samples) +
                      "; required >= 0 (0 = default)");
  }
  if (segment_samples > 0 && segment_samples < kMinSegment) {
    return UsageError("WelchOptions::segment_samples = " + std::to_string(segment_samples) +
                      "; required >= " + std::to_string(kMinSegment));
  }
  if (!std::isfinite(segment_s) || segment_s < 0.0) {
    return UsageError("WelchOptions::segment_s = " + FormatSeconds(segment_s) +
                      "; required finite and >= 0 (0 = default)");
  }
  if (segment_samples > 0 && segment_s > 0.0) {
    return UsageError("WelchOptions: segment_samples = " + std::to_string(segment_samples) +
                      " and segment_s = " + FormatSeconds(segment_s) + " both set; set only one");
  }
  if (!(overlap >= 0.0 && overlap < 1.0)) {
    return UsageError("WelchOptions::overlap = " + FormatSeconds(overlap) + "; required in [0, 1)");
  }
  if (bins_per_decade < 0 || bins_per_decade > 1000) {
    return UsageError("WelchOptions::bins_per_decade = " + std::to_string(bins_per_decade) +
                      "; required in 0 .. 1000 (0 = no binned output)");
  }
  if (threads < 1) {
    return UsageError("WelchOptions::threads = " + std::to_string(threads) + "; required >= 1");
  }
  return {};
}

Expected<PsdEstimate> ComputeWelchPsd(std::span<const double> samples, double sample_rate_hz,
                                      const WelchOptions& options) {
  if (auto st = options.Validate(); !st) return std::unexpected(st.error());
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0)) {
    return InputError("PSD: sample rate " + FormatSeconds(sample_rate_hz) + " Hz; required finite and > 0");
  }
  const long long record = static_cast<long long>(samples.size());
  if (record < kMinRecord) {
    return InputError("PSD: record of " + std::to_string(record) +
                      " samples is too short; required >= " + std::to_string(kMinRecord));
  }
  auto segment_or = ResolveSegment(options, record, sample_rate_hz);
  if (!segment_or) return std::unexpected(segment_or.error());
  const long long n = *segment_or;
  const long long hop = WelchHopSamples(n, options.overlap);
  const long long segments = (record - n) / hop + 1;

  auto plan = RealFftPlan::Get(n, options.fft_rigor);
  if (!plan) return std::unexpected(plan.error());
  const std::vector<double> window = MakeWindow(options.window, n);
  const long long half = n / 2 + 1;
  const DetrendBasis basis = MakeDetrendBasis(window, options.detrend, **plan);

  // Contiguous blocks of segments per thread, summed in thread order.
  const long long threads = std::min<long long>(options.threads, segments);
  std::vector<std::vector<double>> partial(static_cast<std::size_t>(threads),
                                           std::vector<double>(static_cast<std::size_t>(half), 0.0));
  ParallelRanges(static_cast<std::size_t>(segments), static_cast<int>(threads),
                 [&](std::size_t part, std::size_t first, std::size_t last) {
                   AccumulateSegments(samples, window, hop, options.detrend, basis, **plan,
                                      static_cast<long long>(first), static_cast<long long>(last), partial[part]);
                 });
  for (long long i = 1; i < threads; ++i) {
    for (long long k = 0; k < half; ++k) {
      partial[0][static_cast<std::size_t>(k)] += partial[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)];
    }
  }
  return PsdFromSums(partial[0], segments, window, hop, sample_rate_hz, options);
}

struct WelchStream::State {
  long long segment = 0;
  long long hop = 0;
  long long segments = 0;
  double sample_rate_hz = 0.0;
  WelchOptions options;
  std::shared_ptr<const RealFftPlan> plan;
  std::vector<double> window;
  DetrendBasis basis;
  std::vector<double> sums;
  std::vector<double> pending;  ///< samples not yet in a whole segment
};

WelchStream::WelchStream() = default;
WelchStream::~WelchStream() = default;
WelchStream::WelchStream(WelchStream&&) noexcept = default;
WelchStream& WelchStream::operator=(WelchStream&&) noexcept = default;

Expected<WelchStream> WelchStream::Create(long long record_samples, double sample_rate_hz,
                                          const WelchOptions& options) {
  if (auto st = options.Validate(); !st) return std::unexpected(st.error());
  if (!(std::isfinite(sample_rate_hz) && sample_rate_hz > 0.0))
    return InputError("PSD: sample rate " + FormatSeconds(sample_rate_hz) + " Hz; required finite and > 0");
  if (record_samples < kMinRecord)
    return InputError("PSD: record of " + std::to_string(record_samples) +
                      " samples is too short; required >= " + std::to_string(kMinRecord));
  auto segment = ResolveSegment(options, record_samples, sample_rate_hz);
  if (!segment) return std::unexpected(segment.error());
  auto plan = RealFftPlan::Get(*segment, options.fft_rigor);
  if (!plan) return std::unexpected(plan.error());
  WelchStream out;
  out.state_ = std::make_unique<State>();
  State& st = *out.state_;
  st.segment = *segment;
  st.hop = WelchHopSamples(st.segment, options.overlap);
  st.sample_rate_hz = sample_rate_hz;
  st.options = options;
  st.plan = *plan;
  st.window = MakeWindow(options.window, st.segment);
  st.basis = MakeDetrendBasis(st.window, options.detrend, **plan);
  st.sums.assign(static_cast<std::size_t>(st.segment / 2 + 1), 0.0);
  st.pending.reserve(static_cast<std::size_t>(st.segment));
  return out;
}

void WelchStream::Add(std::span<const double> samples) {
  State& st = *state_;
  st.pending.insert(st.pending.end(), samples.begin(), samples.end());
  const auto have = static_cast<long long>(st.pending.size());
  if (have < st.segment) return;
  const long long whole = (have - st.segment) / st.hop + 1;
  AccumulateSegments(st.pending, st.window, st.hop, st.options.detrend, st.basis, *st.plan, 0, whole, st.sums);
  st.segments += whole;
  st.pending.erase(st.pending.begin(), st.pending.begin() + static_cast<std::ptrdiff_t>(whole * st.hop));
}

std::size_t WelchStream::bytes() const {
  const State& st = *state_;
  return (st.pending.capacity() + st.sums.capacity() + st.window.capacity() +
          4 * static_cast<std::size_t>(st.segment)) *
         sizeof(double);
}

Expected<PsdEstimate> WelchStream::Finish() const {
  const State& st = *state_;
  if (st.segments == 0) return InputError("PSD: no whole segment was added");
  return PsdFromSums(st.sums, st.segments, st.window, st.hop, st.sample_rate_hz, st.options);
}

}  // namespace sn
