// Test-only helpers for the kalman tests: an independent overlapping Allan
// deviation (the analyzers library sits above lib/kalman) and simulation
// through the core simulator.
#pragma once

#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/noise_model.h"
#include "lib/simulator.h"

namespace sn::testing {

/// Overlapping ADEV of rate samples at octave m = 1, 2, 4, ... <= n/4 (NIST SP
/// 1065 eq. (14), p. 21, from the phase x = tau0 cumsum(y - mean) held in long double).
inline AllanCurve OverlappingAdev(std::span<const double> y, double rate_hz, long long max_m = 0,
                                  std::vector<long long> m_list = {}) {
  const auto n = static_cast<long long>(y.size());
  const double tau0 = 1.0 / rate_hz;
  long double mean = 0.0L;
  for (double v : y) mean += v;
  mean /= static_cast<long double>(n);
  // Phase accumulated in long double, stored in double: with the mean removed
  // it grows like sqrt(n) sigma, so the second differences keep ~13 digits.
  std::vector<double> x(static_cast<std::size_t>(n) + 1, 0.0);
  long double acc = 0.0L;
  for (long long k = 0; k < n; ++k) {
    acc += y[static_cast<std::size_t>(k)] - mean;
    x[static_cast<std::size_t>(k) + 1] = static_cast<double>(acc);
  }
  AllanCurve c;
  c.sample_period_s = tau0;
  c.samples = n;
  if (max_m <= 0) max_m = n / 4;
  if (m_list.empty())
    for (long long m = 1; m <= max_m; m *= 2) m_list.push_back(m);
  for (long long m : m_list) {
    double sum = 0.0;
    const double* p = x.data();
    const auto mu = static_cast<std::size_t>(m);
    const auto last = static_cast<std::size_t>(n - 2 * m);
    for (std::size_t k = 0; k <= last; ++k) {
      const double d = p[k + 2 * mu] - 2.0 * p[k + mu] + p[k];
      sum += d * d;
    }
    const double terms = static_cast<double>(n + 1 - 2 * m);
    const double av = sum / (2.0 * terms * static_cast<double>(m) * static_cast<double>(m));
    c.m.push_back(m);
    c.tau_s.push_back(static_cast<double>(m) * tau0);
    c.deviation.push_back(std::sqrt(av));  // x in units*samples: the tau0 factors cancel
  }
  return c;
}

/// n samples of `model` at rate_hz with the simulator; truth = bias variation.
inline void Simulate(const NoiseModel& model, double rate_hz, std::uint64_t seed, std::size_t n, std::vector<double>& y,
                     std::vector<double>& truth) {
  SimulatorOptions so;
  so.sample_rate_hz = rate_hz;
  so.seed = seed;
  auto sim = ChannelSimulator::Create(model, so);
  y.assign(n, 0.0);
  truth.assign(n, 0.0);
  if (!sim) return;
  sim->Generate(y, truth);
}

inline NoiseModel WhiteGm(double n_density, double sigma, double t, double bias = 0.0) {
  NoiseModel m;
  m.white = Parameter{n_density};
  m.gauss_markov.push_back(GaussMarkovTerm{Parameter{sigma}, Parameter{t}});
  m.bias = Parameter{bias};
  return m;
}

}  // namespace sn::testing
