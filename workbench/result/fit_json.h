// A fit result as JSON: the noise_model block (docs/formats.md, "params.yaml") plus the fit's
// verdict, candidates, PSD agreement, identifiability and the IEEE-952
// read-off figures. Shared by `fit` (into params.yaml) and `run` (results.json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "fitters/noise_fit.h"

namespace sn {

/// {"noise_model": {...}, "fit": {...}, "classical": {...}}; `bias` is the record mean.
nlohmann::json FitResultToJson(const FitResult& fit, double bias, const std::string& units);

}  // namespace sn
