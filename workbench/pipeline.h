// The whole job of `run` (docs/commands.md, Synopsis): each channel is read once and
// flows recording -> analysers -> fitter -> Kalman validation; then the
// parameter files, the exports and the report. Only this file knows the chain.
// The command line and the Python module both call it, so `run` writes the same
// files from either.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "fitters/noise_fit.h"
#include "lib/error.h"
#include "lib/output_folder.h"
#include "lib/recording.h"
#include "workbench/channel_analysis.h"
#include "workbench/progress_note.h"
#include "workbench/spec_screening.h"

namespace sn {

/// A recording the caller simulated into the output's staging folder (the demo,
/// workbench/demo.h) instead of one the user gave.
struct SimulatedInput {
  std::string display_path;  ///< its name in results.json: where it is published when kept
  bool keep = false;         ///< published into OUTDIR; otherwise removed before publishing
  double seconds = 0.0;      ///< the simulation's time (provenance timings, `simulation`)
};

struct PipelineOptions {
  std::string recording;  ///< input REC.h5
  std::string outdir;     ///< OUTDIR, as the user named it (for messages and the exports' source)
  std::optional<SimulatedInput> simulated_input;
  RecordingOptions recording_options;
  AnalysisOptions analysis;
  /// The analysis options as the user gave them, for the provenance block.
  nlohmann::json analysis_description = nlohmann::json::object();
  FitOptions fit;
  /// The fit options as the user gave them, for the provenance block.
  nlohmann::json fit_description = nlohmann::json::object();
  int jobs = 0;  ///< threads in all (0: all cores)
  double max_memory_gb = 2.0;
  bool smoother = false;
  /// --model auto: when the selected model fails its own check, fit and check
  /// the runners-up and the larger nested models and keep the first that
  /// passes (in memory only; a streamed record keeps the selection, noted).
  bool fallback = true;
  /// --spec: datasheet limits checked per channel (spec_screening.h) into
  /// results.json (`spec` per channel and at the top).
  std::optional<SpecFile> spec;
  std::string command_line;  ///< for the provenance block
  ProgressNote progress;     ///< status notes while it runs
};

/// What a finished run leaves besides its files.
struct PipelineSummary {
  /// One line per channel: effective white level, bias instability, GM terms,
  /// model and verdict (what `run` prints).
  std::vector<std::string> channel_lines;
  std::vector<std::string> unusable;       ///< "gyro/x (reason)" for each channel whose fit is not usable
  bool all_pass = true;                    ///< every validated channel passes
  bool spec_fail = false;                  ///< --spec: a figure of some channel fails its limit
  std::vector<std::string> spec_failures;  ///< "gyro/x arw" per failed check
  double seconds = 0.0;
};

/// The names `run` writes in OUTDIR besides figures/ (checked before any work).
std::vector<std::string> PipelineOutputNames();

/// Runs everything, writes {results.json, params.yaml, kalibr_imu.yaml,
/// report.html, report.md, figures/} into the output's staging folder and
/// publishes them into OUTDIR (lib/output_folder.h). The files are written
/// also when a fit is not usable (see PipelineStatus).
Expected<PipelineSummary> RunPipeline(const PipelineOptions& options, OutputFolder& output);

/// The outcome as an error once the files are out: a numerical error naming
/// the channels whose fit is not usable (exit 4); then a spec failure when a
/// figure fails its --spec limit (exit 6); then with `strict`, a verdict
/// failure when any channel fails validation (exit 5).
Status PipelineStatus(const PipelineSummary& summary, const std::string& recording, bool strict);

}  // namespace sn
