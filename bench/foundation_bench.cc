// Foundation kernels: simulating a Table 1 channel, reading a channel back.
// End-to-end command timings (simulate 1e6 s, info, import) are in scripts/bench.sh.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "lib/recording.h"
#include "lib/recording_writer.h"
#include "lib/simulator.h"

namespace sn {
namespace {

NoiseModel Table1X() {
  NoiseModel m;
  m.white = Parameter{0.01};
  m.gauss_markov.push_back({Parameter{0.1}, Parameter{1e4}, true});
  return m;
}

void BM_SimulateTable1Channel(benchmark::State& state) {
  SimulatorOptions o;
  auto sim = ChannelSimulator::Create(Table1X(), o);
  std::vector<double> out(1 << 18), truth(1 << 18);
  for (auto _ : state) {
    sim->Generate(out, truth);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<long long>(out.size()));
}
BENCHMARK(BM_SimulateTable1Channel)->Unit(benchmark::kMillisecond);

// Reads one axis of a (N, 3) float64 dataset of 2e7 rows (480 MB, page cache warm).
void BM_ReadChannel(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "sn_bench_read.h5").string();
  const long long rows = 20'000'000;
  if (!std::filesystem::exists(path)) {
    auto w = RecordingWriter::Create(path, true);
    auto id = w->AddSignal("/gyro", rows, {"x", "y", "z"}, "rad/s");
    std::vector<double> block(3 << 18, 1.0);
    for (long long r = 0; r < rows; r += 1 << 18)
      (void)w->WriteRows(
          *id, r,
          std::span<const double>(block.data(), static_cast<std::size_t>(std::min<long long>(1 << 18, rows - r)) * 3));
    (void)w->SetAttribute("/", "sample_rate_hz", 100.0);
    (void)w->Commit();
  }
  auto rec = InspectRecording(path);
  SampleBuffer buffer;
  for (auto _ : state) {
    auto scan = ReadChannel(*rec, rec->signals[0], static_cast<int>(state.range(0)), buffer);
    benchmark::DoNotOptimize(scan);
  }
  state.SetItemsProcessed(state.iterations() * rows);
  state.SetBytesProcessed(state.iterations() * rows * 8);
}
BENCHMARK(BM_ReadChannel)->Arg(0)->Arg(2)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace sn

BENCHMARK_MAIN();
