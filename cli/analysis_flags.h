// Flags shared by the commands that read a recording (analyze, fit, validate,
// run) and by those that analyse it (analyze, fit, run): one place, so every
// command spells and validates them alike.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/recording.h"
#include "workbench/analysis_settings.h"

namespace sn::cli {

struct RecordingFlags {
  std::vector<std::string> datasets;
  std::optional<double> rate_hz;
  bool allow_gaps = false;
  void Add(CLI::App& app);
  [[nodiscard]] RecordingOptions ToOptions() const;
};

struct AnalysisFlags : AnalysisSettings {
  void Add(CLI::App& app);
};

}  // namespace sn::cli
