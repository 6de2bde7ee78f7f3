// `run` and `analyze` on a recording whose channels do not fit --max-memory:
// every channel at once, read block by block, in one pass over the file for
// the analysis and one for the validation; no channel is ever held whole.
// What is exact and what is not is docs/streaming.md.
#pragma once

#include <optional>
#include <vector>

#include "lib/kalman/validate_channel.h"
#include "lib/noise_model.h"
#include "lib/recording.h"
#include "workbench/channel_analysis.h"
#include "workbench/channel_runner.h"
#include "workbench/progress_note.h"

namespace sn {

/// The sizes of a streamed run, from the memory budget.
struct StreamPlan {
  long long block = 0;         ///< samples per channel in one read
  long long exact_limit = 0;   ///< OADEV factors up to this are exact
  long long stride = 1;        ///< the phase kept every `stride` samples above it
  long long head = 0;          ///< first samples held to fix the outlier rule and the resolution
  double budget_bytes = 0.0;   ///< --max-memory
  double planned_bytes = 0.0;  ///< what the plan expects to hold, all channels
  int threads = 1;             ///< channels computing at once (--jobs)
};

/// True when `plan` cannot hold one whole channel: the pipeline then streams.
[[nodiscard]] bool NeedsStreaming(const ChannelPlan& plan);

/// The plan for `recording` under `budget_bytes`, or a usage error for what
/// streaming does not do (statistics other than OADEV, phase input,
/// --taus all), naming the alternative.
Expected<StreamPlan> PlanStreaming(const RecordingInfo& recording, const AnalysisOptions& options, double budget_bytes,
                                   int jobs);

/// How the analysis cleaned a channel, which the validation pass repeats.
struct StreamedCleaning {
  bool replace = false;  ///< robust mode was on
  OutlierScan rule;      ///< robust sigma and threshold, from the head
};

struct StreamedAnalysis {
  std::vector<ChannelAnalysis> channels;  ///< in file order, as AnalyzeRecording
  std::vector<StreamedCleaning> cleaning;
};

/// Every channel through the analysers in one pass over the file.
Expected<StreamedAnalysis> AnalyzeRecordingStreamed(const RecordingInfo& recording, const AnalysisOptions& options,
                                                    const StreamPlan& plan, const ProgressNote& note = {});

/// The validation of every channel that has a model (nullopt: not
/// validated) in one more pass: the same cuts and cleaning as the analysis,
/// the filter over each block, and the corrected signal's and innovations'
/// OADEV, NIS and whiteness accumulated as they come. The smoother is not
/// available (usage error): it runs backwards over the whole record.
Expected<std::vector<std::optional<ChannelValidation>>> ValidateRecordingStreamed(
    const RecordingInfo& recording, const std::vector<std::optional<NoiseModel>>& models,
    const StreamedAnalysis& analysis, const AnalysisOptions& options, const StreamPlan& plan,
    const ProgressNote& note = {});

}  // namespace sn
