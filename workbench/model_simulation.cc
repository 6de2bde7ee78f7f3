#include "workbench/model_simulation.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lib/parallel.h"
#include "lib/recording_writer.h"
#include "workbench/model_file_json.h"
#include "workbench/result/model_json.h"
#include "workbench/tool_version.h"

namespace sn {
namespace {

std::vector<SimulatedSignal> GroupBySignal(const ModelFile& file) {
  std::vector<SimulatedSignal> groups;
  for (std::size_t i = 0; i < file.channels.size(); ++i) {
    const ChannelModel& c = file.channels[i];
    const std::string signal = c.name.substr(0, c.name.find('/'));
    const std::string axis = c.name.substr(c.name.find('/') + 1);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const SimulatedSignal& g) { return g.name == signal; });
    if (it == groups.end()) {
      groups.push_back({signal, c.units, {}, {}});
      it = groups.end() - 1;
    }
    it->axes.push_back(axis);
    it->channels.push_back(i);
  }
  return groups;
}

}  // namespace

Expected<ModelSimulation> ModelSimulation::Create(ModelFile model, double duration_s, std::optional<double> rate_hz,
                                                  std::uint64_t seed, const std::string& source) {
  const double rate = rate_hz.value_or(model.sample_rate_hz.value_or(100.0));
  // The reader's physical range (docs/formats.md, Recordings): a file outside it could not be read back.
  if (!std::isfinite(rate) || rate < 1e-6 || rate > 1e9) {
    const std::string what = fmt::format("sample rate {:g} Hz; required between 1e-06 and 1e+09 Hz", rate);
    if (rate_hz) return UsageError("--rate: " + what);
    return InputError(source + ": " + what);
  }
  if (!std::isfinite(duration_s) || duration_s <= 0.0) return UsageError("--duration must be > 0 s");
  const double samples_real = std::round(duration_s * rate);
  if (samples_real < 2.0) return UsageError("--duration x --rate gives fewer than 2 samples");
  if (samples_real > 1e12) return UsageError("--duration x --rate gives more than 1e12 samples");
  if (model.channels.empty()) return InputError(source + ": the model has no channels");
  model.sample_rate_hz = rate;
  for (const ChannelModel& c : model.channels)
    for (const GaussMarkovTerm& term : c.model.gauss_markov)
      if (term.correlation_time_s.value <= 0.0)
        return InputError(source + ": channels." + c.name + ": gauss_markov tau_c_s must be > 0");
  ModelSimulation out;
  out.samples_ = static_cast<long long>(samples_real);
  out.seed_ = seed;
  out.signals_ = GroupBySignal(model);
  for (std::size_t i = 0; i < model.channels.size(); ++i) {
    SimulatorOptions so;
    so.sample_rate_hz = rate;
    so.seed = seed;
    so.stream_index = i;
    // A flat 1/f floor over the whole record (lib/simulator.h).
    so.flicker_max_time_s = std::max(10.0 * duration_s, 10.0 / rate);
    auto sim = ChannelSimulator::Create(model.channels[i].model, so);
    if (!sim) return std::unexpected(sim.error().WithContext(model.channels[i].name));
    out.simulators_.push_back(std::move(*sim));
  }
  out.model_ = std::move(model);
  return out;
}

void ModelSimulation::Generate(std::span<const std::span<double>> data, std::span<const std::span<double>> truth,
                               int jobs) {
  ParallelFor(simulators_.size(), std::max(1, jobs),
              [&](std::size_t c) { simulators_[c].Generate(data[c], truth.empty() ? std::span<double>() : truth[c]); });
}

Status WriteSimulatedRecording(ModelSimulation& simulation, const std::string& path, bool overwrite,
                               const std::string& input, bool no_truth, int jobs,
                               const std::function<void(long long, long long)>& progress) {
  auto writer = input.empty() ? RecordingWriter::Create(path, overwrite)
                              : RecordingWriter::Create(path, overwrite, {std::filesystem::path(input)});
  if (!writer) return std::unexpected(writer.error());
  const std::vector<SimulatedSignal>& groups = simulation.signals();
  const long long samples = simulation.samples();
  std::vector<int> data_ids, truth_ids;
  for (const SimulatedSignal& g : groups) {
    auto id = writer->AddSignal("/" + g.name, samples, g.axes, g.units);
    if (!id) return std::unexpected(id.error());
    data_ids.push_back(*id);
    if (no_truth) continue;
    auto tid = writer->AddSignal("/truth/" + g.name + "_bias", samples, g.axes, g.units);
    if (!tid) return std::unexpected(tid.error());
    truth_ids.push_back(*tid);
  }
  if (auto ok = writer->SetAttribute("/", "sample_rate_hz", simulation.sample_rate_hz()); !ok) return ok;
  if (auto ok = writer->SetAttribute("/", "generator", std::string("sensornoise ") + ToolVersion() + " simulate"); !ok)
    return ok;
  if (auto ok = writer->SetAttribute("/", "seed", static_cast<double>(simulation.seed())); !ok) return ok;
  if (!no_truth)
    if (auto ok = writer->SetAttribute("/truth", "model", ModelFileToJson(simulation.model()).dump()); !ok) return ok;

  constexpr long long kChunk = 1 << 18;
  const std::size_t n_channels = simulation.model().channels.size();
  std::vector<std::vector<double>> data(n_channels, std::vector<double>(kChunk));
  std::vector<std::vector<double>> truth(n_channels, std::vector<double>(kChunk));
  std::vector<std::span<double>> data_spans(n_channels), truth_spans;
  if (!no_truth) truth_spans.resize(n_channels);
  std::vector<double> rows;
  for (long long start = 0; start < samples; start += kChunk) {
    const auto count = static_cast<std::size_t>(std::min(kChunk, samples - start));
    for (std::size_t c = 0; c < n_channels; ++c) {
      data_spans[c] = std::span<double>(data[c].data(), count);
      if (!no_truth) truth_spans[c] = std::span<double>(truth[c].data(), count);
    }
    simulation.Generate(data_spans, truth_spans, jobs);
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::size_t k = groups[g].channels.size();
      rows.resize(count * k);
      for (int pass = 0; pass < (no_truth ? 1 : 2); ++pass) {
        const auto& source = pass == 0 ? data : truth;
        for (std::size_t a = 0; a < k; ++a) {
          const double* src = source[groups[g].channels[a]].data();
          for (std::size_t i = 0; i < count; ++i) rows[i * k + a] = src[i];
        }
        if (auto ok = writer->WriteRows(pass == 0 ? data_ids[g] : truth_ids[g], start, rows); !ok) return ok;
      }
    }
    if (progress) progress(start + static_cast<long long>(count), samples);
  }
  return writer->Commit();
}

}  // namespace sn
