// Test-only helpers for the fitter and theory tests: a plain overlapping Allan
// variance (NIST SP 1065 eq. (14), p. 21) computed from the cumulative sum, a
// chi-square EDF bound and an octave grid. Independent of analyzers/ on purpose:
// the tests check the theory and the fitters against a reference computed here.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "lib/allan_curve.h"
#include "lib/noise_model.h"
#include "lib/simulator.h"

namespace sn::testing {

/// Overlapping AV of rate samples y at averaging factor m:
/// AV = 1/(2 (n - 2m + 1)) sum_k (ybar_{k+m} - ybar_k)^2 with ybar the m-sample means.
inline double OverlappingAllanVariance(std::span<const double> y, long long m, const std::vector<long double>& cumsum) {
  const long long n = static_cast<long long>(y.size());
  const long long terms = n - 2 * m + 1;
  long double acc = 0.0L;
  for (long long k = 0; k < terms; ++k) {
    const long double d = (cumsum[k + 2 * m] - 2.0L * cumsum[k + m] + cumsum[k]) / m;
    acc += d * d;
  }
  return static_cast<double>(acc / (2.0L * terms));
}

inline std::vector<long double> CumulativeSum(std::span<const double> y) {
  std::vector<long double> c(y.size() + 1, 0.0L);
  long double mean = 0.0L;
  for (double v : y) mean += v;
  mean /= static_cast<long double>(y.size());
  for (std::size_t i = 0; i < y.size(); ++i) c[i + 1] = c[i] + (y[i] - mean);
  return c;
}

/// Octave grid m = 1, 2, 4, ... up to n/4 (or `max_fraction` of n).
inline std::vector<long long> OctaveFactors(long long n, double max_fraction = 0.25) {
  std::vector<long long> m;
  for (long long v = 1; v <= static_cast<long long>(max_fraction * n); v *= 2) m.push_back(v);
  return m;
}

/// Simple white-FM EDF (NIST SP 1065 Table 5, p. 38), N = n + 1 phase points.
inline double WhiteFmEdf(long long n, long long m) {
  const double big_n = static_cast<double>(n + 1);
  const double md = static_cast<double>(m);
  return (3.0 * (big_n - 1.0) / (2.0 * md) - 2.0 * (big_n - 2.0) / big_n) * 4.0 * md * md / (4.0 * md * md + 5.0);
}

/// An AllanCurve (oadev) of rate samples, with the white-FM EDF as a placeholder
/// (the fitters recompute the EDF from the model; they do not use this field).
inline AllanCurve MakeCurve(std::span<const double> y, double rate_hz, const std::vector<long long>& factors) {
  AllanCurve curve;
  curve.sample_period_s = 1.0 / rate_hz;
  curve.samples = static_cast<long long>(y.size());
  const std::vector<long double> c = CumulativeSum(y);
  for (long long m : factors) {
    const double av = OverlappingAllanVariance(y, m, c);
    curve.m.push_back(m);
    curve.tau_s.push_back(static_cast<double>(m) / rate_hz);
    curve.deviation.push_back(std::sqrt(av));
    curve.edf.push_back(WhiteFmEdf(curve.samples, m));
    curve.term_count.push_back(curve.samples - 2 * m + 1);
  }
  return curve;
}

/// n rate samples of `model` at rate_hz from the simulator (lib/simulator.h);
/// empty when the simulator refuses the model.
inline std::vector<double> Simulate(const NoiseModel& model, long long n, double rate_hz, std::uint64_t seed) {
  SimulatorOptions options;
  options.sample_rate_hz = rate_hz;
  options.seed = seed;
  auto sim = ChannelSimulator::Create(model, options);
  if (!sim) return {};
  std::vector<double> y(static_cast<std::size_t>(n));
  sim->Generate(y);
  return y;
}

}  // namespace sn::testing
