#include "lib/workbench/streamed_channels.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <new>
#include <semaphore>
#include <thread>
#include <cmath>
#include <cstdio>
#include <deque>
#include <functional>
#include <string>
#include <system_error>

#include <fmt/format.h>

#include "analyzers/allan_deviation.h"
#include "analyzers/streaming_allan.h"
#include "analyzers/tau_grid.h"
#include "lib/kalman/bias_filter.h"
#include "lib/kalman/consistency.h"
#include "lib/recording_blocks.h"
#include "lib/workbench/truth.h"
#include "lib/workbench/validation_step.h"

namespace sn {
namespace {

using Clock = std::chrono::steady_clock;

constexpr long long kHeadSamples = 1LL << 20;  // as ScreenChannel's resolution sample
constexpr long long kMinBlock = 1LL << 12;
constexpr long long kMaxBlock = 1LL << 22;
constexpr long long kMaxExact = 1LL << 20;

long long PowerOfTwoAtMost(double v) {
  long long p = 1;
  while (static_cast<double>(p) * 2.0 <= v) p *= 2;
  return p;
}

long long LongestSignal(const RecordingInfo& recording) {
  long long n = 0;
  for (const SignalInfo& s : recording.signals) n = std::max(n, s.samples);
  return n;
}

/// The cut intervals [i0, i1) of AnalyzeChannel, merged.
std::vector<std::pair<long long, long long>> MergedCuts(const std::vector<std::pair<double, double>>& cuts, double fs,
                                                        long long n) {
  std::vector<std::pair<long long, long long>> out;
  for (const auto& [t0, t1] : cuts) {
    const auto i0 = static_cast<long long>(std::clamp(std::ceil(t0 * fs), 0.0, static_cast<double>(n)));
    const auto i1 = static_cast<long long>(std::clamp(std::ceil(t1 * fs), 0.0, static_cast<double>(n)));
    if (i1 > i0) out.emplace_back(i0, i1);
  }
  std::sort(out.begin(), out.end());
  std::vector<std::pair<long long, long long>> merged;
  for (const auto& c : out) {
    if (!merged.empty() && c.first <= merged.back().second) {
      merged.back().second = std::max(merged.back().second, c.second);
    } else {
      merged.push_back(c);
    }
  }
  return merged;
}

long long KeptSamples(const std::vector<std::pair<long long, long long>>& cuts, long long n) {
  long long dropped = 0;
  for (const auto& [a, b] : cuts) dropped += b - a;
  return n - dropped;
}

/// The OADEV factors of a streamed record: the grid of the kept samples, the
/// factors above the exact limit moved to the nearest multiple of the stride.
TauGrid StreamFactors(const AnalysisOptions& options, long long n, long long exact_limit, long long stride) {
  auto grid = MakeTauGrid(options.allan.grid, options.allan.taus_per_decade, AllanStatistic::kOverlapping, n);
  TauGrid out = grid ? *grid : TauGrid{};
  std::vector<long long> m;
  const long long top = n / StopRatio(AllanStatistic::kOverlapping);
  for (long long f : out.m) {
    if (f > exact_limit) {
      f = std::max<long long>(1, std::llround(static_cast<double>(f) / static_cast<double>(stride))) * stride;
      if (f > top) f = top / stride * stride;
      if (f <= exact_limit) continue;
    }
    if (m.empty() || f > m.back()) m.push_back(f);
  }
  out.m = std::move(m);
  return out;
}

std::vector<long long> OctaveFactors(long long n, long long exact_limit, long long stride) {
  AnalysisOptions octave;
  return StreamFactors(octave, n, exact_limit, stride).m;
}

/// One channel's samples as both passes see them: rows of the file, the cuts
/// taken out, the head (the first kept samples) held until it is whole, and
/// the cleaning applied in the same pieces with the same seeds (the head with
/// seed 1 as CleanOutliers in memory, later pieces with their block's).
class ChannelFeed {
 public:
  using Piece = std::function<void(std::span<double> samples, long long first_kept)>;

  ChannelFeed(std::vector<std::pair<long long, long long>> cuts, long long kept_total, long long head)
      : cuts_(std::move(cuts)), head_target_(std::min(head, kept_total)) {
    head_.reserve(static_cast<std::size_t>(head_target_));
  }

  /// `decide` is called once with the raw head and returns the cleaning;
  /// `raw` sees every kept piece before cleaning, `clean` after.
  /// `rows` may be changed (cleaned in place).
  void Add(std::span<double> rows, long long first_row, long long block_index,
           const std::function<StreamedCleaning(std::span<double>)>& decide, const Piece& raw, const Piece& clean) {
    std::span<double> rest = rows;
    if (!cuts_.empty()) {
      piece_.clear();
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (!Dropped(first_row + static_cast<long long>(i))) piece_.push_back(rows[i]);
      rest = piece_;
    }
    if (!head_done_) {
      const std::size_t take = std::min(rest.size(), static_cast<std::size_t>(head_target_) - head_.size());
      head_.insert(head_.end(), rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(take));
      rest = rest.subspan(take);
      if (static_cast<long long>(head_.size()) == head_target_) FlushHead(decide, raw, clean);
    }
    if (rest.empty()) return;
    raw(rest, kept_);
    Clean(rest, static_cast<std::uint64_t>(block_index) + 2);
    clean(rest, kept_);
    kept_ += static_cast<long long>(rest.size());
  }

  /// After the last block: a record shorter than the head.
  void Finish(const std::function<StreamedCleaning(std::span<double>)>& decide, const Piece& raw, const Piece& clean) {
    if (!head_done_) FlushHead(decide, raw, clean);
  }

  [[nodiscard]] const StreamedCleaning& cleaning() const { return cleaning_; }
  [[nodiscard]] long long replaced() const { return replaced_; }

 private:
  bool Dropped(long long row) {
    while (cut_at_ < cuts_.size() && cuts_[cut_at_].second <= row) ++cut_at_;
    return cut_at_ < cuts_.size() && cuts_[cut_at_].first <= row;
  }

  void Clean(std::span<double> samples, std::uint64_t seed) {
    if (cleaning_.replace) replaced_ += CleanOutliers(samples, cleaning_.rule, seed, 1);
  }

  void FlushHead(const std::function<StreamedCleaning(std::span<double>)>& decide, const Piece& raw,
                 const Piece& clean) {
    head_done_ = true;
    std::span<double> head(head_);
    cleaning_ = decide(head);
    raw(head, 0);
    Clean(head, 1);
    clean(head, 0);
    kept_ = static_cast<long long>(head.size());
    std::vector<double>().swap(head_);
  }

  std::vector<std::pair<long long, long long>> cuts_;
  std::size_t cut_at_ = 0;
  long long head_target_ = 0;
  std::vector<double> head_;
  bool head_done_ = false;
  std::vector<double> piece_;
  long long kept_ = 0;
  StreamedCleaning cleaning_;
  long long replaced_ = 0;
};

struct ChannelIndex {
  const SignalInfo* signal = nullptr;
  int axis = 0;
};

std::vector<ChannelIndex> Channels(const RecordingInfo& recording) {
  std::vector<ChannelIndex> out;
  for (const SignalInfo& s : recording.signals)
    for (int a = 0; a < s.axis_count(); ++a) out.push_back({&s, a});
  return out;
}

std::string Seconds(double s) { return fmt::format("{:.6g} s", s); }

/// One pass over the file: a reader thread fills a few slots of blocks ahead
/// (`read` puts each channel's rows, and anything else the pass needs, into a
/// slot), and one thread per channel takes the blocks in order, so the reading
/// overlaps the work and no channel waits for the slowest at every block. At
/// most plan.threads channels compute at once (--jobs). `work(c, b, first, rows)`
/// runs for channel c's block b after its block b - 1.
Status StreamBlocks(long long samples, std::size_t channels, const StreamPlan& plan, const ProgressNote& note,
                    const std::string& label,
                    const std::function<Status(long long first, std::vector<std::vector<double>>& rows)>& read,
                    const std::function<Status(std::size_t channel, long long block, long long first,
                                               std::vector<std::vector<double>>& rows)>& work) {
  constexpr std::size_t kSlots = 3;
  struct Slot {
    std::vector<std::vector<double>> rows;
    long long block = -1;
    std::size_t pending = 0;  ///< channels still working on it
  };
  std::array<Slot, kSlots> slots;
  std::mutex mutex;
  std::condition_variable changed;
  std::optional<Error> error;
  std::counting_semaphore<1 << 16> computing(std::max(1, plan.threads));
  const long long blocks = (samples + plan.block - 1) / plan.block;
  auto fail = [&](const Error& e) {
    std::lock_guard lock(mutex);
    if (!error) error = e;
    changed.notify_all();
  };
  auto guarded = [&](const std::function<Status()>& f) {
    // An allocation that fails on a worker thread becomes the pass's error.
    try {
      if (auto ok = f(); !ok) fail(ok.error());
    } catch (const std::bad_alloc&) {
      fail(Error{ErrorCode::kInput, label + ": out of memory (lower --max-memory or --jobs)"});
    }
  };
  auto read_ahead = [&] {
    long long reported = -1;
    for (long long b = 0; b < blocks; ++b) {
      Slot& slot = slots[static_cast<std::size_t>(b) % kSlots];
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return error.has_value() || slot.pending == 0; });
        if (error) return;
      }
      bool ok = true;
      guarded([&]() -> Status {
        auto st = read(b * plan.block, slot.rows);
        ok = st.has_value();
        return st;
      });
      if (!ok) return;
      std::lock_guard lock(mutex);
      slot.block = b;
      slot.pending = channels;
      changed.notify_all();
      const long long percent = 100 * (b + 1) / blocks;
      if (note && percent / 10 != reported) {
        reported = percent / 10;
        Note(note, fmt::format("{}: read {} % of {} samples per channel", label, percent, samples));
      }
    }
  };
  auto work_through = [&](std::size_t c) {
    for (long long b = 0; b < blocks; ++b) {
      Slot& slot = slots[static_cast<std::size_t>(b) % kSlots];
      {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return error.has_value() || slot.block == b; });
        if (error) return;
      }
      computing.acquire();
      guarded([&] { return work(c, b, b * plan.block, slot.rows); });
      computing.release();
      std::lock_guard lock(mutex);
      --slot.pending;
      changed.notify_all();
      if (error) return;
    }
  };
  std::vector<std::thread> threads;
  try {
    threads.emplace_back(read_ahead);
    for (std::size_t c = 0; c < channels; ++c) threads.emplace_back(work_through, c);
  } catch (const std::system_error& e) {
    // A thread the system will not start (a process or memory limit) ends the
    // pass with an error; the threads already started see it and stop.
    fail(Error{ErrorCode::kInput, label + ": cannot start a thread (" + std::string(e.what()) + ")"});
  }
  for (std::thread& t : threads) t.join();
  if (error) return std::unexpected(*error);
  return {};
}

}  // namespace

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
  StreamPlan plan;
  plan.budget_bytes = budget_bytes;
  plan.threads = std::max(1, jobs);
  // A share of the budget each: about eight block-long buffers (rows, pieces,
  // the phase block, the cleaning's medians, Welch's pending samples), the
  // 2M-long phase window, and the n/d strided phase.
  plan.block = std::clamp(PowerOfTwoAtMost(share / 128.0), kMinBlock, kMaxBlock);
  plan.exact_limit = std::clamp(PowerOfTwoAtMost(share / 128.0), 1LL, kMaxExact);
  plan.exact_limit = std::min(plan.exact_limit, std::max<long long>(1, PowerOfTwoAtMost(static_cast<double>(n) / 32.0)));
  const double stride_min = 64.0 * static_cast<double>(n) / share;
  plan.stride = 1;
  while (static_cast<double>(plan.stride) < stride_min) plan.stride *= 2;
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
      cleaning.replace = options.robust == RobustMode::kOn ||
                         (options.robust == RobustMode::kAuto && head_scan.far_above_gaussian());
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
      out.notes.push_back(fmt::format("oadev: {} tau value(s) from {} dropped: above the largest tau {} (m <= n/4 for "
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

Expected<std::vector<std::optional<ChannelValidation>>> ValidateRecordingStreamed(
    const RecordingInfo& recording, const std::vector<std::optional<NoiseModel>>& models,
    const StreamedAnalysis& analysis, const AnalysisOptions& options, const StreamPlan& plan,
    const ProgressNote& note) {
  const std::vector<ChannelIndex> channels = Channels(recording);
  struct State {
    bool active = false;
    double fs = 0.0;
    long long kept = 0;
    std::optional<ChannelFeed> feed;
    KalmanBiasModel model;
    std::optional<BiasFilter> filter;
    std::optional<OverlappingAllanStream> corrected;
    std::optional<OverlappingAllanStream> innovations;
    std::optional<LaggedSumsStream> lagged;
    long long skip = 0;
    long long seen = 0;
    std::vector<double> corr, nu, bias, var, truth_piece;
    bool with_truth = false;
    double truth_bias = 0.0;
    std::deque<double> truth_pending;
    TruthAccumulator truth;
    std::optional<Error> error;
  };
  std::vector<State> states(channels.size());
  const ChannelValidationOptions vo = StandardValidationOptions(1, false);

  // The simulated truth of each signal, read beside it (uncut records only).
  std::vector<std::optional<RecordingInfo>> truth_info(recording.signals.size());
  std::vector<std::optional<RecordingBlockReader>> truth_reader(recording.signals.size());
  if (options.cuts.empty() && RecordingHasTruth(recording.path)) {
    for (std::size_t si = 0; si < recording.signals.size(); ++si) {
      const SignalInfo& s = recording.signals[si];
      RecordingOptions ro;
      ro.datasets = {"/truth/" + s.name + "_bias"};
      ro.rate_hz = s.sample_rate_hz;
      ro.check_timestamps = false;
      auto info = InspectRecording(recording.path, ro);
      if (!info || info->signals[0].samples != s.samples || info->signals[0].axis_count() != s.axis_count()) continue;
      truth_info[si] = std::move(*info);
      auto reader = RecordingBlockReader::Open(*truth_info[si]);
      if (!reader) return std::unexpected(reader.error());
      truth_reader[si] = std::move(*reader);
    }
  }

  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!models[c]) continue;
    const SignalInfo& s = *channels[c].signal;
    State& st = states[c];
    st.active = true;
    st.fs = s.sample_rate_hz;
    st.kept = analysis.channels[c].samples;
    KalmanModelOptions mo = vo.model;
    mo.sample_rate_hz = st.fs;
    mo.record_duration_s = static_cast<double>(st.kept) / st.fs;
    auto model = BuildKalmanBiasModel(*models[c], mo);
    if (!model) return std::unexpected(model.error().WithContext(recording.path + ": " + analysis.channels[c].name));
    st.model = *model;
    auto filter = BiasFilter::Create(st.model);
    if (!filter) return std::unexpected(filter.error());
    st.filter.emplace(std::move(*filter));
    st.skip = st.model.diffuse_count();
    st.corrected.emplace(st.kept, OctaveFactors(st.kept, plan.exact_limit, plan.stride), plan.exact_limit, plan.stride,
                         plan.block);
    st.innovations.emplace(st.kept - st.skip, OctaveFactors(st.kept - st.skip, plan.exact_limit, plan.stride),
                           plan.exact_limit, plan.stride, plan.block);
    st.lagged.emplace(VerdictLags(vo.validation.whiteness));
    st.feed.emplace(MergedCuts(options.cuts, st.fs, s.samples), st.kept, plan.head);
    const auto si = static_cast<std::size_t>(channels[c].signal - recording.signals.data());
    st.with_truth = truth_reader[si].has_value();
    if (st.with_truth) {
      auto bias = TruthConstantBias(recording.path, analysis.channels[c].name);
      if (!bias) return std::unexpected(bias.error());
      st.truth_bias = *bias;
    }
  }

  auto fixed = [&](std::size_t c) {
    return [&, c](std::span<double>) { return analysis.cleaning[c]; };
  };
  auto run_piece = [&](State& st) {
    return [&st](std::span<double> piece, long long) {
      if (st.error) return;
      const std::size_t len = piece.size();
      st.corr.resize(len);
      st.nu.resize(len);
      BiasFilterOutputs o;
      o.corrected = st.corr;
      o.normalized_innovation = st.nu;
      if (st.with_truth) {
        st.bias.resize(len);
        st.var.resize(len);
        o.bias = st.bias;
        o.bias_variance = st.var;
      }
      if (auto ok = st.filter->Process(piece, o); !ok) {
        st.error = ok.error();
        return;
      }
      st.corrected->Add(st.corr);
      // The first innovations carry the diffuse prior: left out, as in memory.
      const auto drop = static_cast<std::size_t>(std::clamp<long long>(st.skip - st.seen, 0, static_cast<long long>(len)));
      const std::span<const double> nu = std::span<const double>(st.nu).subspan(drop);
      st.innovations->Add(nu);
      st.lagged->Add(nu);
      if (st.with_truth) {
        st.truth_piece.resize(len);
        for (std::size_t k = 0; k < len; ++k) {
          st.truth_piece[k] = st.truth_pending.front() + st.truth_bias;
          st.truth_pending.pop_front();
        }
        if (auto ok = st.truth.Add(st.bias, st.var, st.truth_piece); !ok) st.error = ok.error();
      }
      st.seen += static_cast<long long>(len);
    };
  };
  auto ignore = [](std::span<double>, long long) {};
  // A slot holds each channel's rows, then each channel's truth rows (empty without truth).
  auto reader = RecordingBlockReader::Open(recording);
  if (!reader) return std::unexpected(reader.error());
  const std::size_t n_channels = channels.size();
  std::vector<std::vector<double>> file_rows, truth_rows;
  auto read = [&](long long first, std::vector<std::vector<double>>& rows) -> Status {
    if (auto ok = reader->Read(first, plan.block, file_rows); !ok) return ok;
    rows.resize(2 * n_channels);
    for (std::size_t c = 0; c < n_channels; ++c) rows[c].swap(file_rows[c]);
    std::size_t channel = 0;
    for (std::size_t si = 0; si < recording.signals.size(); ++si) {
      const auto k = static_cast<std::size_t>(recording.signals[si].axis_count());
      if (truth_reader[si]) {
        if (auto ok = truth_reader[si]->Read(first, plan.block, truth_rows); !ok) return ok;
        for (std::size_t a = 0; a < k; ++a) rows[n_channels + channel + a].swap(truth_rows[a]);
      }
      channel += k;
    }
    return {};
  };
  auto status = StreamBlocks(
      LongestSignal(recording), n_channels, plan, note, "stream validate", read,
      [&](std::size_t c, long long block, long long first, std::vector<std::vector<double>>& rows) -> Status {
        State& st = states[c];
        if (!st.active) return {};
        if (st.with_truth) {
          const std::vector<double>& t = rows[n_channels + c];
          st.truth_pending.insert(st.truth_pending.end(), t.begin(), t.end());
        }
        st.feed->Add(rows[c], first, block, fixed(c), ignore, run_piece(st));
        if (st.error) return std::unexpected(*st.error);
        return {};
      });
  if (!status) return std::unexpected(status.error());

  std::vector<std::optional<ChannelValidation>> out(channels.size());
  for (std::size_t c = 0; c < channels.size(); ++c) {
    State& st = states[c];
    if (!st.active) continue;
    const std::string where = recording.path + ": " + analysis.channels[c].name;
    st.feed->Finish(fixed(c), ignore, run_piece(st));
    if (st.error) return std::unexpected(st.error->WithContext(where));
    ChannelValidation v;
    v.samples = st.kept;
    v.final_bias = (st.model.H * st.filter->state())(0);
    v.final_bias_std =
        std::sqrt(std::max(0.0, (st.model.H * st.filter->covariance() * st.model.H.transpose())(0, 0)));
    auto steady = SolveSteadyState(st.model);
    if (!steady) return std::unexpected(steady.error().WithContext(where));
    std::optional<TruthComparison> truth;
    if (st.with_truth) {
      auto t = st.truth.Finish(st.model.dt_s, steady->time_constant_s, vo.validation.display_confidence);
      if (!t) return std::unexpected(t.error().WithContext(where));
      truth = *t;
    }
    const AllanOptions allan;  // OADEV, octave taus, with EDF and intervals (StandardValidationAllan)
    auto corrected = AllanCurveFromStream(*st.corrected, st.fs, allan);
    if (!corrected) return std::unexpected(corrected.error().WithContext(where + ": ADEV of the corrected signal"));
    auto innovations = AllanCurveFromStream(*st.innovations, st.fs, allan);
    if (!innovations)
      return std::unexpected(innovations.error().WithContext(where + ": ADEV of the normalised innovations"));
    auto judged = JudgeFilterRun(st.model, st.lagged->Finish(), *corrected, *innovations, truth, vo.validation);
    if (!judged) return std::unexpected(judged.error().WithContext(where));
    v.result = *std::move(judged);
    v.corrected_adev = *std::move(corrected);
    v.innovation_adev = *std::move(innovations);
    v.model = st.model;
    out[c] = std::move(v);
  }
  return out;
}

}  // namespace sn
