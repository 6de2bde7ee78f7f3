// The `validation` block of results.json (docs/results.md): verdict,
// reasons, NIS, whiteness, the ADEV after correction with the predicted white
// line, the ADEV of the normalised innovations and, on simulated records, the
// comparison with the truth.
#pragma once

#include <nlohmann/json.hpp>

#include "lib/kalman/validate_channel.h"

namespace sn {

nlohmann::json ValidationToJson(const ChannelValidation& validation);

}  // namespace sn
