// libFuzzer target: the analysis.json reader (workbench/result/results_json.h), as `fit
// analysis.json` uses it: parse without exceptions, then every channel and
// every Allan curve in it.
#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "cli/command.h"
#include "tests/fuzz/fuzz_check.h"
#include "workbench/result/results_json.h"

// results_json.cc stamps the version into what it writes; main.cc, which
// defines it for the executable, is not part of this target.

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object() || !j.contains("channels") || !j["channels"].is_array()) return 0;
  for (const nlohmann::json& c : j["channels"]) {
    auto analysis = sn::ChannelAnalysisFromJson(c, "fuzz.json");
    if (!analysis) sn::fuzz::CheckOneLine(analysis.error().message);
    if (!c.is_object()) continue;
    if (c.contains("allan")) {
      auto curve = sn::AllanCurveFromJson(c["allan"], "fuzz.json: allan");
      if (!curve) sn::fuzz::CheckOneLine(curve.error().message);
    }
    if (c.contains("allan_family") && c["allan_family"].is_object())
      for (const nlohmann::json& f : c["allan_family"]) {
        auto curve = sn::AllanCurveFromJson(f, "fuzz.json: allan_family");
        if (!curve) sn::fuzz::CheckOneLine(curve.error().message);
      }
  }
  return 0;
}
