// A recording simulated from a noise-model file (params.yaml schema): every
// channel from its own seeded stream (lib/simulator.h), generated chunk by
// chunk, channels of a chunk in parallel. The stream is the same whether it is
// written to a file (`simulate`) or returned as arrays (the Python module), and
// independent of the chunk size and the thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lib/error.h"
#include "lib/simulator.h"
#include "workbench/params_yaml.h"
#include "workbench/progress_note.h"

namespace sn {

/// Channels of one signal ("gyro": x, y, z), in the model file's order.
struct SimulatedSignal {
  std::string name;
  std::string units;
  std::vector<std::string> axes;
  std::vector<std::size_t> channels;  ///< indices into ModelFile::channels
};

class ModelSimulation {
 public:
  /// `rate_hz` overrides the model's rate (default 100 Hz). Fails: input error
  /// naming `source` for a model rate outside 1e-6 .. 1e9 Hz or a GM with
  /// T <= 0; usage error for such a `rate_hz`, a non-positive duration, fewer
  /// than 2 or more than 1e12 samples.
  static Expected<ModelSimulation> Create(ModelFile model, double duration_s, std::optional<double> rate_hz,
                                          std::uint64_t seed, const std::string& source);

  [[nodiscard]] const ModelFile& model() const { return model_; }  ///< with the rate used
  [[nodiscard]] double sample_rate_hz() const { return *model_.sample_rate_hz; }
  [[nodiscard]] long long samples() const { return samples_; }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  [[nodiscard]] const std::vector<SimulatedSignal>& signals() const { return signals_; }

  /// The next `data[c].size()` samples of every channel c (all spans of one
  /// size; `truth` empty, or one span per channel for the bias variation).
  void Generate(std::span<const std::span<double>> data, std::span<const std::span<double>> truth, int jobs);

 private:
  ModelFile model_;
  long long samples_ = 0;
  std::uint64_t seed_ = 1;
  std::vector<SimulatedSignal> signals_;
  std::vector<ChannelSimulator> simulators_;
};

/// Writes the whole simulation as a recording in our layout (docs/formats.md,
/// Recordings): one dataset per signal, /truth/<signal>_bias and the model as
/// JSON in the /truth attribute `model` unless `no_truth`; root attributes
/// sample_rate_hz, generator, seed. Atomic (lib/recording_writer.h).
/// `input` (the model file, or "") must not be `path`. `progress` is called
/// after each written chunk (samples done, of all).
Status WriteSimulatedRecording(ModelSimulation& simulation, const std::string& path, bool overwrite,
                               const std::string& input, bool no_truth, int jobs,
                               const std::function<void(long long done, long long total)>& progress = {});

}  // namespace sn
