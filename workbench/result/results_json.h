// results.json (docs/results.md): the parts each command owns, written
// and read back (so `fit analysis.json` and `report OUTDIR` need no recording).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "lib/error.h"
#include "lib/recording.h"
#include "workbench/result/analysis_result.h"

namespace sn {

/// A curve as {"statistic", "tau_s", "adev", "adev_low", "adev_high", "edf", "m", "term_count", "alpha"}
/// ("adev" is the deviation of whichever statistic, as the contract names it).
nlohmann::json AllanCurveToJson(const AllanCurve& curve);

/// What a curve read from a file is for. A fit needs every deviation finite
/// (analysis.json for `fit`); a result as written may hold a null, a point the
/// writer could not compute (results.json, drawn by the report).
enum class CurveUse { kFit, kAsWritten };

/// Input errors name `where` and the key: "'adev' has 22 values, 'tau_s' 23".
Expected<AllanCurve> AllanCurveFromJson(const nlohmann::json& j, const std::string& where,
                                        CurveUse use = CurveUse::kFit);

/// The log-binned PSD with each bin's ordinate count and EDF.
nlohmann::json PsdToJson(const PsdEstimate& psd);
Expected<PsdEstimate> PsdFromJson(const nlohmann::json& j, const std::string& where);

/// One channel's analysis: name, units, sample rate, samples, mean, allan (the first
/// statistic), allan_family (every statistic by name), psd, fft_lines, warnings.
/// Resolution, outliers, shocks and warm-up of a channel ("screening" in results.json and info --json).
nlohmann::json ScreeningToJson(const ChannelAnalysis& analysis);

nlohmann::json ChannelAnalysisToJson(const ChannelAnalysis& analysis);
Expected<ChannelAnalysis> ChannelAnalysisFromJson(const nlohmann::json& j, const std::string& where,
                                                  CurveUse use = CurveUse::kFit);

/// Reads a JSON file; input error naming the file on failure.
Expected<nlohmann::json> ReadJsonFile(const std::string& path);

}  // namespace sn
