// A run result before any channel: this build's tool block and the recording's
// (workbench/result/run_result.h). Every command that writes a results-shaped
// file (run, analyze, validate) starts from it.
#pragma once

#include <nlohmann/json.hpp>

#include "lib/recording.h"
#include "workbench/result/run_result.h"

namespace sn {

RunResult NewRunResult(const RecordingInfo& recording);

/// NewRunResult as JSON: {"tool": {...}, "recording": {...}, "channels": []}.
nlohmann::json ResultsSkeleton(const RecordingInfo& recording);

}  // namespace sn
