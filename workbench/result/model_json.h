// The noise model in JSON (docs/formats.md, params.yaml schema, as `noise_model` in
// results.json and the /truth `model` attribute of simulated files).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/noise_model.h"
#include "workbench/params_yaml.h"

namespace sn {

nlohmann::json NoiseModelToJson(const NoiseModel& model);
/// {"sample_rate_hz": .., "channels": {"gyro/x": {"units": .., terms...}}}
nlohmann::json ModelFileToJson(const ModelFile& file);

}  // namespace sn
