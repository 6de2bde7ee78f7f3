#include "fitters/bootstrap.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

#include "analyzers/allan_deviation.h"
#include "lib/parallel.h"
#include "lib/sample_buffer.h"
#include "lib/simulator.h"

namespace sn {

Status BootstrapOptions::Validate() const {
  if (replicates < 2)
    return UsageError("BootstrapOptions::replicates = " + std::to_string(replicates) + "; required >= 2");
  if (threads < 1) return UsageError("BootstrapOptions::threads = " + std::to_string(threads) + "; required >= 1");
  return fit.Validate();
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
      // The analysers' OADEV (SIMD kernels, reused phase buffer) at the fit's factors, deviation only.
      auto curve = ComputeAllanCurve(y, 1.0 / tau0_s, allan_options, nullptr, &phase);
      if (!curve) continue;
      auto data = PrepareAllanFitData(*curve);
      if (!data) continue;
      AllanFitOptions fo = options.fit;
      fo.compute_covariance = false;
      auto refit = FitAllanSpec(*data, fit.spec, {fit.model}, fo);
      if (!refit || !refit->converged || !refit->at_lower_bound.empty()) continue;
      results[static_cast<std::size_t>(b)] = refit->log_params;
    }
  };
  const int threads = std::clamp(options.threads, 1, B);
  // Each worker holds its own n-sample buffers: run them as ParallelFor items so
  // an allocation failure on any thread comes back here as an exception.
  ParallelFor(static_cast<std::size_t>(threads), threads, [&](std::size_t) { worker(); });

  BootstrapReplicates out;
  for (auto& r : results) {
    if (r)
      out.log_params.push_back(std::move(*r));
    else
      ++out.failed;
  }
  if (out.log_params.empty()) return NumericalError("bootstrap: none of " + std::to_string(B) + " refits succeeded");
  return out;
}

}  // namespace sn
