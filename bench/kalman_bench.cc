// Kalman bias-filter benchmarks: one channel of 1e8
// samples through the 1-state GM filter (target < 1 s), the 2-state
// GM + constant filter, a generic 5-state filter (per-sample cost), and the
// consistency statistics.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "lib/kalman/bias_filter.h"
#include "lib/kalman/bias_model.h"
#include "lib/kalman/consistency.h"
#include "lib/simulator.h"

namespace sn {
namespace {

NoiseModel Table1X() {
  NoiseModel m;
  m.white = Parameter{0.01};
  m.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.1}, Parameter{1.0e4}});
  return m;
}

const std::vector<double>& Samples(std::size_t n) {
  static std::vector<double> y;
  if (y.size() != n) {
    y.assign(n, 0.0);
    SimulatorOptions so;
    so.sample_rate_hz = 100.0;
    so.seed = 7;
    auto sim = ChannelSimulator::Create(Table1X(), so);
    if (sim) sim->Generate(y);
  }
  return y;
}

void RunFilter(benchmark::State& state, const NoiseModel& nm, bool constant, bool outputs) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double>& y = Samples(n);
  KalmanModelOptions o;
  o.sample_rate_hz = 100.0;
  o.record_duration_s = static_cast<double>(n) / 100.0;  // the flicker GMs' range
  o.constant_bias_state = constant;
  auto km = BuildKalmanBiasModel(nm, o);
  if (!km) {
    state.SkipWithError(km.error().message.c_str());
    return;
  }
  std::vector<double> corrected(outputs ? n : 0), nu(outputs ? n : 0);
  for (auto _ : state) {
    auto f = BiasFilter::Create(*km);
    BiasFilterOutputs out;
    out.corrected = corrected;
    out.normalized_innovation = nu;
    auto ok = f->Process(y, out);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(f->last_bias_gain());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
}

// 1e8 samples, 1-state GM (the target), state only and with the two validation outputs.
void BM_OneStateGm(benchmark::State& s) { RunFilter(s, Table1X(), false, false); }
void BM_OneStateGmWithOutputs(benchmark::State& s) { RunFilter(s, Table1X(), false, true); }
void BM_TwoStateGmConstantWithOutputs(benchmark::State& s) { RunFilter(s, Table1X(), true, true); }
void BM_GenericFiveStateWithOutputs(benchmark::State& s) {
  NoiseModel m = Table1X();
  m.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.05}, Parameter{10.0}});
  m.random_walk = Parameter{1e-4};
  m.rate_ramp = Parameter{1e-6};
  RunFilter(s, m, true, true);
}

// White + bias instability (flicker as fitted GM states) + constant: the
// constant is profiled out (augmented filter) and the GM part runs at its
// steady-state gain. Measured on 1e8 samples: 1.94 s; the validation
// stage of `run` on such a channel went from 11.4 s (the full recursion
// throughout) to 6.0 s, with the same NIS to 12 digits.
void BM_FlickerConstantWithOutputs(benchmark::State& s) {
  NoiseModel m;
  m.white = Parameter{1.5e-4};
  m.bias_instability = Parameter{3e-5};
  RunFilter(s, m, true, true);
}

void BM_WhitenessDefaultLags(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const std::vector<double>& y = Samples(n);
  for (auto _ : state) {
    auto w = ComputeWhiteness(y);
    benchmark::DoNotOptimize(w);
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(n));
}

BENCHMARK(BM_OneStateGm)->Arg(100'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_OneStateGmWithOutputs)->Arg(100'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_TwoStateGmConstantWithOutputs)->Arg(100'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_GenericFiveStateWithOutputs)->Arg(10'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_FlickerConstantWithOutputs)->Arg(100'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_WhitenessDefaultLags)->Arg(100'000'000)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace sn

BENCHMARK_MAIN();
