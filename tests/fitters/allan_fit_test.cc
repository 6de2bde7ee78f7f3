// Tests of the fixed-spec Allan fit (fitters/allan_fit.h).
#include "fitters/allan_fit.h"

#include <gtest/gtest.h>

#include <ceres/ceres.h>

#include <cmath>
#include <vector>

#include "fitters/model_edf.h"
#include "lib/simulator.h"
#include "tests/fitters/test_support.h"

namespace sn {
namespace {

std::vector<double> Simulate(const NoiseModel& model, long long n, double rate_hz, std::uint64_t seed) {
  SimulatorOptions options;
  options.sample_rate_hz = rate_hz;
  options.seed = seed;
  auto sim = ChannelSimulator::Create(model, options);
  std::vector<double> y(static_cast<std::size_t>(n));
  sim->Generate(y);
  return y;
}

// noise-models.md 8.1 model: N = sigma = 8.727e-5 (0.005 deg/s), fs = 100 Hz.
NoiseModel GmWhite(double t_c) {
  NoiseModel model;
  model.white = Parameter{8.727e-5};
  model.gauss_markov.push_back({Parameter{8.727e-5}, Parameter{t_c}, true});
  return model;
}

TEST(AllanFit, Explore) {
  const double rate = 100.0, t_c = 100.0;
  for (double ratio : {20.0, 100.0}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const long long n = static_cast<long long>(ratio * t_c * rate);
      const auto y = Simulate(GmWhite(t_c), n, rate, seed);
      const AllanCurve curve = sn::testing::MakeCurve(y, rate, sn::testing::OctaveFactors(n));
      auto data = PrepareAllanFitData(curve);
      ASSERT_TRUE(data.has_value());
      ModelSpec spec;
      spec.white = true;
      spec.gauss_markov_count = 1;
      auto fit = FitAllanSpec(*data, spec, DefaultStarts(*data, spec));
      ASSERT_TRUE(fit.has_value()) << fit.error().message;
      const auto& gm = fit->model.gauss_markov[0];
      printf("L/T %g seed %d N %.4f sigma %.3f T %.3f  se %.4f %.3f %.3f obj %.2f J %.1f it %d %s\n", ratio, (int)seed,
             fit->model.white->value / 8.727e-5 - 1, gm.sigma.value / 8.727e-5 - 1, gm.correlation_time_s.value / t_c - 1,
             fit->model.white->stderr_ / 8.727e-5, gm.sigma.stderr_ / 8.727e-5, gm.correlation_time_s.stderr_ / t_c,
             fit->objective, fit->effective_points, fit->iterations, fit->termination.c_str());
    }
  }
}

}  // namespace
}  // namespace sn
