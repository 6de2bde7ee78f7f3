// A model file (params.yaml's channels, workbench/params_yaml.h) as JSON: the
// /truth `model` attribute of simulated files and the Python module's model.
#pragma once

#include <nlohmann/json.hpp>

#include "workbench/params_yaml.h"

namespace sn {

/// {"sample_rate_hz": .., "channels": {"gyro/x": {"units": .., terms...}}}
nlohmann::json ModelFileToJson(const ModelFile& file);

}  // namespace sn
