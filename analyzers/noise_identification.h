// Power-law noise identification per averaging factor: which alpha in
// S_y(f) ~ f^alpha dominates at tau = m tau0 (2 white PM, 1 flicker PM, 0 white
// FM, -1 flicker FM, -2 random-walk FM, -3/-4 for the Hadamard family). The
// EDF of each curve point depends on it.
//
// Method (NIST SP 1065 sec. 5.6; Riley & Greenhall 2004): the lag-1
// autocorrelation of the m-sample data, differenced d times until
// delta = r1/(1+r1) < 0.25, alpha = -2(delta + d) (+2 for phase data); it needs
// at least kMinLag1Points points. Below that, Barnes' B1 ratio (standard
// variance / Allan variance of the m-averages against B1(N, mu)) picks mu, and
// the ratio R(n) = MVAR/AVAR separates white from flicker PM when mu = -2.
//
// References:
//  [1] W. J. Riley, C. A. Greenhall, "Power law noise identification using the
//      lag 1 autocorrelation", Proc. 18th EFTF (2004), eqs. (2)-(4).
//  [2] NIST SP 1065 (2008), sec. 5.6 (B1 ratio, R(n)), Table 10.
//  [3] D. A. Howe, R. L. Beard, C. A. Greenhall, F. Vernotte, W. J. Riley,
//      "Enhancements to GPS operations and clock evaluations using a total
//      Hadamard deviation", IEEE UFFC 52 (2005) (B1 theory, Table 3).
#pragma once

#include <functional>

#include <span>
#include <vector>

#include "analyzers/allan_statistic.h"
#include "lib/error.h"

namespace sn {

/// Fewest points of the m-sample series for the lag-1 method ([1]: "N >= 30").
inline constexpr long long kMinLag1Points = 30;
/// The lag-1 method reads at most this many consecutive points (the first
/// ones); its standard error ~1/sqrt(points) is then < 0.002, far below what
/// separates two noise types (|delta step| = 0.5).
inline constexpr long long kMaxLag1Points = 1LL << 18;

enum class NoiseIdMethod { kLag1Autocorrelation, kB1Ratio };

struct NoiseIdentification {
  int alpha = 0;                ///< integer noise exponent (clamped to the statistic's range)
  double alpha_estimate = 0.0;  ///< the unrounded value (lag-1 method only)
  int differences = 0;          ///< d of the lag-1 method
  NoiseIdMethod method = NoiseIdMethod::kLag1Autocorrelation;
};

/// Lag-1 autocorrelation r1 = sum (z_t - zbar)(z_{t+1} - zbar) / sum (z_t - zbar)^2
/// ([1] eq. (2)); 0 for a constant series.
[[nodiscard]] double Lag1Autocorrelation(std::span<const double> series);

/// Lag-1 identification on one series [1]. `series` is overwritten (detrended,
/// differenced). is_phase: the series is phase decimated by m (a quadratic
/// trend is removed first), else m-sample frequency averages (a linear trend is
/// removed). max_phase_differences: 2 for the Allan family, 3 for Hadamard.
/// Input error on fewer than kMinLag1Points points.
[[nodiscard]] Expected<NoiseIdentification> IdentifyNoiseLag1(std::span<double> series, bool is_phase,
                                                              int max_phase_differences);

/// Barnes' B1 theory for n_averages averages and bias exponent mu [2, 3]:
/// B1(N, mu) = N (1 - N^mu) / (2 (N - 1) (1 - 2^mu)), mu = 0: N ln N / (2 (N-1) ln 2).
[[nodiscard]] double B1Theory(double n_averages, int mu);

/// mu of the B1 ratio for alpha: 2, 1 -> -2; 0 -> -1; -1 -> 0; -2 -> 1; -3 -> 2; -4 -> 3.
[[nodiscard]] int B1Mu(int alpha);

/// Identification of the noise at factor m from phase x (N points; the
/// internal phase of a rate record, or phase data in seconds), as used for
/// every point of an Allan curve: the lag-1 method on the m-decimated phase
/// (phase_input) or on the m-sample rate averages (rate input) when there are at
/// least kMinLag1Points of them, else the B1 ratio with R(n). `scratch` is
/// reused between calls (at most kMaxLag1Points doubles).
[[nodiscard]] Expected<NoiseIdentification> IdentifyNoiseAtFactor(std::span<const double> x, long long m,
                                                                  bool phase_input, AllanStatistic statistic,
                                                                  std::vector<double>& scratch);

/// How many m-sample sums the identification at m uses on N phase points:
/// min((N-1)/m, kMaxLag1Points) for the lag-1 method, all (N-1)/m for B1.
[[nodiscard]] long long AveragesForIdentification(long long n_pts, long long m);

/// The same identification from those sums, x[(k+1)m] - x[km] for k <
/// AveragesForIdentification(n_pts, m), for a caller that holds no phase
/// buffer; `modified_ratio` gives R(n) = MVAR/OAVAR at m, asked for only when
/// the B1 ratio reads phase noise (white or flicker PM).
[[nodiscard]] Expected<NoiseIdentification> IdentifyNoiseFromSums(std::vector<double> sums, long long n_pts,
                                                                  long long m, AllanStatistic statistic,
                                                                  const std::function<double()>& modified_ratio,
                                                                  std::vector<double>& scratch);

}  // namespace sn
