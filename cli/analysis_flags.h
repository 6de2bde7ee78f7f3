// Flags shared by the commands that read a recording (analyze, fit, validate,
// run) and by those that analyse it (analyze, fit, run): one place, so every
// command spells and validates them alike.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cli/channel_analysis.h"
#include "lib/recording.h"

namespace sn::cli {

struct RecordingFlags {
  std::vector<std::string> datasets;
  std::optional<double> rate_hz;
  bool allow_gaps = false;
  void Add(CLI::App& app);
  [[nodiscard]] RecordingOptions ToOptions() const;
};

struct AnalysisFlags {
  std::string taus = "octave";
  std::string stats = "oadev";
  double confidence = 0.683;
  double psd_segment_s = 0.0;
  std::string psd_window = "hann";
  double psd_overlap = 0.5;
  std::string detrend = "mean";
  bool no_lines = false;
  bool phase = false;
  bool robust = false;
  bool no_robust = false;
  double skip_start_s = 0.0;
  std::vector<std::string> exclude;  ///< "T0:T1" in seconds from the first sample
  void Add(CLI::App& app);
  /// Usage errors name the flag and the bad value.
  [[nodiscard]] Expected<AnalysisOptions> ToOptions() const;
  [[nodiscard]] nlohmann::json Describe() const;
};

}  // namespace sn::cli
