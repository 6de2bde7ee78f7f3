// One channel through the analysers: the Allan family, Welch PSD and FFT lines.
// Shared by `analyze` and `run`, so both produce the same curves.
#pragma once

#include <string>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/sample_screening.h"
#include "analyzers/spectral_lines.h"
#include "analyzers/welch_psd.h"
#include "lib/allan_curve.h"
#include "lib/psd_estimate.h"
#include "lib/recording.h"
#include "lib/sample_buffer.h"
#include "workbench/channel_runner.h"
#include "workbench/progress_note.h"
#include "workbench/result/analysis_result.h"

namespace sn {

/// Outlier replacement before the analysis (analyzers/sample_screening.h).
enum class RobustMode { kAuto, kOn, kOff };

struct AnalysisOptions {
  std::vector<AllanStatistic> statistics{AllanStatistic::kOverlapping};  ///< the first is the fitted one
  AllanOptions allan;                                                    ///< grid, confidence, phase input
  WelchOptions welch;                                                    ///< segment, window, overlap, detrend
  bool find_lines = true;
  LineSearchOptions lines;
  RobustMode robust = RobustMode::kAuto;  ///< auto: on when the outlier fraction is far above Gaussian
  /// Stretches [t0, t1) in seconds from the first sample left out (--skip-start,
  /// --exclude); the kept stretches are joined end to end (docs/commands.md).
  std::vector<std::pair<double, double>> cuts;
  /// The caller has no use for the samples after the analysis: the Allan
  /// curves then take their phase in the samples' own memory (after the
  /// screening and the PSD have read them), with no phase rebuilt window by
  /// window and no second buffer. The samples are gone afterwards.
  bool samples_expendable = false;
};

/// Resolution, outliers (replaced in place in robust mode: kOn, or kAuto when
/// the fraction is far above Gaussian), shocks and warm-up drift into `out`,
/// with what the user should know in its notes and warnings.
void ScreenChannel(std::span<double> samples, double sample_rate_hz, RobustMode mode, ChannelAnalysis& out,
                   int threads = 1);

/// The notes and warnings of a screened channel (out.outliers, out.warmup,
/// out.outliers_replaced) as ScreenChannel writes them; `robust`: robust mode was on.
void AddScreeningNotes(ChannelAnalysis& out, double sample_rate_hz, RobustMode mode, bool robust);

/// The FFT lines of out.psd into out.lines (a note when there are none to
/// find); a usage error on bad line options.
Status AddSpectralLines(ChannelAnalysis& out, const AnalysisOptions& options);

/// The note of a cut record: `before` samples, `kept` of them joined at `joints`.
std::string CutNote(long long before, long long kept, long long joints);

/// Screens `samples` (resolution, outliers, shocks, warm-up; in robust mode the
/// outliers are replaced IN PLACE, so a validation that follows sees the same
/// cleaned record), then runs the analysers with `threads` inside the long
/// passes (Allan walk, Welch segments; results do not depend on it beyond the
/// Welch sum's rounding). The buffer `workspace` is reused across calls.
/// The cuts are applied first: `samples` is compacted and shortened in place.
Expected<ChannelAnalysis> AnalyzeChannel(SampleBuffer& samples, double sample_rate_hz, const AnalysisOptions& options,
                                         SampleBuffer& workspace, int threads = 1);

/// Every channel of a recording, read once each, `jobs` at a time, with
/// progress notes to `note`. Errors name the file and the channel.
Expected<std::vector<ChannelAnalysis>> AnalyzeRecording(const RecordingInfo& recording, const AnalysisOptions& options,
                                                        const ChannelPlan& plan, const ProgressNote& note = {});

}  // namespace sn
