// Writes params.yaml (docs/formats.md, params.yaml): per channel the noise model with
// standard errors and identifiability, the fit summary, and the Kalman
// bias-estimator configuration derived from the model (continuous F, G, Q, R
// and its exact discretisation Phi, Qd, R at the recording's sample period).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/error.h"
#include "workbench/params_yaml.h"

namespace sn {

struct ParamsChannel {
  ChannelModel model;
  /// Extra per-channel blocks written after the terms (e.g. "fit", "classical"),
  /// as JSON values: objects, arrays, numbers, strings, booleans.
  nlohmann::json extra = nlohmann::json::object();
};

struct ParamsDocument {
  std::string recording_path;
  double sample_rate_hz = 0.0;
  long long samples = 0;
  std::vector<ParamsChannel> channels;
};

/// The YAML text; the kalman block is computed here from the terms (it is never
/// read back: validate and export recompute it). Fails when the model cannot
/// be turned into a filter (e.g. no white noise).
Expected<std::string> ParamsToYaml(const ParamsDocument& document);

}  // namespace sn
