// Tests of FitNoiseModel (fitters/noise_fit.h): model selection, flags, figures.
#include "fitters/noise_fit.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <cmath>
#include <vector>

#include "lib/simulator.h"
#include "tests/fitters/test_support.h"

namespace sn {
namespace {

std::vector<double> Simulate(const NoiseModel& model, long long n, double rate_hz, std::uint64_t seed) {
  SimulatorOptions options;
  options.sample_rate_hz = rate_hz;
  options.seed = seed;
  options.flicker_max_time_s = 10.0 * n / rate_hz;
  auto sim = ChannelSimulator::Create(model, options);
  std::vector<double> y(static_cast<std::size_t>(n));
  sim->Generate(y);
  return y;
}

void Print(const FitResult& r) {
  printf("winner %s usable %d %s\n  %s\n", r.spec.ToString().c_str(), r.usable, r.termination.c_str(), r.selection_reason.c_str());
  for (const auto& c : r.candidates) printf("   %-45s k=%d obj=%10.2f crit=%10.2f %s\n", c.spec.c_str(), c.parameters, c.objective, c.criterion, c.note.c_str());
  const NoiseModel& m = r.model;
  if (m.quantization) printf("  Q %g +- %g\n", m.quantization->value, m.quantization->stderr_);
  if (m.white) printf("  N %g +- %g\n", m.white->value, m.white->stderr_);
  if (m.bias_instability) printf("  B %g +- %g\n", m.bias_instability->value, m.bias_instability->stderr_);
  for (auto& g : m.gauss_markov) printf("  GM sigma %g +- %g  T %g +- %g id %d\n", g.sigma.value, g.sigma.stderr_, g.correlation_time_s.value, g.correlation_time_s.stderr_, g.identifiable);
  if (m.random_walk) printf("  K %g +- %g\n", m.random_walk->value, m.random_walk->stderr_);
  if (m.rate_ramp) printf("  R %g +- %g\n", m.rate_ramp->value, m.rate_ramp->stderr_);
  printf("  msg: %s\n", r.message.c_str());
}

TEST(NoiseFit, Explore) {
  const double rate = 100.0;
  struct Case { const char* name; NoiseModel model; long long n; };
  std::vector<Case> cases;
  {
    NoiseModel m; m.white = Parameter{1e-3}; m.random_walk = Parameter{2e-5}; m.gauss_markov.push_back({Parameter{5e-4}, Parameter{10.0}, true});
    cases.push_back({"white+gm+random_walk", m, 2500000});
  }
  {
    NoiseModel m; m.white = Parameter{1e-3}; m.gauss_markov.push_back({Parameter{2e-3}, Parameter{1.0}, true}); m.gauss_markov.push_back({Parameter{1e-3}, Parameter{100.0}, true});
    cases.push_back({"white+gm+gm", m, 3000000});
  }
  {
    NoiseModel m; m.quantization = Parameter{1.8e-4}; m.white = Parameter{1e-3}; m.bias_instability = Parameter{1.5e-4};
    cases.push_back({"quantization+white+bias_instability", m, 1000000});
  }
  for (int pen = 0; pen < 1; ++pen)
  for (auto& c : cases) {
    if (getenv("CASE") && std::string(getenv("CASE")) != c.name) continue;
    int ok = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      const auto y = Simulate(c.model, c.n, rate, seed);
      const AllanCurve curve = sn::testing::MakeCurve(y, rate, sn::testing::OctaveFactors(c.n));
      FitOptions o;
      (void)pen;
      const auto t0 = std::chrono::steady_clock::now();
      auto r = FitNoiseModel(curve, nullptr, o);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      ASSERT_TRUE(r.has_value()) << r.error().message;
      ok += r->spec.ToString() == c.name;
      if (r->spec.ToString() != c.name) { printf("=== pen %d %s seed %d (%.3f s)\n", pen, c.name, (int)seed, dt); Print(*r); }
    }
    printf("pen %d case %s: %d / 10\n", pen, c.name, ok);
  }
}

}  // namespace
}  // namespace sn
