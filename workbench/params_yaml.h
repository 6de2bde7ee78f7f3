// params.yaml and model files (docs/formats.md, params.yaml): per channel noise model in
// the signal's own units. The same schema serves `simulate --model`, `fit -o`,
// `validate --params` and `export`.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "exports/filter_export.h"
#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

struct ChannelModel {
  std::string name;   ///< "gyro/x"
  std::string units;  ///< "rad/s"
  NoiseModel model;
  /// Why the run's check of this model on its recording failed (params.yaml's
  /// validation block, verdict fail); empty when it passed or was not checked.
  std::string check_failure;
  /// The selection's close runners-up (params.yaml `alternatives`): the models
  /// the export's inflation must cover besides this one.
  std::vector<AlternativeModel> alternatives;
};

struct ModelFile {
  std::optional<double> sample_rate_hz;  ///< recording.sample_rate_hz (or top-level sample_rate_hz)
  std::string recording_path;
  long long samples = 0;
  std::vector<ChannelModel> channels;  ///< in file order
};

/// Reads a model / params file. Input errors (naming the file, the line, the
/// channel and the key) on a duplicate key at any level, an unknown key of the
/// schema, or a value outside its range (docs/formats.md, params.yaml). The
/// metadata blocks `fit`, `classical`, `notes` and `kalman` are accepted and
/// not read: the kalman block is recomputed from the terms.
Expected<ModelFile> ReadModelFile(const std::string& path);

/// Parses the same schema from text (`source` names it in errors).
Expected<ModelFile> ParseModelYaml(const std::string& text, const std::string& source);

/// The channels of `file` as the exports take them; `check_failures` gets
/// "NAME (WHY)" for each channel whose model failed the run's check
/// (ExportOptions::model_check_failures).
std::vector<ExportChannel> ExportChannelsOf(const ModelFile& file, std::vector<std::string>& check_failures);

}  // namespace sn
