// The analysis pass of a streamed recording (streamed_channels.h).
#include "workbench/stream_feed.h"
#include "workbench/streamed_channels.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <functional>
#include <mutex>
#include <new>
#include <semaphore>
#include <string>
#include <system_error>
#include <thread>

#include <fmt/format.h>

#include "analyzers/allan_deviation.h"
#include "analyzers/streaming_allan.h"
#include "analyzers/tau_grid.h"
#include "lib/kalman/bias_filter.h"
#include "lib/kalman/consistency.h"
#include "lib/recording_blocks.h"
#include "workbench/truth.h"
#include "workbench/validation_step.h"

namespace sn {

using namespace stream_detail;

bool NeedsStreaming(const ChannelPlan& plan) {
  return plan.memory_limit_bytes > 0.0 && plan.bytes_per_channel > plan.memory_limit_bytes;
}

Expected<StreamPlan> PlanStreaming(const RecordingInfo& recording, const AnalysisOptions& options, double budget_bytes,
                                   int jobs) {
  const std::string why = fmt::format("{}: a channel does not fit --max-memory {:.3g} GB, so it is streamed, which",
                                      recording.path, budget_bytes / 1e9);
  for (AllanStatistic s : options.statistics)
    if (s != AllanStatistic::kOverlapping)
      return UsageError(why + " computes the OADEV only (not " + std::string(AllanStatisticName(s)) +
                        "); drop --stats or raise --max-memory");
  if (options.allan.phase_input) return UsageError(why + " takes rate samples only; raise --max-memory");
  if (options.allan.grid == TauGridKind::kAll)
    return UsageError(why + " does not do --taus all (one pass per tau); use --taus K or octave");
  if (!options.allan.averaging_factors.empty())
    return UsageError(why + " takes the octave or K-per-decade grid only; raise --max-memory");
  const auto channels = static_cast<double>(Channels(recording).size());
  const long long n = LongestSignal(recording);
  const double share = budget_bytes / std::max(1.0, channels);
  // The strided phase keeps every stride-th of n samples in 1/64 of a
  // channel's share: a budget that leaves not even one sample of it (stride
  // above n) means nothing, and its stride would outgrow any integer. Above
  // that, the plan's buffers are kept at kMinBlock at least, and may exceed a
  // small budget (docs/streaming.md).
  if (!(64.0 * static_cast<double>(n) / share <= static_cast<double>(n)))
    return UsageError(
        fmt::format("{}: --max-memory {:.3g} GB leaves {:.3g} bytes per channel, less than one sample of "
                    "the streamed phase; raise it (a streamed channel holds about {:.3g} MB)",
                    recording.path, budget_bytes / 1e9, share, 8.0 * 8.0 * static_cast<double>(kMinBlock) / 1e6));
  StreamPlan plan;
  plan.budget_bytes = budget_bytes;
  plan.threads = std::max(1, jobs);
  // A share of the budget each: about eight block-long buffers (rows, pieces,
  // the phase block, the cleaning's medians, Welch's pending samples), the
  // 2M-long phase window, and the n/d strided phase.
  plan.block = std::clamp(PowerOfTwoAtMost(share / 128.0), kMinBlock, kMaxBlock);
  plan.exact_limit = std::clamp(PowerOfTwoAtMost(share / 128.0), 1LL, kMaxExact);
  plan.exact_limit =
      std::min(plan.exact_limit, std::max<long long>(1, PowerOfTwoAtMost(static_cast<double>(n) / 32.0)));
  const double stride_min = 64.0 * static_cast<double>(n) / share;
  plan.stride = 1;
  while (static_cast<double>(plan.stride) < stride_min && plan.stride < n) plan.stride *= 2;
  plan.stride = std::max<long long>(1, plan.stride);
  // Above 64 d the strided estimator's stride factor m/d exceeds 64, where
  // Greenhall-Riley's EDF is the full estimator's (docs/streaming.md): exact
  // sums there would cost a pass per factor and gain nothing.
  plan.exact_limit = std::min(plan.exact_limit, 64 * plan.stride);
  if (plan.stride > plan.exact_limit) plan.exact_limit = plan.stride;
  plan.head = std::min(kHeadSamples, n);
  double bytes = 0.0;
  for (const ChannelIndex& c : Channels(recording)) {
    const std::vector<long long> m = OctaveFactors(c.signal->samples, plan.exact_limit, plan.stride);
    // Two OADEV streams in the validation pass (corrected, innovations), one in the analysis.
    bytes += 2.0 * static_cast<double>(OverlappingAllanStream::PlannedBytes(c.signal->samples, m, plan.exact_limit,
                                                                            plan.stride, plan.block)) +
             8.0 * 8.0 * static_cast<double>(plan.block) + 8.0 * static_cast<double>(plan.head);
  }
  plan.planned_bytes = bytes;
  return plan;
}

Expected<StreamedAnalysis> AnalyzeRecordingStreamed(const RecordingInfo& recording, const AnalysisOptions& options,
                                                    const StreamPlan& plan, const ProgressNote& note) {
  const auto start = Clock::now();
  const std::vector<ChannelIndex> channels = Channels(recording);
  struct State {
    ChannelAnalysis out;
    std::vector<std::pair<long long, long long>> cuts;
    long long kept = 0;
    std::optional<ChannelFeed> feed;
    std::optional<OverlappingAllanStream> allan;
    std::optional<WelchStream> welch;
    std::string welch_skipped;
    std::optional<WarmupDriftStream> warmup;
    OutlierScan outliers;
    TauGrid grid;
  };
  std::vector<State> states(channels.size());
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const SignalInfo& s = *channels[c].signal;
    State& st = states[c];
    const double fs = s.sample_rate_hz;
    st.out.name = s.ChannelName(channels[c].axis);
    st.out.units = s.units;
    if (!s.rate_note.empty()) st.out.warnings.push_back("sample rate: " + s.rate_note);
    st.out.sample_rate_hz = fs;
    st.cuts = MergedCuts(options.cuts, fs, s.samples);
    st.kept = KeptSamples(st.cuts, s.samples);
    const std::string where = recording.path + ": " + st.out.name;
    if (st.kept < 100)
      return InputError(where + ": --skip-start/--exclude leave " + std::to_string(st.kept) + " of " +
                        std::to_string(s.samples) + " samples; at least 100 are needed");
    if (!st.cuts.empty()) {
      long long joints = 0;
      for (const auto& [a, b] : st.cuts) joints += (a > 0 && b < s.samples) ? 1 : 0;
      st.out.notes.push_back(CutNote(s.samples, st.kept, joints));
    }
    st.out.samples = st.kept;
    st.grid = StreamFactors(options, st.kept, plan.exact_limit, plan.stride);
    if (st.grid.m.empty()) return InputError(where + ": too few samples for the OADEV");
    st.allan.emplace(st.kept, st.grid.m, plan.exact_limit, plan.stride, plan.block);
    auto welch = WelchStream::Create(st.kept, fs, options.welch);
    if (welch) {
      st.welch = std::move(*welch);
    } else if (welch.error().code == ErrorCode::kUsage || options.welch.segment_s > 0.0) {
      return std::unexpected(welch.error().WithContext(where));
    } else {
      st.welch_skipped = welch.error().message;
    }
    st.warmup.emplace(st.kept, fs);
    st.feed.emplace(st.cuts, st.kept, plan.head);
  }

  // What the feed does with each channel's samples (ChannelFeed): the head
  // fixes the resolution and the outlier rule; the raw pieces feed the
  // screening, the cleaned ones the analysers.
  auto decide = [&](State& st) {
    return [&](std::span<double> head) {
      st.out.resolution = EstimateResolution(head);
      StreamedCleaning cleaning;
      cleaning.rule = OutlierRule(head, st.out.resolution.quantized ? st.out.resolution.lsb : 0.0, st.kept, 1);
      const OutlierScan head_scan = ApplyOutlierRule(head, cleaning.rule, 0, 1);
      cleaning.replace =
          options.robust == RobustMode::kOn || (options.robust == RobustMode::kAuto && head_scan.far_above_gaussian());
      st.outliers = cleaning.rule;
      return cleaning;
    };
  };
  auto raw = [](State& st) {
    return [&st](std::span<double> piece, long long first_kept) {
      st.warmup->Add(piece);
      MergeOutlierScan(st.outliers, ApplyOutlierRule(piece, st.outliers, first_kept, 1));
    };
  };
  auto clean = [](State& st) {
    return [&st](std::span<double> piece, long long) {
      st.allan->Add(piece);
      if (st.welch) st.welch->Add(piece);
    };
  };
  auto reader = RecordingBlockReader::Open(recording);
  if (!reader) return std::unexpected(reader.error());
  auto status = StreamBlocks(
      LongestSignal(recording), channels.size(), plan, note, "stream analyse",
      [&](long long first, std::vector<std::vector<double>>& rows) { return reader->Read(first, plan.block, rows); },
      [&](std::size_t c, long long block, long long first, std::vector<std::vector<double>>& rows) -> Status {
        State& st = states[c];
        st.feed->Add(rows[c], first, block, decide(st), raw(st), clean(st));
        return {};
      });
  if (!status) return std::unexpected(status.error());

  StreamedAnalysis result;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    State& st = states[c];
    ChannelAnalysis& out = st.out;
    const std::string where = recording.path + ": " + out.name;
    st.feed->Finish(decide(st), raw(st), clean(st));
    out.mean = st.allan->mean();
    out.outliers = st.outliers;
    out.outliers.fraction = static_cast<double>(out.outliers.count) / static_cast<double>(st.kept);
    out.outliers_replaced = st.feed->replaced();
    out.warmup = st.warmup->Finish();
    AddScreeningNotes(out, out.sample_rate_hz, options.robust, st.feed->cleaning().replace);
    AllanOptions allan = options.allan;
    auto curve = AllanCurveFromStream(*st.allan, out.sample_rate_hz, allan);
    if (!curve) return std::unexpected(curve.error().WithContext(where));
    out.allan = {std::move(*curve)};
    const double tau0 = 1.0 / out.sample_rate_hz;
    if (st.grid.clipped > 0)
      out.notes.push_back(
          fmt::format("oadev: {} tau value(s) from {} dropped: above the largest tau {} (m <= n/4 for "
                      "oadev)",
                      st.grid.clipped, Seconds(static_cast<double>(st.grid.first_clipped) * tau0),
                      Seconds(static_cast<double>(st.grid.max_m) * tau0)));
    out.notes.push_back(fmt::format(
        "streamed (a channel does not fit --max-memory {:.3g} GB): read in blocks of {} samples; OADEV exact up to "
        "m = {} (tau {}), above it the overlapping estimator with stride {} samples (its EDF, Greenhall-Riley with "
        "that stride, in the intervals and the fit weights); the resolution and the outlier rule from the first {} "
        "samples (docs/streaming.md)",
        plan.budget_bytes / 1e9, plan.block, plan.exact_limit, Seconds(static_cast<double>(plan.exact_limit) * tau0),
        plan.stride, plan.head));
    if (st.welch) {
      auto psd = st.welch->Finish();
      if (!psd) return std::unexpected(psd.error().WithContext(where));
      out.psd = std::move(*psd);
      if (auto ok = AddSpectralLines(out, options); !ok) return std::unexpected(ok.error());
    } else {
      out.notes.push_back("PSD skipped: " + st.welch_skipped);
    }
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    result.cleaning.push_back(st.feed->cleaning());
    result.channels.push_back(std::move(out));
  }
  return result;
}

}  // namespace sn
