// The whole job (docs/formats.md, Model spec, `run`): each channel is read once and
// flows recording -> analysers -> fitter -> Kalman validation; then the
// parameter files, the exports and the report. Only this file knows the chain.
#pragma once

#include <string>
#include <vector>

#include "cli/analysis_flags.h"
#include "cli/fit_options.h"
#include "cli/resource_flags.h"
#include "lib/error.h"

namespace sn::cli {

struct PipelineOptions {
  std::string recording;     ///< input REC.h5
  std::string outdir;        ///< OUTDIR
  RecordingFlags recording_flags;
  AnalysisFlags analysis;
  FitFlags fit;
  ResourceFlags resources;   ///< --jobs, --max-memory
  bool smoother = false;
  bool quiet = false;
  bool strict = false;       ///< exit 5 when a verdict is fail
  std::string command_line;  ///< for the provenance block
  std::vector<std::pair<std::string, double>> extra_timings_s;  ///< e.g. the demo's simulation
};

/// Runs everything and writes OUTDIR/{results.json, params.yaml, kalibr_imu.yaml,
/// report.html, report.md, figures/}. Prints a one-line summary per channel on stdout.
Status RunPipeline(const PipelineOptions& options);

}  // namespace sn::cli
