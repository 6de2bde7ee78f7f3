// Allan-family speed on 10^8 white rate samples (one channel of a long
// recording): OADEV with octave and 10-per-decade taus, with noise ID, EDF and
// intervals, the phase workspace reused (warm) or mapped per call (cold, first
// touch with huge pages). Each benchmark runs once per repetition; read the
// median of the 5 repetitions.
//   build-x/bench/sn_allan_bench --benchmark_filter=Oadev
// Reference points: allantools 2024.06 oadev octave 18.7 s, a plain
// SIMD C++ loop 1.2 s with a warm buffer.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <numbers>

#include "analyzers/allan_deviation.h"
#include "analyzers/allan_kernels.h"
#include "lib/sample_buffer.h"

namespace sn {
namespace {

constexpr std::size_t kSamples = 100'000'000;

// 10^8 white samples (unit variance on a bias of 3), generated once.
const SampleBuffer& WhiteSamples() {
  static SampleBuffer buffer = [] {
    SampleBuffer b(kSamples);
    std::uint64_t s = 20261214;
    auto uniform = [&s] {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      return (static_cast<double>(s >> 11) + 0.5) * (1.0 / 9007199254740992.0);
    };
    for (std::size_t i = 0; i + 1 < kSamples; i += 2) {  // Box-Muller
      const double r = std::sqrt(-2.0 * std::log(uniform()));
      const double a = 2.0 * std::numbers::pi * uniform();
      b[i] = 3.0 + r * std::cos(a);
      b[i + 1] = 3.0 + r * std::sin(a);
    }
    return b;
  }();
  return buffer;
}

SampleBuffer& Workspace() {
  static SampleBuffer workspace;
  return workspace;
}

void RunCurve(benchmark::State& state, TauGridKind grid, bool intervals, bool warm,
              AllanStatistic statistic = AllanStatistic::kOverlapping) {
  const SampleBuffer& y = WhiteSamples();
  AllanOptions options;
  options.statistic = statistic;
  options.grid = grid;
  options.taus_per_decade = 10;
  options.compute_intervals = intervals;
  if (warm) Workspace().Resize(kSamples + 1);
  std::size_t taus = 0;
  for (auto _ : state) {
    SampleBuffer cold;
    auto curve = ComputeAllanCurve(y.span(), 100.0, options, nullptr, warm ? &Workspace() : &cold);
    if (!curve) state.SkipWithError(curve.error().message.c_str());
    taus = curve ? curve->size() : 0;
    benchmark::DoNotOptimize(curve);
  }
  state.counters["taus"] = static_cast<double>(taus);
  state.counters["samples"] = static_cast<double>(kSamples);
}

void BM_OadevOctaveWithIntervals(benchmark::State& s) { RunCurve(s, TauGridKind::kOctave, true, true); }
void BM_OadevOctaveWithIntervalsColdWorkspace(benchmark::State& s) { RunCurve(s, TauGridKind::kOctave, true, false); }
void BM_OadevOctaveDeviationOnly(benchmark::State& s) { RunCurve(s, TauGridKind::kOctave, false, true); }
void BM_OadevTenPerDecadeWithIntervals(benchmark::State& s) { RunCurve(s, TauGridKind::kPerDecade, true, true); }

// The other members, octave taus with intervals (3 repetitions: they are slower).
void BM_AdevOctave(benchmark::State& s) {
  RunCurve(s, TauGridKind::kOctave, true, true, AllanStatistic::kNonOverlapping);
}
void BM_MdevOctave(benchmark::State& s) { RunCurve(s, TauGridKind::kOctave, true, true, AllanStatistic::kModified); }
void BM_OhdevOctave(benchmark::State& s) {
  RunCurve(s, TauGridKind::kOctave, true, true, AllanStatistic::kOverlappingHadamard);
}
void BM_TotdevOctave(benchmark::State& s) { RunCurve(s, TauGridKind::kOctave, true, true, AllanStatistic::kTotal); }

void BM_PhaseIntegration(benchmark::State& state) {
  const SampleBuffer& y = WhiteSamples();
  Workspace().Resize(kSamples + 1);
  for (auto _ : state) benchmark::DoNotOptimize(BuildPhaseFromRate(y.span(), Workspace().span()));
}

#define SN_ALLAN_BENCH(fn) \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)
SN_ALLAN_BENCH(BM_PhaseIntegration);
SN_ALLAN_BENCH(BM_OadevOctaveDeviationOnly);
SN_ALLAN_BENCH(BM_OadevOctaveWithIntervals);
SN_ALLAN_BENCH(BM_OadevOctaveWithIntervalsColdWorkspace);
SN_ALLAN_BENCH(BM_OadevTenPerDecadeWithIntervals);
#define SN_ALLAN_BENCH3(fn) \
  BENCHMARK(fn)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true)
SN_ALLAN_BENCH3(BM_AdevOctave);
SN_ALLAN_BENCH3(BM_MdevOctave);
SN_ALLAN_BENCH3(BM_OhdevOctave);
SN_ALLAN_BENCH3(BM_TotdevOctave);

}  // namespace
}  // namespace sn

BENCHMARK_MAIN();
