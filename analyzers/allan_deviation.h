// The Allan-family curve of one channel: deviations on a tau grid with their
// noise identification, EDF and chi-square confidence interval.
//
// Use kOverlapping (OADEV, the default; what the fitters use) unless a user asks
// for another member: kNonOverlapping (ADEV) wastes data, kModified (MDEV)
// separates white from flicker PM, kOverlappingHadamard (OHDEV) ignores a
// linear drift of the rate, kTotal (TOTDEV) has more EDF at long tau.
//
// Pipeline per call: the rate samples are integrated once into a reusable phase
// buffer (allan_kernels.h: mean removed, long double cumulative sum), the
// variance of every tau is an O(n) pass over it, then per tau the noise type
// (noise_identification.h), the EDF (edf.h) and the interval (chi_square.h).
//
// References: NIST SP 1065 (2008) eqs. (7), (11), (14), (19), (25), (45);
// Greenhall & Riley, PTTI 2003 (EDF); Riley & Greenhall, EFTF 2004 (noise ID).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "analyzers/allan_statistic.h"
#include "analyzers/edf.h"
#include "analyzers/tau_grid.h"
#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/sample_buffer.h"

namespace sn {

struct AllanOptions {
  AllanStatistic statistic = AllanStatistic::kOverlapping;  ///< which member of the family
  TauGridKind grid = TauGridKind::kOctave;                  ///< how the averaging factors m are chosen
  int taus_per_decade = 10;                                 ///< K, for TauGridKind::kPerDecade only
  /// Explicit averaging factors; when not empty they replace `grid` (sorted,
  /// de-duplicated, clipped to the stop ratio like a grid).
  std::vector<long long> averaging_factors;
  double confidence = 0.683;  ///< two-sided level of [deviation_low, deviation_high]
  /// false: samples are rate ("frequency") data [units]; true: phase data [units*s],
  /// e.g. clock time error in s (the Stable32 reference sets).
  bool phase_input = false;
  bool compute_intervals = true;  ///< noise ID + EDF + interval; false: deviation only
  int threads = 1;                ///< threads of the OADEV/OHDEV walk (results do not depend on it)
  /// kSampled (default): exact EDF of the sampled power laws where known (OADEV of
  /// white and RW rate noise), Greenhall-Riley otherwise; kGreenhallRiley:
  /// Greenhall-Riley everywhere, as Stable32 (edf.h explains the difference).
  EdfMethod edf_method = EdfMethod::kSampled;
  /// Noise exponents to use instead of the identification: empty = identify per
  /// tau; one value = that alpha at every tau; one per tau = as given (the
  /// Stable32 'Alpha' column, for reproducing its intervals).
  std::vector<int> alpha_override;
  /// Compute without a phase buffer of n + 1 doubles (analyzers/blocked_phase.h):
  /// memory ~3 % of the samples' instead of 100 %, for a caller who cannot
  /// give its samples up to an in-place phase (the Python module). The
  /// overlapping statistic of rate samples only (usage error otherwise); the
  /// deviations agree with the buffered computation to rounding (~1e-15).
  bool bounded_memory = false;

  /// Usage error naming the field, its value and the rule.
  [[nodiscard]] Status Validate() const;
};

/// What the computation did beyond the curve, for the caller to report.
struct AllanSummary {
  TauGrid grid;               ///< factors used, the bound, what was clipped
  double removed_mean = 0.0;  ///< mean of the rate samples (rate input) [units]
  /// Empty, or one line saying which taus were dropped and why (for a warning).
  std::string clip_message;
};

/// Computes one Allan-family curve of `samples` taken at `sample_rate_hz`.
/// tau = m / sample_rate_hz; deviation in the rate's units (rate input) or in
/// phase units per second (phase input, i.e. fractional frequency for a clock).
/// Fills every field of AllanCurve (term_count = Stable32's '#', alpha, edf and
/// the bounds; the bounds and edf are NaN when compute_intervals is false).
/// `workspace` (optional) is the reusable phase buffer (n + 1 doubles, huge
/// pages); without it a buffer is mapped for the call. When `samples` lie in
/// `workspace` itself (samples.data() == workspace->data(), capacity >= n + 1)
/// the phase is built over them in place: no second n-sample buffer, and the
/// samples are destroyed (rate input only).
/// Fails: usage error on invalid options; input error on a bad rate, a non-finite
/// sample, too few samples for m = 1, or an explicit factor list with nothing
/// left after clipping.
[[nodiscard]] Expected<AllanCurve> ComputeAllanCurve(std::span<const double> samples, double sample_rate_hz,
                                                     const AllanOptions& options, AllanSummary* summary = nullptr,
                                                     SampleBuffer* workspace = nullptr);

/// Several statistics from one phase integration (`options.statistic` is
/// ignored; each statistic gets its own grid and clip summary). Same failures.
[[nodiscard]] Expected<std::vector<AllanCurve>> ComputeAllanCurves(
    std::span<const double> samples, double sample_rate_hz, std::span<const AllanStatistic> statistics,
    const AllanOptions& options, std::vector<AllanSummary>* summaries = nullptr, SampleBuffer* workspace = nullptr);

class OverlappingAllanStream;

/// The OADEV curve of a streamed record (streaming_allan.h) on the stream's
/// factors: identification, EDF and intervals as ComputeAllanCurve, the EDF of
/// a strided factor Greenhall-Riley's with its stride (edf.h). Only
/// grid-independent options are read (confidence, compute_intervals,
/// edf_method, alpha_override). Input error before every sample was added.
[[nodiscard]] Expected<AllanCurve> AllanCurveFromStream(const OverlappingAllanStream& stream, double sample_rate_hz,
                                                        const AllanOptions& options);

}  // namespace sn
