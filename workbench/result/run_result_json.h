// The one results.json codec (docs/results.md): a RunResult to JSON and back.
// Lossless for what it wrote: RunResultText(ParseRunResult(RunResultText(r)))
// is RunResultText(r), byte for byte. The section codecs (analysis, fit, model)
// are in results_json.h, fit_json.h and model_json.h beside this one.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "lib/error.h"
#include "lib/kalman/validate_channel.h"
#include "workbench/result/run_result.h"

namespace sn {

nlohmann::json RunResultToJson(const RunResult& result);
/// The file's text: the JSON with one-space indents and a final newline.
std::string RunResultText(const RunResult& result);

/// Input errors name `source` and the JSON path of the part at fault:
/// "results.json: channels[1].allan: 'adev' has 22 values, 'tau_s' 23".
/// Only tool, recording and channels[] (each with name, units, allan) are
/// required: the result of `analyze` reads too. JSON null in a number is NaN.
Expected<RunResult> RunResultFromJson(const nlohmann::json& json, const std::string& source);
Expected<RunResult> ParseRunResult(std::string_view text, const std::string& source);
/// Reads and parses a file; an unreadable file is an input error naming it.
Expected<RunResult> ReadRunResult(const std::filesystem::path& path);
/// Writes RunResultText atomically (lib/atomic_file.h).
Status WriteRunResult(const std::filesystem::path& path, const RunResult& result);

/// The validation block of a channel validated by the filter, as stored.
ValidationRecord ValidationRecordOf(const ChannelValidation& validation);
/// A channel not validated, with the reason.
ValidationRecord NotValidated(std::string reason);
nlohmann::json ValidationRecordToJson(const ValidationRecord& validation);
nlohmann::json SpecChecksToJson(const std::vector<SpecCheck>& checks);

}  // namespace sn
