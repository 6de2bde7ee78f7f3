// sensornoise simulate (--preset NAME | --model MODEL.yaml) --duration S [--rate HZ] [--seed N] -o REC.h5
//
// Generates in chunks (memory bounded whatever the duration), channels of a
// chunk in parallel, each channel from its own seeded stream, so the output is
// bit-for-bit reproducible for a seed and independent of --jobs.
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "cli/command.h"
#include "cli/flag_checks.h"
#include "cli/model_json.h"
#include "cli/presets.h"
#include "cli/progress.h"
#include "lib/atomic_file.h"
#include "lib/parallel.h"
#include "lib/recording_writer.h"
#include "lib/simulator.h"

namespace sn::cli {
namespace {

struct SimulateOptions {
  std::string preset;
  std::string model_path;
  double duration_s = 0.0;
  std::optional<double> rate_hz;
  std::uint64_t seed = 1;
  std::string output;
  bool force = false;
  int jobs = 0;
  bool no_truth = false;  ///< skip /truth (halves the bytes written)
};

struct SignalGroup {
  std::string name;
  std::string units;
  std::vector<std::string> axes;
  std::vector<std::size_t> channels;  // indices into ModelFile::channels
};

std::vector<SignalGroup> GroupBySignal(const ModelFile& file) {
  std::vector<SignalGroup> groups;
  for (std::size_t i = 0; i < file.channels.size(); ++i) {
    const ChannelModel& c = file.channels[i];
    const std::string signal = c.name.substr(0, c.name.find('/'));
    const std::string axis = c.name.substr(c.name.find('/') + 1);
    auto it = std::find_if(groups.begin(), groups.end(), [&](const SignalGroup& g) { return g.name == signal; });
    if (it == groups.end()) {
      groups.push_back({signal, c.units, {}, {}});
      it = groups.end() - 1;
    }
    it->axes.push_back(axis);
    it->channels.push_back(i);
  }
  return groups;
}

Status Run(const SimulateOptions& o, const CommonFlags& common) {
  if (o.preset.empty() == o.model_path.empty()) return UsageError("give exactly one of --preset NAME or --model MODEL.yaml");
  if (auto ok = CheckOutputPath(o.output, o.force, {o.model_path}); !ok) return ok;
  Expected<ModelFile> model = o.preset.empty() ? ReadModelFile(o.model_path) : PresetModel(o.preset);
  if (!model) return std::unexpected(model.error());
  const double rate = o.rate_hz.value_or(model->sample_rate_hz.value_or(100.0));
  // The reader's physical range (docs/formats.md, Recordings): a file outside it could not be read back.
  if (!std::isfinite(rate) || rate < 1e-6 || rate > 1e9) {
    const std::string what = fmt::format("sample rate {:g} Hz; required between 1e-06 and 1e+09 Hz", rate);
    if (o.rate_hz) return UsageError("--rate: " + what);
    return InputError(o.model_path + ": " + what);
  }
  if (!std::isfinite(o.duration_s) || o.duration_s <= 0.0) return UsageError("--duration must be > 0 s");
  const double samples_real = std::round(o.duration_s * rate);
  if (samples_real < 2.0) return UsageError("--duration x --rate gives fewer than 2 samples");
  if (samples_real > 1e12) return UsageError("--duration x --rate gives more than 1e12 samples");
  const auto samples = static_cast<long long>(samples_real);
  model->sample_rate_hz = rate;
  for (auto& c : model->channels)
    for (auto& term : c.model.gauss_markov)
      if (term.correlation_time_s.value <= 0.0)
        return InputError(o.model_path + ": channels." + c.name + ": gauss_markov tau_c_s must be > 0");

  const std::vector<SignalGroup> groups = GroupBySignal(*model);
  std::vector<ChannelSimulator> simulators;
  for (std::size_t i = 0; i < model->channels.size(); ++i) {
    SimulatorOptions so;
    so.sample_rate_hz = rate;
    so.seed = o.seed;
    so.stream_index = i;
    so.flicker_max_time_s = std::max(10.0 * o.duration_s, 10.0 / rate);
    auto sim = ChannelSimulator::Create(model->channels[i].model, so);
    if (!sim) return std::unexpected(sim.error().WithContext(model->channels[i].name));
    simulators.push_back(std::move(*sim));
  }

  auto writer = RecordingWriter::Create(o.output, o.force, {o.model_path});
  if (!writer) return std::unexpected(writer.error());
  std::vector<int> data_ids, truth_ids;
  for (const SignalGroup& g : groups) {
    auto id = writer->AddSignal("/" + g.name, samples, g.axes, g.units);
    if (!id) return std::unexpected(id.error());
    data_ids.push_back(*id);
    if (o.no_truth) continue;
    auto tid = writer->AddSignal("/truth/" + g.name + "_bias", samples, g.axes, g.units);
    if (!tid) return std::unexpected(tid.error());
    truth_ids.push_back(*tid);
  }
  if (auto ok = writer->SetAttribute("/", "sample_rate_hz", rate); !ok) return ok;
  if (auto ok = writer->SetAttribute("/", "generator", std::string("sensornoise ") + Version() + " simulate"); !ok) return ok;
  if (auto ok = writer->SetAttribute("/", "seed", static_cast<double>(o.seed)); !ok) return ok;
  if (!o.no_truth)
    if (auto ok = writer->SetAttribute("/truth", "model", ModelFileToJson(*model).dump()); !ok) return ok;

  constexpr long long kChunk = 1 << 18;
  const std::size_t n_channels = model->channels.size();
  std::vector<std::vector<double>> data(n_channels, std::vector<double>(kChunk));
  std::vector<std::vector<double>> truth(n_channels, std::vector<double>(kChunk));
  std::vector<double> rows;
  Progress progress("simulate", samples, !common.quiet);
  const int jobs = o.jobs > 0 ? o.jobs : DefaultJobs();
  for (long long start = 0; start < samples; start += kChunk) {
    const auto count = static_cast<std::size_t>(std::min(kChunk, samples - start));
    ParallelFor(n_channels, jobs, [&](std::size_t c) {
      simulators[c].Generate(std::span<double>(data[c].data(), count),
                             o.no_truth ? std::span<double>() : std::span<double>(truth[c].data(), count));
    });
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const std::size_t k = groups[g].channels.size();
      rows.resize(count * k);
      for (int pass = 0; pass < (o.no_truth ? 1 : 2); ++pass) {
        const auto& source = pass == 0 ? data : truth;
        for (std::size_t a = 0; a < k; ++a) {
          const double* src = source[groups[g].channels[a]].data();
          for (std::size_t i = 0; i < count; ++i) rows[i * k + a] = src[i];
        }
        if (auto ok = writer->WriteRows(pass == 0 ? data_ids[g] : truth_ids[g], start, rows); !ok) return ok;
      }
    }
    progress.Advance(static_cast<long long>(count));
  }
  progress.Finish();
  return writer->Commit();
}

}  // namespace

void RegisterSimulateCommand(CLI::App& root, std::vector<Command>& commands, const CommonFlags& common) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* app = root.add_subcommand("simulate", "simulate a recording of a noise model (seeded, reproducible)");
  app->add_option("--preset", options->preset, std::string("built-in sensor: ") + PresetNames());
  app->add_option("--model", options->model_path, "noise model YAML (params.yaml schema)")->check(CLI::ExistingFile);
  app->add_option("--duration", options->duration_s, "record length [s]")->required()->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--rate", options->rate_hz, "sample rate [Hz] (default: the model's, else 100)")->check(FiniteNumber(FlagBound::kPositive));
  app->add_option("--seed", options->seed, "random seed (default 1)");
  app->add_option("-o,--output", options->output, "output recording (.h5)")->required();
  app->add_flag("--force", options->force, "replace an existing output file");
  app->add_option("--jobs", options->jobs, "threads (default: all cores)")->check(NonNegativeInteger());
  app->add_flag("--no-truth", options->no_truth, "do not write /truth (the simulated bias variation and model)");
  commands.push_back({app, [options, &common] { return Run(*options, common); }});
}

}  // namespace sn::cli
