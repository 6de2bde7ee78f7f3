#include "fitters/bootstrap.h"

#include <cmath>

#include "lib/simulator.h"

namespace sn {

Status BootstrapOptions::Validate() const {
  if (replicates < 2)
    return UsageError("BootstrapOptions::replicates = " + std::to_string(replicates) + "; required >= 2");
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
    double acc = 0.0;
    const double* p = c.data();
    for (long long k = 0; k < terms; ++k) {
      const double d = p[k + 2 * mm] - 2.0 * p[k + mm] + p[k];
      acc += d * d;
    }
    out.push_back(acc / (2.0 * static_cast<double>(terms) * static_cast<double>(mm) * static_cast<double>(mm)));
  }
  return out;
}

Expected<BootstrapReplicates> RunBootstrap(const SpecFit& fit, long long samples, double tau0_s,
                                           std::span<const long long> m, const BootstrapOptions& options) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  BootstrapReplicates out;
  std::vector<double> y(static_cast<std::size_t>(samples));
  for (int b = 0; b < options.replicates; ++b) {
    SimulatorOptions sim_options;
    sim_options.sample_rate_hz = 1.0 / tau0_s;
    sim_options.seed = options.seed;
    sim_options.stream_index = static_cast<std::uint64_t>(b);
    sim_options.flicker_max_time_s = std::max(1e6, 10.0 * tau0_s * static_cast<double>(samples));
    auto sim = ChannelSimulator::Create(fit.model, sim_options);
    if (!sim) return std::unexpected(sim.error().WithContext("bootstrap"));
    sim->Generate(y);
    const std::vector<double> av = OverlappingAllanVariances(y, m);
    AllanCurve curve;
    curve.sample_period_s = tau0_s;
    curve.samples = samples;
    for (std::size_t j = 0; j < m.size(); ++j) {
      curve.m.push_back(m[j]);
      curve.tau_s.push_back(static_cast<double>(m[j]) * tau0_s);
      curve.deviation.push_back(std::sqrt(av[j]));
    }
    auto data = PrepareAllanFitData(curve);
    if (!data) {
      ++out.failed;
      continue;
    }
    AllanFitOptions fo = options.fit;
    fo.compute_covariance = false;
    auto refit = FitAllanSpec(*data, fit.spec, {fit.model}, fo);
    if (!refit || !refit->converged || !refit->at_lower_bound.empty()) {
      ++out.failed;
      continue;
    }
    out.log_params.push_back(refit->log_params);
  }
  if (out.log_params.empty())
    return NumericalError("bootstrap: none of " + std::to_string(options.replicates) + " refits succeeded");
  return out;
}

}  // namespace sn
