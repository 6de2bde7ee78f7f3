#include "workbench/stream_feed.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <new>
#include <semaphore>
#include <thread>

#include <fmt/format.h>

#include "lib/interrupt.h"

namespace sn::stream_detail {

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
  // An interruption (lib/interrupt.h) on any thread stops every thread, as an
  // error does, and is thrown again on the caller's thread after they join.
  std::atomic<bool> interrupted{false};
  InterruptScope* const scope = InterruptScope::Current();
  auto guarded = [&](const std::function<Status()>& f) {
    // An allocation that fails on a worker thread becomes the pass's error.
    try {
      if (auto ok = f(); !ok) fail(ok.error());
    } catch (const std::bad_alloc&) {
      fail(Error{ErrorCode::kInput, label + ": out of memory (lower --max-memory or --jobs)"});
    } catch (const Interruption&) {
      interrupted = true;
      fail(Error{ErrorCode::kInput, label + ": interrupted"});
    }
  };
  auto read_ahead = [&] {
    const InterruptScope::Adopt adopt(scope);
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
    const InterruptScope::Adopt adopt(scope);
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
  if (interrupted) throw Interruption{};
  if (error) return std::unexpected(*error);
  return {};
}

}  // namespace sn::stream_detail
