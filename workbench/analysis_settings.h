// The analysis and fit settings as a user gives them (words and numbers: the
// command line's flags, the Python module's keyword arguments), turned into the
// analysers' and fitter's options with one set of checks and messages.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fitters/noise_fit.h"
#include "lib/error.h"
#include "workbench/channel_analysis.h"

namespace sn {

struct AnalysisSettings {
  std::string taus = "octave";  ///< octave | decade | all | K (per decade)
  std::string stats = "oadev";  ///< comma separated; the first is fitted
  double confidence = 0.683;
  double psd_segment_s = 0.0;  ///< 0: the default segment
  std::string psd_window = "hann";
  double psd_overlap = 0.5;
  std::string detrend = "mean";
  bool no_lines = false;
  bool phase = false;
  bool robust = false;
  bool no_robust = false;
  double skip_start_s = 0.0;
  std::vector<std::string> exclude;  ///< "T0:T1" in seconds from the first sample
  /// Usage errors name the flag and the bad value.
  [[nodiscard]] Expected<AnalysisOptions> ToOptions() const;
  /// The settings as given, for the provenance block of results.json.
  [[nodiscard]] nlohmann::json Describe() const;
};

struct FitSettings {
  std::string model = "auto";            ///< auto | SPEC
  int max_gm = 3;                        ///< auto: at most this many GM terms
  int bootstrap = 0;                     ///< parametric bootstrap replicates
  std::uint64_t seed = 1;                ///< bootstrap seed
  bool refine = true;                    ///< refine white+GM fits of short records by the exact likelihood
  std::string selection = "likelihood";  ///< auto: likelihood | allan (the criterion that chooses the terms)
  int bootstrap_threads = 0;             ///< 0: all cores
  [[nodiscard]] Expected<FitOptions> ToOptions() const;
  /// The settings as given, for results.json's provenance (options.fit).
  [[nodiscard]] nlohmann::json Describe() const;
};

}  // namespace sn
