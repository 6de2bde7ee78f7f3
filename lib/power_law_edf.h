// Equivalent degrees of freedom of the overlapping Allan variance for the
// power-law noises, the simple closed forms of NIST SP 1065 (2008) section 5.3
// table (Howe, Allan & Barnes 1981), docs/theory.md, EDF and confidence intervals. N = n + 1 phase
// points for n rate samples, averaging factor m. One definition, shared by the
// analysers, the fitters' weights and the Kalman verdict.
#pragma once

namespace sn {

/// alpha = 2 (white PM, angle quantization): (N+1)(N-2m) / (2(N-m)).
inline double WhitePmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  return (N + 1.0) * (N - 2.0 * md) / (2.0 * (N - md));
}

/// alpha = 0 (white FM, ARW): [3(N-1)/(2m) - 2(N-2)/N] 4m^2/(4m^2+5).
inline double WhiteFmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  return (3.0 * (N - 1.0) / (2.0 * md) - 2.0 * (N - 2.0) / N) * 4.0 * md * md / (4.0 * md * md + 5.0);
}

/// alpha = -1 (flicker FM, bias instability): m = 1: 2(N-2)^2/(2.3N-4.9); m >= 2: 5N^2/(4m(N+3m)).
inline double FlickerFmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  if (m == 1) return 2.0 * (N - 2.0) * (N - 2.0) / (2.3 * N - 4.9);
  return 5.0 * N * N / (4.0 * md * (N + 3.0 * md));
}

/// alpha = -2 (random-walk FM, RRW): (N-2)/m ((N-1)^2 - 3m(N-1) + 4m^2) / (N-3)^2.
inline double RandomWalkFmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  return (N - 2.0) / md * ((N - 1.0) * (N - 1.0) - 3.0 * md * (N - 1.0) + 4.0 * md * md) / ((N - 3.0) * (N - 3.0));
}

}  // namespace sn
