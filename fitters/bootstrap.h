// Parametric bootstrap of a fixed-spec Allan fit: simulate the fitted model at
// the record's length and sample rate (lib/simulator.h), compute the
// overlapping AV at the same averaging factors, refit the same spec from the
// fitted values, and summarise the spread of each parameter. It captures what
// the diagonal weighting ignores (the correlation of the AV estimates across
// taus) and the skewed, non-normal errors of T (docs/theory.md, "Likelihood refinement and achievable accuracy").
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "fitters/allan_fit.h"
#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

struct BootstrapOptions {
  int replicates = 100;    ///< B
  std::uint64_t seed = 1;  ///< replicate b uses simulator seed (seed, stream b)
  AllanFitOptions fit;     ///< options of each refit
  int threads = 1;         ///< worker threads over replicates; results do not depend on it
  [[nodiscard]] Status Validate() const;
};

/// Replicates of the log-parameters (layout order of `fit.spec`); replicates
/// whose refit failed, did not converge or ended at a bound are left out.
struct BootstrapReplicates {
  std::vector<std::vector<double>> log_params;
  int failed = 0;
};

/// Runs the bootstrap of `fit` (its model and spec) for a record of `samples`
/// samples at tau0_s, with the averaging factors `m`. Cost: B x (simulation +
/// the analysers' OADEV walk + one fit), ~0.6 s per replicate of 1e7 samples; memory
/// 8 n bytes x 2 per thread. Input error on a model the simulator
/// rejects; numerical error when no replicate succeeds.
Expected<BootstrapReplicates> RunBootstrap(const SpecFit& fit, long long samples, double tau0_s,
                                           std::span<const long long> m, const BootstrapOptions& options);

}  // namespace sn
