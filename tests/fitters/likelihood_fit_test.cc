// Tests of the exact-likelihood refinement (fitters/likelihood_fit.h).
#include "fitters/likelihood_fit.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "fitters/allan_fit.h"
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

constexpr double kN = 8.727e-5, kSigma = 8.727e-5;  // noise-models.md 8.1

NoiseModel GmWhite(double t_c) {
  NoiseModel model;
  model.white = Parameter{kN};
  model.gauss_markov.push_back({Parameter{kSigma}, Parameter{t_c}, true});
  return model;
}

TEST(LikelihoodFit, Explore) {
  const double rate = 100.0, t_c = 100.0;
  const long long n = static_cast<long long>(20 * t_c * rate);
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const auto y = Simulate(GmWhite(t_c), n, rate, seed);
    const AllanCurve curve = sn::testing::MakeCurve(y, rate, sn::testing::OctaveFactors(n));
    auto data = PrepareAllanFitData(curve);
    ModelSpec spec{.white = true, .gauss_markov_count = 1};
    auto wls = FitAllanSpec(*data, spec, DefaultStarts(*data, spec));
    ASSERT_TRUE(wls.has_value());
    const auto t0 = std::chrono::steady_clock::now();
    auto ml = RefineByLikelihood(y, rate, wls->model);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_TRUE(ml.has_value()) << ml.error().message;
    printf("seed %d  wls: sigma %+.3f T %+.3f | ml: N %+.4f sigma %+.3f T %+.3f (se %.3f %.3f) usable %d it %d %.2fs %s\n", (int)seed,
           wls->model.gauss_markov[0].sigma.value / kSigma - 1, wls->model.gauss_markov[0].correlation_time_s.value / t_c - 1,
           ml->model.white->value / kN - 1, ml->model.gauss_markov[0].sigma.value / kSigma - 1,
           ml->model.gauss_markov[0].correlation_time_s.value / t_c - 1, ml->model.gauss_markov[0].sigma.stderr_ / kSigma,
           ml->model.gauss_markov[0].correlation_time_s.stderr_ / t_c, ml->usable, ml->iterations, dt, ml->termination.c_str());
  }
}

}  // namespace
}  // namespace sn
