// Monte Carlo coverage of the Allan deviation confidence intervals: with the
// project's own noise identification, Greenhall EDF and chi-square bounds at
// 68.3 %, the true ADEV must lie inside [low, high] in 68 +/- 5 % of 400
// simulated records (binomial standard error of the fraction: 2.3 %, so the
// band is 2.1 standard errors) for white and for random-walk rate noise.
// Records: 4096 samples at 1 Hz from the foundation simulator (fixed seeds),
// taus m = 1, 16, 256 (the last has 16 averages: the B1 regime of the ID).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "lib/noise_model.h"
#include "lib/noise_theory.h"
#include "lib/sample_buffer.h"
#include "lib/simulator.h"

namespace sn {
namespace {

constexpr int kRecords = 400;
constexpr std::size_t kSamples = 4096;

struct Coverage {
  std::vector<long long> m;
  std::vector<int> inside;
};

Coverage Simulate(const NoiseModel& model, std::uint64_t seed) {
  SimulatorOptions sim_options;
  sim_options.sample_rate_hz = 1.0;
  sim_options.seed = seed;
  auto sim = ChannelSimulator::Create(model, sim_options);
  EXPECT_TRUE(sim.has_value());
  AllanOptions options;
  options.averaging_factors = {1, 16, 256};
  Coverage cov{options.averaging_factors, std::vector<int>(3, 0)};
  std::vector<double> y(kSamples);
  SampleBuffer workspace;
  for (int r = 0; r < kRecords; ++r) {
    sim->Generate(y);  // consecutive stretches of one stream: independent for white and
                       // for the increments of the random walk (the AV ignores its level)
    auto curve = ComputeAllanCurve(y, 1.0, options, nullptr, &workspace);
    EXPECT_TRUE(curve.has_value());
    if (!curve) return cov;
    for (std::size_t k = 0; k < 3; ++k) {
      const double truth = std::sqrt(theory::ModelAllanVariance(model, curve->m[k], 1.0));
      if (curve->deviation_low[k] <= truth && truth <= curve->deviation_high[k]) ++cov.inside[k];
    }
  }
  return cov;
}

void Expect68(const Coverage& cov, const char* name) {
  for (std::size_t k = 0; k < cov.m.size(); ++k) {
    const double fraction = static_cast<double>(cov.inside[k]) / kRecords;
    std::printf("[ coverage ] %s m = %lld: %.1f %%\n", name, cov.m[k], 100.0 * fraction);
    EXPECT_NEAR(fraction, 0.683, 0.05) << name << " m = " << cov.m[k];
  }
}

TEST(AllanConfidenceInterval, CoversTheTrueAdevForWhiteRateNoise) {
  NoiseModel model;
  model.white = Parameter{1.0};
  Expect68(Simulate(model, 1001), "white");
}

TEST(AllanConfidenceInterval, CoversTheTrueAdevForRandomWalkRateNoise) {
  NoiseModel model;
  model.random_walk = Parameter{1.0};
  Expect68(Simulate(model, 1002), "random walk");
}

}  // namespace
}  // namespace sn
