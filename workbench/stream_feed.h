// The pieces both streamed passes share (streamed_analysis.cc and
// streamed_validation.cc): the plan's constants, the cuts, the factor grid, one
// channel's feed of kept and cleaned samples, and the block loop with its reader
// thread. Internal to the streaming of workbench/streamed_channels.h.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "analyzers/sample_screening.h"
#include "analyzers/tau_grid.h"
#include "lib/error.h"
#include "lib/recording.h"
#include "workbench/channel_analysis.h"
#include "workbench/progress_note.h"
#include "workbench/streamed_channels.h"

namespace sn::stream_detail {

using Clock = std::chrono::steady_clock;
inline constexpr long long kHeadSamples = 1LL << 20;  // as ScreenChannel's resolution sample
inline constexpr long long kMinBlock = 1LL << 12;
inline constexpr long long kMaxBlock = 1LL << 22;
inline constexpr long long kMaxExact = 1LL << 20;

long long PowerOfTwoAtMost(double v);

long long LongestSignal(const RecordingInfo& recording);

/// The cut intervals [i0, i1) of AnalyzeChannel, merged.
std::vector<std::pair<long long, long long>> MergedCuts(const std::vector<std::pair<double, double>>& cuts, double fs,
                                                        long long n);

long long KeptSamples(const std::vector<std::pair<long long, long long>>& cuts, long long n);

/// The OADEV factors of a streamed record: the grid of the kept samples, the
/// factors above the exact limit moved to the nearest multiple of the stride.
TauGrid StreamFactors(const AnalysisOptions& options, long long n, long long exact_limit, long long stride);

std::vector<long long> OctaveFactors(long long n, long long exact_limit, long long stride);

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

std::vector<ChannelIndex> Channels(const RecordingInfo& recording);

std::string Seconds(double s);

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
                                               std::vector<std::vector<double>>& rows)>& work);

}  // namespace sn::stream_detail
