// Spectral analysers at recording scale: Welch PSD with 2^16-sample segments
// and the spectral-line search (2^20-sample segments) on 10^8 white samples.
//
// Reference figures on this 2-core machine: scipy.signal.welch
// (nperseg 2^16) 7.1 s and 3.9 GiB; FFTW Welch with 2 threads 0.35 s.
// Run: sn_spectral_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// (each benchmark runs one iteration per repetition; read the median).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <vector>

#include "analyzers/spectral_lines.h"
#include "analyzers/welch_psd.h"
#include "lib/random.h"

namespace {

constexpr long long kSamples = 100'000'000;

const std::vector<double>& Record() {
  static const std::vector<double> record = [] {
    std::vector<double> x(static_cast<std::size_t>(kSamples));
    sn::NormalStream normal(/*seed=*/2026, /*stream=*/0);
    normal.Fill(x);
    return x;
  }();
  return record;
}

double MaxRssMiB() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

void BM_WelchPsd(benchmark::State& state) {
  const auto& x = Record();
  sn::WelchOptions options;
  options.segment_samples = 1 << 16;
  options.threads = static_cast<int>(state.range(0));
  options.fft_rigor = state.range(1) != 0 ? sn::FftRigor::kMeasure : sn::FftRigor::kEstimate;
  // Plan outside the timing (a kMeasure plan is made once per process).
  if (!sn::RealFftPlan::Get(options.segment_samples, options.fft_rigor)) {
    state.SkipWithError("plan failed");
    return;
  }
  const double rss_before = MaxRssMiB();
  long long segments = 0;
  for (auto _ : state) {
    auto psd = sn::ComputeWelchPsd(x, 100.0, options);
    if (!psd) {
      state.SkipWithError(psd.error().message.c_str());
      return;
    }
    segments = psd->segments_averaged;
    benchmark::DoNotOptimize(psd->density.data());
  }
  state.counters["segments"] = static_cast<double>(segments);
  state.counters["extra_peak_rss_MiB"] = MaxRssMiB() - rss_before;
  state.counters["samples_per_s"] =
      benchmark::Counter(static_cast<double>(kSamples), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_WelchPsd)
    ->ArgNames({"threads", "measure"})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

void BM_SpectralLines(benchmark::State& state) {
  const auto& record = Record();
  sn::LineSearchOptions options;
  options.threads = static_cast<int>(state.range(0));
  std::size_t lines = 0;
  for (auto _ : state) {
    auto found = sn::FindSpectralLines(record, 100.0, options);
    if (!found) {
      state.SkipWithError(found.error().message.c_str());
      return;
    }
    lines = found->size();
    benchmark::DoNotOptimize(found->data());
  }
  state.counters["lines_on_white_noise"] = static_cast<double>(lines);
}
// The CLI's cheap path: lines searched in the 2^16 Welch estimate it already has.
void BM_WelchPsdThenLinesInPsd(benchmark::State& state) {
  const auto& record = Record();
  sn::WelchOptions options;
  options.segment_samples = 1 << 16;
  options.threads = static_cast<int>(state.range(0));
  std::size_t lines = 0;
  for (auto _ : state) {
    auto psd = sn::ComputeWelchPsd(record, 100.0, options);
    if (!psd) {
      state.SkipWithError(psd.error().message.c_str());
      return;
    }
    auto found = sn::FindSpectralLinesInPsd(*psd, options.overlap);
    if (!found) {
      state.SkipWithError(found.error().message.c_str());
      return;
    }
    lines = found->size();
  }
  state.counters["lines_on_white_noise"] = static_cast<double>(lines);
}
BENCHMARK(BM_WelchPsdThenLinesInPsd)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(BM_SpectralLines)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(2)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
