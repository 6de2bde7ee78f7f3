// One channel through the analysers: the Allan family, Welch PSD and FFT lines.
// Shared by `analyze` and `run`, so both produce the same curves.
#pragma once

#include <string>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/spectral_lines.h"
#include "analyzers/welch_psd.h"
#include "lib/allan_curve.h"
#include "lib/psd_estimate.h"
#include "lib/recording.h"
#include "lib/sample_buffer.h"
#include "cli/channel_runner.h"

namespace sn::cli {

struct AnalysisOptions {
  std::vector<AllanStatistic> statistics{AllanStatistic::kOverlapping};  ///< the first is the fitted one
  AllanOptions allan;          ///< grid, confidence, phase input
  WelchOptions welch;          ///< segment, window, overlap, detrend
  bool find_lines = true;
  LineSearchOptions lines;
};

struct ChannelAnalysis {
  std::string name;    ///< "gyro/x"
  std::string units;
  double sample_rate_hz = 0.0;
  long long samples = 0;
  double mean = 0.0;   ///< the record's mean: the turn-on bias [units]
  std::vector<AllanCurve> allan;  ///< one per requested statistic, allan[0] = OADEV when requested first
  PsdEstimate psd;
  std::vector<SpectralLine> lines;
  std::vector<std::string> warnings;  ///< what the user should act on
  /// What the analysers did by design, e.g. the generated tau grid stopping at
  /// the statistic's largest tau (not a warning: nothing was asked for and lost).
  std::vector<std::string> notes;
  double seconds = 0.0;               ///< wall time of the analysis
};

/// Runs the analysers on `samples` with `threads` inside the long passes (Allan
/// walk, Welch segments; results do not depend on it beyond the Welch sum's
/// rounding). The buffer `workspace` is reused across calls.
Expected<ChannelAnalysis> AnalyzeChannel(std::span<const double> samples, double sample_rate_hz,
                                         const AnalysisOptions& options, SampleBuffer& workspace, int threads = 1);

/// Every channel of a recording, read once each, `jobs` at a time; progress
/// notes unless `quiet`. Errors name the file and the channel.
Expected<std::vector<ChannelAnalysis>> AnalyzeRecording(const RecordingInfo& recording, const AnalysisOptions& options,
                                                        const ChannelPlan& plan, bool quiet);

}  // namespace sn::cli
