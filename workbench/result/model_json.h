// The noise model in JSON (docs/formats.md, params.yaml schema, as `noise_model` in
// results.json and the /truth `model` attribute of simulated files).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/noise_model.h"

namespace sn {

nlohmann::json NoiseModelToJson(const NoiseModel& model);

}  // namespace sn
