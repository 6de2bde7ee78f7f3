#include "analyzers/allan_deviation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <string>

#include "analyzers/allan_kernels.h"
#include "analyzers/blocked_phase.h"
#include "analyzers/edf.h"
#include "analyzers/noise_identification.h"
#include "analyzers/streaming_allan.h"
#include "lib/chi_square.h"
#include "lib/message_text.h"

namespace sn {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string FormatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g s", s);
  return buf;
}

// What a curve needs of the phase: its variances at the factors, and the noise
// identification at a factor; from a phase buffer, or from a BlockedPhase.
struct PhaseAccess {
  long long points = 0;
  std::function<void(AllanStatistic, std::span<const long long>, std::span<double>)> variances;
  std::function<Expected<NoiseIdentification>(long long m, AllanStatistic, std::vector<double>&)> identify;
  /// A streamed record (streaming_allan.h): the samples between the
  /// estimator's terms at m and the terms it sums. Empty: every term, TermCount.
  std::function<long long(long long m)> stride;
  std::function<long long(long long m)> terms;
};

PhaseAccess BufferAccess(std::span<const double> x, const AllanOptions& options) {
  PhaseAccess a;
  a.points = static_cast<long long>(x.size());
  a.variances = [x, threads = options.threads](AllanStatistic s, std::span<const long long> m, std::span<double> v) {
    AllanVariances(s, x, m, v, threads);
  };
  a.identify = [x, phase = options.phase_input](long long m, AllanStatistic s, std::vector<double>& scratch) {
    return IdentifyNoiseAtFactor(x, m, phase, s, scratch);
  };
  return a;
}

// The overlapping statistic of rate samples in the samples' memory: the
// variances from the blocked phase, the identification from its m-sample
// sums, and R(n) = MVAR/OAVAR (the B1 ratio's white/flicker PM test) from it too.
PhaseAccess BlockedAccess(const BlockedPhase& phase, const AllanOptions& options) {
  PhaseAccess a;
  a.points = phase.points();
  a.variances = [&phase, threads = options.threads](AllanStatistic, std::span<const long long> m, std::span<double> v) {
    OverlappingAllanVariances(phase, m, v, threads);
  };
  a.identify = [&phase](long long m, AllanStatistic s, std::vector<double>& scratch) {
    const long long n_pts = phase.points();
    const auto modified_ratio = [&]() -> double {
      const long long ms[1] = {m};
      double oavar[1];
      OverlappingAllanVariances(phase, ms, oavar);
      return ModifiedAllanVariance(phase, m) / oavar[0];
    };
    // An m without enough phase points is refused before the sums are taken.
    if (m < 1 || n_pts < 2 * m + 1) return IdentifyNoiseFromSums({}, n_pts, m, s, modified_ratio, scratch);
    return IdentifyNoiseFromSums(phase.Sums(m, AveragesForIdentification(n_pts, m)), n_pts, m, s, modified_ratio,
                                 scratch);
  };
  return a;
}

// A streamed record: everything from the stream's sums (streaming_allan.h).
PhaseAccess StreamAccess(const OverlappingAllanStream& stream) {
  PhaseAccess a;
  a.points = stream.points();
  a.variances = [&stream](AllanStatistic, std::span<const long long> m, std::span<double> v) {
    const std::vector<double> all = stream.Variances();
    for (std::size_t k = 0; k < m.size(); ++k) {
      const auto at = std::find(stream.factors().begin(), stream.factors().end(), m[k]) - stream.factors().begin();
      v[k] = all[static_cast<std::size_t>(at)];
    }
  };
  a.identify = [&stream](long long m, AllanStatistic s, std::vector<double>& scratch) {
    return IdentifyNoiseFromSums(
        stream.IdentificationSums(m), stream.points(), m, s, [&stream, m] { return stream.ModifiedRatio(m); }, scratch);
  };
  a.stride = [&stream](long long m) { return stream.StrideAt(m); };
  a.terms = [&stream](long long m) { return stream.TermsAt(m); };
  return a;
}

Expected<AllanCurve> CurveFromPhase(const PhaseAccess& x, double tau0, AllanStatistic statistic,
                                    const AllanOptions& options, AllanSummary* summary) {
  const long long n_pts = x.points;
  const long long n_rate = n_pts - 1;
  Expected<TauGrid> grid = options.averaging_factors.empty()
                               ? MakeTauGrid(options.grid, options.taus_per_decade, statistic, n_rate)
                               : MakeTauGridFromFactors(options.averaging_factors, statistic, n_rate);
  if (!grid) return std::unexpected(grid.error().WithContext(std::string(AllanStatisticName(statistic))));
  const std::size_t k_taus = grid->m.size();
  if (options.alpha_override.size() > 1 && options.alpha_override.size() != k_taus) {
    return UsageError("AllanOptions::alpha_override has " + std::to_string(options.alpha_override.size()) +
                      " values for " + std::to_string(k_taus) + " taus; required 0, 1 or one per tau");
  }

  AllanCurve curve;
  curve.statistic = std::string(AllanStatisticName(statistic));
  curve.sample_period_s = tau0;
  curve.samples = n_rate;
  curve.confidence = options.confidence;
  curve.m = grid->m;
  curve.tau_s.resize(k_taus);
  curve.deviation.resize(k_taus);
  curve.deviation_low.assign(k_taus, kNaN);
  curve.deviation_high.assign(k_taus, kNaN);
  curve.edf.assign(k_taus, kNaN);
  curve.term_count.resize(k_taus);
  curve.alpha.assign(k_taus, 0);

  std::vector<double> variance(k_taus);
  x.variances(statistic, curve.m, variance);
  // Phase data in seconds: the differences are tau0 times rate differences.
  const double scale = options.phase_input ? 1.0 / tau0 : 1.0;
  std::vector<double> scratch;
  for (std::size_t k = 0; k < k_taus; ++k) {
    const long long m = curve.m[k];
    curve.tau_s[k] = static_cast<double>(m) * tau0;
    curve.deviation[k] = std::sqrt(variance[k]) * scale;
    curve.term_count[k] = x.terms ? x.terms(m) : TermCount(statistic, n_pts, m);
    if (!options.compute_intervals) continue;
    int alpha = 0;
    if (options.alpha_override.size() == 1) {
      alpha = options.alpha_override[0];
    } else if (!options.alpha_override.empty()) {
      alpha = options.alpha_override[k];
    } else {
      auto id = x.identify(m, statistic, scratch);
      if (!id) return std::unexpected(id.error().WithContext(curve.statistic));
      alpha = id->alpha;
      // With fewer than 30 averages the B1 ratio separates noise types poorly;
      // a phase-noise reading there (alpha >= 1, from B1 ~ B1(N, -2) and R(n))
      // after an FM type at the shorter tau would multiply the EDF of the least
      // certain points (e.g. 4 -> 150 at the last gps tau). Power-law sums do
      // not return to PM at long tau, so such a reading keeps the previous
      // alpha; on the reference sets this is what Stable32 reports (gps, pink,
      // PHASE.DAT last taus).
      if (id->method == NoiseIdMethod::kB1Ratio && k > 0 && alpha >= 1 && curve.alpha[k - 1] < 1) {
        alpha = curve.alpha[k - 1];
      }
    }
    curve.alpha[k] = alpha;
    const long long stride = x.stride ? x.stride(m) : 1;
    auto edf = stride == 1 ? StatisticEdf(statistic, alpha, m, n_pts, options.edf_method)
                           : GreenhallEdfWithStride(std::clamp(alpha, -2, 2), 2, m, n_pts, stride, false);
    if (!edf) return std::unexpected(edf.error().WithContext(curve.statistic));
    curve.edf[k] = *edf;
    auto interval = ChiSquareDeviationInterval(curve.deviation[k], *edf, options.confidence);
    if (!interval) return std::unexpected(interval.error().WithContext(curve.statistic));
    curve.deviation_low[k] = interval->low;
    curve.deviation_high[k] = interval->high;
  }
  if (summary != nullptr) {
    summary->grid = *grid;
    summary->clip_message.clear();
    if (grid->clipped > 0) {
      summary->clip_message = curve.statistic + ": " + std::to_string(grid->clipped) + " tau value(s) from " +
                              FormatSeconds(static_cast<double>(grid->first_clipped) * tau0) +
                              " dropped: above the largest tau " +
                              FormatSeconds(static_cast<double>(grid->max_m) * tau0) + " (m <= n/" +
                              std::to_string(StopRatio(statistic)) + " for " + curve.statistic + ")";
    }
  }
  return curve;
}

}  // namespace

Status AllanOptions::Validate() const {
  if (grid == TauGridKind::kPerDecade && averaging_factors.empty() && taus_per_decade < 1) {
    return UsageError("AllanOptions::taus_per_decade = " + std::to_string(taus_per_decade) + "; required > 0");
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    return UsageError("AllanOptions::confidence = " + FormatNumber(confidence) + "; required 0 < confidence < 1");
  }
  for (long long m : averaging_factors) {
    if (m < 1) {
      return UsageError("AllanOptions::averaging_factors contains " + std::to_string(m) + "; required >= 1");
    }
  }
  if (threads < 1) return UsageError("AllanOptions::threads = " + std::to_string(threads) + "; required >= 1");
  for (int alpha : alpha_override) {
    if (alpha < -4 || alpha > 2) {
      return UsageError("AllanOptions::alpha_override contains " + std::to_string(alpha) +
                        "; required -4 <= alpha <= 2");
    }
  }
  return {};
}

Expected<std::vector<AllanCurve>> ComputeAllanCurves(std::span<const double> samples, double sample_rate_hz,
                                                     std::span<const AllanStatistic> statistics,
                                                     const AllanOptions& options, std::vector<AllanSummary>* summaries,
                                                     SampleBuffer* workspace) {
  if (auto valid = options.Validate(); !valid) return std::unexpected(valid.error());
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) {
    // The rate is the recording's (or a results file's): an input error.
    return InputError("sample_rate_hz = " + FormatNumber(sample_rate_hz) + "; required finite and > 0");
  }
  const double tau0 = 1.0 / sample_rate_hz;
  const double mean = AccurateMean(samples);
  if (!std::isfinite(mean)) {
    return InputError("the samples contain NaN or Inf; the Allan analysis needs finite samples");
  }
  if (samples.size() < 2) {
    return InputError(std::to_string(samples.size()) + " samples; the Allan analysis needs more");
  }
  if (options.bounded_memory) {
    // No phase buffer: the overlapping statistic of rate samples only.
    if (options.phase_input)
      return UsageError("AllanOptions::bounded_memory is for rate samples; phase input is its own phase");
    for (AllanStatistic s : statistics)
      if (s != AllanStatistic::kOverlapping)
        return UsageError("AllanOptions::bounded_memory computes oadev only, not " +
                          std::string(AllanStatisticName(s)));
    const BlockedPhase phase(samples);
    const PhaseAccess access = BlockedAccess(phase, options);
    std::vector<AllanCurve> curves;
    if (summaries != nullptr) summaries->assign(statistics.size(), AllanSummary{});
    for (std::size_t s = 0; s < statistics.size(); ++s) {
      AllanSummary* summary = summaries != nullptr ? &(*summaries)[s] : nullptr;
      auto curve = CurveFromPhase(access, tau0, statistics[s], options, summary);
      if (!curve) return std::unexpected(curve.error());
      if (summary != nullptr) summary->removed_mean = phase.mean();
      curves.push_back(std::move(*curve));
    }
    return curves;
  }
  std::span<const double> x;
  SampleBuffer local;
  double removed_mean = 0.0;
  if (options.phase_input) {
    x = samples;
  } else {
    SampleBuffer& buffer = workspace != nullptr ? *workspace : local;
    const bool in_place = workspace != nullptr && samples.data() == workspace->data();
    if (in_place && workspace->capacity() < samples.size() + 1)
      return UsageError("in-place Allan analysis: the workspace holding the samples needs capacity n + 1 = " +
                        std::to_string(samples.size() + 1));
    buffer.Resize(samples.size() + 1);  // in place: the same mapping, the samples kept until overwritten
    removed_mean = BuildPhaseFromRate(samples, buffer.span());
    x = buffer.span();
  }
  std::vector<AllanCurve> curves;
  curves.reserve(statistics.size());
  if (summaries != nullptr) summaries->assign(statistics.size(), AllanSummary{});
  for (std::size_t s = 0; s < statistics.size(); ++s) {
    AllanSummary* summary = summaries != nullptr ? &(*summaries)[s] : nullptr;
    auto curve = CurveFromPhase(BufferAccess(x, options), tau0, statistics[s], options, summary);
    if (!curve) return std::unexpected(curve.error());
    if (summary != nullptr) summary->removed_mean = removed_mean;
    curves.push_back(std::move(*curve));
  }
  return curves;
}

Expected<AllanCurve> AllanCurveFromStream(const OverlappingAllanStream& stream, double sample_rate_hz,
                                          const AllanOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  if (stream.added() != stream.points() - 1)
    return InputError("streamed OADEV: " + std::to_string(stream.added()) + " of " +
                      std::to_string(stream.points() - 1) + " samples added");
  AllanOptions o = options;
  o.averaging_factors = stream.factors();
  o.phase_input = false;
  return CurveFromPhase(StreamAccess(stream), 1.0 / sample_rate_hz, AllanStatistic::kOverlapping, o, nullptr);
}

Expected<AllanCurve> ComputeAllanCurve(std::span<const double> samples, double sample_rate_hz,
                                       const AllanOptions& options, AllanSummary* summary, SampleBuffer* workspace) {
  const AllanStatistic one[1] = {options.statistic};
  std::vector<AllanSummary> summaries;
  auto curves =
      ComputeAllanCurves(samples, sample_rate_hz, one, options, summary != nullptr ? &summaries : nullptr, workspace);
  if (!curves) return std::unexpected(curves.error());
  if (summary != nullptr) *summary = summaries.front();
  return std::move(curves->front());
}

}  // namespace sn
