// Equivalent degrees of freedom (EDF) of the Allan-family variance estimators:
// the general Greenhall-Riley algorithm, the simple NIST table, the TOTVAR
// table, and the exact Gaussian EDF of the overlapping AV for any stationary
// rate process given its autocovariance.
//
// nu * AV_hat / AV ~ chi2_nu approximately; the EDF also weights the fitters
// (Var(AV_hat) = 2 AV^2 / nu).
//
// References:
//  [1] C. A. Greenhall, W. J. Riley, "Uncertainty of stability variances based on
//      finite differences", Proc. 35th PTTI (2003), eqs. (7)-(13), Tables 1-3
//      (the algorithm Stable32 and allantools' edf_greenhall implement).
//  [2] NIST SP 1065 (2008), sec. 5.3.3 Table 5 (simple OAVAR EDF), Table 7 (TOTVAR).
//  [3] docs/theory.md, EDF and confidence intervals (exact Gaussian EDF of the overlapping AV).
#pragma once

#include <span>

#include "analyzers/allan_statistic.h"
#include "lib/error.h"

namespace sn {

/// Greenhall-Riley EDF [1] of a variance built from d-th phase differences.
///   alpha: power-law exponent of S_y(f) ~ f^alpha, integer in [-4, 2] with
///          alpha + 2 d > 1 (so d = 2 allows alpha >= -2, d = 3 allows >= -4);
///   d: 1 (first differences), 2 (Allan family), 3 (Hadamard family);
///   m: averaging factor; n_phase: number of phase points N (rate samples + 1);
///   overlapping: stride 1 (OADEV, OHDEV, MDEV) instead of m (ADEV, HDEV);
///   modified: the modified variances (MDEV, TDEV: filter factor F = 1).
/// Cases 1-4 of [1, sec. 5] with J_max = 100: the exact basic sum [1, eq. (10)]
/// when J <= J_max, else the asymptotic Tables 1-3. Case 4 (white PM, unmodified)
/// is evaluated exactly for every r = M/S, including r <= d which [1] leaves to
/// the sum: 1/edf = (1/M) [1 + 2 sum_{l=1}^{min(d, ceil(r)-1)} (1 - l/r) rho_l^2],
/// rho_l the normalised autocorrelation of the binomial filter (for r > d this is
/// [1]'s a0 - a1/r with a0 = C(4d,2d)/C(2d,d)^2, a1 = d/2).
/// The t^2 ln|t| kernel (flicker PM) is evaluated in a cancellation-free form, so
/// large m (10^7) is accurate. Input error on arguments outside these ranges or
/// when no estimator term exists (M < 1).
[[nodiscard]] Expected<double> GreenhallEdf(int alpha, int d, long long m, long long n_phase, bool overlapping,
                                            bool modified);

/// The same for an estimator whose terms start every `stride` samples
/// (1: overlapping, m: non-overlapping; a divisor of m): [1]'s stride factor
/// S = m / stride. The strided OADEV of a streamed record (streaming_allan.h)
/// uses it; for S > J_max/(d+1) the result depends on M/S = (N-L)/m only, the
/// full overlapping estimator's EDF. Input error as above, or on a stride that
/// does not divide m.
[[nodiscard]] Expected<double> GreenhallEdfWithStride(int alpha, int d, long long m, long long n_phase,
                                                      long long stride, bool modified);

/// The simple EDF approximations for the overlapping Allan variance [2, Table 5]
/// (docs/theory.md, EDF and confidence intervals), N = n_phase phase points:
///  alpha  2: (N+1)(N-2m) / (2(N-m))
///  alpha  1: exp( sqrt( ln((N-1)/(2m)) ln((2m+1)(N-1)/4) ) )
///  alpha  0: [3(N-1)/(2m) - 2(N-2)/N] 4m^2 / (4m^2+5)
///  alpha -1: m = 1: 2(N-2)^2/(2.3N-4.9); m >= 2: 5N^2 / (4m(N+3m))
///  alpha -2: (N-2)/m ((N-1)^2 - 3m(N-1) + 4m^2) / (N-3)^2
/// Input error for other alpha.
[[nodiscard]] Expected<double> SimpleOverlappingAllanEdf(int alpha, long long m, long long n_phase);

/// EDF of the total variance [2, Table 7]: b N/m - c with (b, c) = (1.50, 0) for
/// white FM, (1.17, 0.22) flicker FM, (0.93, 0.36) RW FM; for white and flicker
/// PM (not in the table) the simple OAVAR EDF above, as Stable32/allantools do.
[[nodiscard]] Expected<double> TotalVarianceEdf(int alpha, long long m, long long n_phase);

/// Which EDF model the curves use.
enum class EdfMethod {
  /// Exact Gaussian EDF of the OADEV for the *sampled* power laws a sensor
  /// record is (white FM: white rate samples; RW FM: a discrete random walk of
  /// the rate; white PM: Greenhall case 4, exact), Greenhall-Riley otherwise.
  /// Greenhall's continuous-time models differ from the sampled ones at small m:
  /// at m = 1 his EDF is 1.17x the exact one for white FM and 0.76x for RW FM,
  /// which moves the 68.3 % coverage to 64.5 % and 74.8 % (allan_coverage_test).
  kSampled,
  /// Greenhall-Riley everywhere: reproduces Stable32 / allantools bounds.
  kGreenhallRiley,
};

/// Exact Gaussian EDF of the overlapping AV of a discrete random walk of the
/// rate (y_k = y_{k-1} + w_k, w white) with n rate samples: the Allan
/// differences are g * w with the triangle g_j = j/m (1 <= j < m),
/// (2m - j)/m (m <= j < 2m), so c(h) = sum_j g_j g_{j+h} and the variance sum
/// of ExactOverlappingAllanEdf applies (AV = c(0)/2 = (2m^2 + 1)/(6m), the
/// sampled RRW form of docs/theory.md, Conventions). O(m^2): intended for
/// m <= 256; beyond, it equals Greenhall's EDF to < 1e-3 (edf_test).
/// Input error on m < 1 or M = n + 1 - 2m < 1.
[[nodiscard]] Expected<double> SampledRandomWalkOverlappingAllanEdf(long long m, long long n_rate);

/// EDF of `statistic` at factor m for noise alpha on N phase points: Greenhall's
/// algorithm with the statistic's (d, overlapping, modified), TOTVAR's table for
/// kTotal; with EdfMethod::kSampled the OADEV of white FM and RW FM at m <= 256
/// use the exact sampled EDFs above (beyond, they equal Greenhall's to < 1e-3). alpha is clamped into the statistic's
/// valid range first ([-2, 2] for the Allan family, [-4, 2] for Hadamard).
[[nodiscard]] Expected<double> StatisticEdf(AllanStatistic statistic, int alpha, long long m, long long n_phase,
                                            EdfMethod method = EdfMethod::kSampled);

/// The fitters' entry point: EDF of the overlapping AV of n rate samples at
/// factor m for power-law noise alpha = StatisticEdf(kOverlapping, alpha, m,
/// n + 1, method) (note: n rate samples, not phase points).
[[nodiscard]] Expected<double> OverlappingAllanEdf(int alpha, long long m, long long n_rate,
                                                   EdfMethod method = EdfMethod::kSampled);

/// Exact Gaussian EDF of the overlapping Allan variance of a zero-mean
/// stationary Gaussian rate process with autocovariance gamma(j) =
/// autocovariance[|j|] (zero beyond the span), at factor m with n rate samples
/// [3, sec. 4]: the Allan differences delta_k = mean(y_{k+m..k+2m-1}) -
/// mean(y_{k..k+m-1}) have covariance c(h) = sum_j gamma(j) r(h-j), r(d) =
/// (2m-3|d|)/m^2 (|d| <= m), -(2m-|d|)/m^2 (m < |d| < 2m); with M = n + 1 - 2m,
///   Var(AV_hat) = (1/(2M^2)) sum_{|h|<M} (M-|h|) c(h)^2,  EDF = 2 AV^2 / Var(AV_hat),
///   AV = c(0)/2.
/// c(h) is evaluated in O(1) per lag from prefix sums of gamma and j gamma (r is
/// piecewise linear), so the cost is O(span + m) time and memory. Input error on
/// an empty autocovariance, m < 1 or M < 1; numerical error when AV <= 0.
[[nodiscard]] Expected<double> ExactOverlappingAllanEdf(std::span<const double> autocovariance, long long m,
                                                        long long n_rate);

}  // namespace sn
