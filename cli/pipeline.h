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
#include "lib/output_folder.h"

namespace sn::cli {

struct PipelineOptions {
  std::string recording;     ///< input REC.h5
  std::string outdir;        ///< OUTDIR
  /// The recording's name in results.json when it differs from `recording`
  /// (the demo's, simulated into the staging folder).
  std::string recording_display;
  bool remove_recording_before_publish = false;  ///< the demo's simulated recording, unless kept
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

/// The names `run` writes in OUTDIR besides figures/ (checked before any work).
std::vector<std::string> PipelineOutputNames();

/// Runs everything, writes {results.json, params.yaml, kalibr_imu.yaml,
/// report.html, report.md, figures/} into the output's staging folder and
/// publishes them into OUTDIR (lib/output_folder.h). Prints a one-line summary
/// per channel on stdout.
Status RunPipeline(const PipelineOptions& options, OutputFolder& output);

}  // namespace sn::cli
