#include "fitters/bootstrap.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <thread>

#include "analyzers/allan_deviation.h"
#include "lib/sample_buffer.h"
#include "lib/simulator.h"

namespace sn {

Status BootstrapOptions::Validate() const {
  if (replicates < 2)
    return UsageError("BootstrapOptions::replicates = " + std::to_string(replicates) + "; required >= 2");
  if (threads < 1) return UsageError("BootstrapOptions::threads = " + std::to_string(threads) + "; required >= 1");
  return fit.Validate();
}

std::vector<double> OverlappingAllanVariances(std::span<const double> y, std::span<const long long> m) {
  const std::size_t n = y.size();
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(n);
  // Pairwise-free but mean-removed double cumulative sum: its magnitude grows as
  // sqrt(n) sigma for stationary noise, far inside double precision for n <= 1e9.
  std::vector<double> c(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) c[i + 1] = c[i] + (y[i] - mean);
  std::vector<double> out;
  out.reserve(m.size());
  for (long long mm : m) {
    const long long terms = static_cast<long long>(n) - 2 * mm + 1;
    if (mm < 1 || terms < 1) {
      out.push_back(0.0);
      continue;
    }
    // Four independent accumulators: breaks the add dependency chain (and lets
    // the compiler use SIMD) without -ffast-math; the order is fixed, so the
    // result is reproducible.
    double acc0 = 0.0, acc1 = 0.0, acc2 = 0.0, acc3 = 0.0;
    const double* a = c.data();
    const double* b = c.data() + mm;
    const double* e = c.data() + 2 * mm;
    long long k = 0;
    for (; k + 4 <= terms; k += 4) {
      const double d0 = e[k] - 2.0 * b[k] + a[k];
      const double d1 = e[k + 1] - 2.0 * b[k + 1] + a[k + 1];
      const double d2 = e[k + 2] - 2.0 * b[k + 2] + a[k + 2];
      const double d3 = e[k + 3] - 2.0 * b[k + 3] + a[k + 3];
      acc0 += d0 * d0;
      acc1 += d1 * d1;
      acc2 += d2 * d2;
      acc3 += d3 * d3;
    }
    for (; k < terms; ++k) {
      const double d = e[k] - 2.0 * b[k] + a[k];
      acc0 += d * d;
    }
    const double acc = (acc0 + acc1) + (acc2 + acc3);
    out.push_back(acc / (2.0 * static_cast<double>(terms) * static_cast<double>(mm) * static_cast<double>(mm)));
  }
  return out;
}

Expected<BootstrapReplicates> RunBootstrap(const SpecFit& fit, long long samples, double tau0_s,
                                           std::span<const long long> m, const BootstrapOptions& options) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  // Validate the model once before starting workers.
  {
    SimulatorOptions probe;
    probe.sample_rate_hz = 1.0 / tau0_s;
    auto sim = ChannelSimulator::Create(fit.model, probe);
    if (!sim) return std::unexpected(sim.error().WithContext("bootstrap"));
  }
  const int B = options.replicates;
  std::vector<std::optional<std::vector<double>>> results(static_cast<std::size_t>(B));
  std::atomic<int> next{0};
  AllanOptions allan_options;
  allan_options.averaging_factors.assign(m.begin(), m.end());
  allan_options.compute_intervals = false;
  auto worker = [&] {
    std::vector<double> y(static_cast<std::size_t>(samples));
    SampleBuffer phase;
    for (int b = next++; b < B; b = next++) {
      SimulatorOptions sim_options;
      sim_options.sample_rate_hz = 1.0 / tau0_s;
      sim_options.seed = options.seed;
      sim_options.stream_index = static_cast<std::uint64_t>(b);
      sim_options.flicker_max_time_s = std::max(1e6, 10.0 * tau0_s * static_cast<double>(samples));
      auto sim = ChannelSimulator::Create(fit.model, sim_options);
      if (!sim) continue;
      sim->Generate(y);
      // The analysers' OADEV (SIMD kernels, reused phase buffer) at the fit's
      // factors, deviation only: ~5x faster than the plain loop below, which
      // stays as the fallback should the grid clip a factor.
      AllanCurve curve;
      auto fast = ComputeAllanCurve(y, 1.0 / tau0_s, allan_options, nullptr, &phase);
      if (fast && fast->m.size() == m.size()) {
        curve = std::move(*fast);
      } else {
        const std::vector<double> av = OverlappingAllanVariances(y, m);
        curve.sample_period_s = tau0_s;
        curve.samples = samples;
        for (std::size_t j = 0; j < m.size(); ++j) {
          curve.m.push_back(m[j]);
          curve.tau_s.push_back(static_cast<double>(m[j]) * tau0_s);
          curve.deviation.push_back(std::sqrt(av[j]));
        }
      }
      auto data = PrepareAllanFitData(curve);
      if (!data) continue;
      AllanFitOptions fo = options.fit;
      fo.compute_covariance = false;
      auto refit = FitAllanSpec(*data, fit.spec, {fit.model}, fo);
      if (!refit || !refit->converged || !refit->at_lower_bound.empty()) continue;
      results[static_cast<std::size_t>(b)] = refit->log_params;
    }
  };
  const int threads = std::clamp(options.threads, 1, B);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();

  BootstrapReplicates out;
  for (auto& r : results) {
    if (r) out.log_params.push_back(std::move(*r));
    else ++out.failed;
  }
  if (out.log_params.empty())
    return NumericalError("bootstrap: none of " + std::to_string(B) + " refits succeeded");
  return out;
}

}  // namespace sn
