// The O(n)-per-tau inner loops of the Allan family, on phase data.
//
// Every statistic is computed from the phase x (N = n + 1 points). Rate samples
// y are turned into phase once, x_0 = 0, x_k = sum_{i<k} (y_i - mean(y)) in
// [units * samples] (tau0 = 1), so the differences below are m times the
// differences of m-sample averages. Accuracy at 10^9 samples: the mean is
// accumulated in long double over blocks of double SIMD partial sums, the
// cumulative sum runs in long double (64-bit mantissa) and is rounded to double
// once per point, and each variance sum adds double SIMD partial sums of 16384
// terms into a long double total. The error of a deviation is then a few
// 1e-16 relative plus the rounding of x itself (|x| eps / |second difference|);
// removing the mean keeps |x| ~ sigma sqrt(n) instead of n |mean| (a 1e4 sigma
// bias over 10^9 samples would otherwise cost 1e-3 relative at m = 1).
// allan_precision_test.cc measures it against a long-double brute force.
//
// References: [1] NIST SP 1065 (2008): eq. (7) ADEV, (11) OADEV, (14) MDEV,
// (19) OHDEV, (25) TOTDEV with the doubly reflected extension of sec. 5.2.11.
#pragma once

#include <span>

#include "analyzers/allan_statistic.h"

namespace sn {

/// Mean of the samples, accumulated in long double over double partial sums.
[[nodiscard]] double AccurateMean(std::span<const double> samples);

/// Writes phase[0] = 0, phase[k] = sum_{i<k} (rate[i] - mean) for k = 1..n
/// [rate units * samples] and returns the mean that was removed.
/// Requires phase.size() == rate.size() + 1 (checked by the caller). In place
/// allowed: phase.data() == rate.data() (the rate is then overwritten).
double BuildPhaseFromRate(std::span<const double> rate, std::span<double> phase);

/// Variances of `statistic` at the averaging factors `m` from phase x, written
/// to `variance` (same size as m), for tau0 = 1: divide by tau0^2 when x is in
/// seconds of time (phase data), use as is when x came from BuildPhaseFromRate.
/// Every m must satisfy TermCount(statistic, x.size(), m) >= 1 (the tau grid
/// guarantees it); entries that do not get NaN. Sums over all overlapping
/// terms exactly as [1]; the OADEV and OHDEV sums walk the record once for all
/// m (blocks of 16384 points, so each block is read from cache for every m;
/// OADEV takes the factors four at a time, sharing the loads of x[i]).
/// Any order of m is accepted. `threads` > 1 splits the OADEV/OHDEV walk into
/// ranges of blocks; every block's sums are kept apart and added in block
/// order, so the result is the same for any number of threads.
void AllanVariances(AllanStatistic statistic, std::span<const double> x, std::span<const long long> m,
                    std::span<double> variance, int threads = 1);

class BlockedPhase;

/// The overlapping Allan variances (as AllanVariances with kOverlapping, tau0
/// = 1) of a phase not held whole (blocked_phase.h): the phase windows of each
/// block of terms are rebuilt from its checkpoints. Memory: a few windows of
/// 16384 points per thread. Every m must have at least one term.
void OverlappingAllanVariances(const BlockedPhase& phase, std::span<const long long> m, std::span<double> variance,
                               int threads = 1);

/// The modified Allan variance at one factor (as AllanVariances with
/// kModified, tau0 = 1) of a phase not held whole; NaN without a term. One
/// pass of four windows per block: for the noise identification's R(n) at few
/// averages, not for whole curves.
double ModifiedAllanVariance(const BlockedPhase& phase, long long m);

}  // namespace sn
