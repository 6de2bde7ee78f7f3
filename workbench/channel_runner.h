// Runs a function over every channel of a recording, reading each channel once
// into a buffer from a small pool (one per worker: memory is bounded by --jobs,
// not by the number of channels), in parallel, and collects the results in
// channel order. The first error wins and is returned.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <mutex>
#include <new>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lib/error.h"
#include "lib/kalman/validate_channel.h"
#include "lib/parallel.h"
#include "lib/recording.h"
#include "lib/sample_buffer.h"

namespace sn {

struct ChannelRef {
  const SignalInfo* signal = nullptr;
  int axis = 0;
  [[nodiscard]] std::string name() const { return signal->ChannelName(axis); }
};

/// Every (signal, axis) of the recording, in file order.
inline std::vector<ChannelRef> ListChannels(const RecordingInfo& recording) {
  std::vector<ChannelRef> out;
  for (const SignalInfo& s : recording.signals)
    for (int a = 0; a < s.axis_count(); ++a) out.push_back({&s, a});
  return out;
}

/// Per worker: the channel's samples, a scratch buffer, (simulated records)
/// the truth and the validation's buffers, all reused from channel to channel;
/// and the threads the worker may use inside a channel.
struct WorkerBuffers {
  SampleBuffer samples;
  SampleBuffer scratch;
  SampleBuffer truth;
  ValidationWorkspace validation;  ///< only with --smoother (the lean validation needs none)
  int threads = 1;
};

/// Channels at once, and threads inside each channel.
struct ChannelPlan {
  int workers = 1;
  int threads_per_channel = 1;
  double bytes_per_channel = 0.0;   ///< the estimate the plan used
  double memory_limit_bytes = 0.0;  ///< --max-memory
};

/// As many channels at once as `jobs` allows and `memory_limit_bytes` holds,
/// at least one; the jobs left over split each channel's long passes (the
/// Allan walk, Welch segments, the whiteness products). A channel holds two
/// n-sample buffers (samples + one scratch: the phase is built in place and the
/// validation consumes the samples), three with a simulated record's truth.
inline ChannelPlan PlanChannels(const RecordingInfo& recording, int jobs, double memory_limit_bytes, bool has_truth) {
  long long longest = 0;
  for (const SignalInfo& s : recording.signals) longest = std::max(longest, s.samples);
  const int channels = static_cast<int>(ListChannels(recording).size());
  ChannelPlan plan;
  plan.bytes_per_channel = (has_truth ? 3.0 : 2.0) * 8.0 * static_cast<double>(longest + 1);
  plan.memory_limit_bytes = memory_limit_bytes;
  const double fit = std::floor(memory_limit_bytes / std::max(plan.bytes_per_channel, 1.0));
  plan.workers = std::max(1, std::min({jobs, channels, static_cast<int>(std::min(fit, 1e6))}));
  plan.threads_per_channel = std::max(1, jobs / plan.workers);
  return plan;
}

template <typename Result>
Expected<std::vector<Result>> ForEachChannel(
    const RecordingInfo& recording, const ChannelPlan& plan,
    const std::function<Expected<Result>(const ChannelRef&, WorkerBuffers&)>& work) {
  const std::vector<ChannelRef> channels = ListChannels(recording);
  // Whole channels are held in memory: refuse one that does not fit before
  // reading anything, with the numbers.
  if (plan.memory_limit_bytes > 0.0 && plan.bytes_per_channel > plan.memory_limit_bytes)
    return InputError(
        fmt::format("{}: one channel needs {:.3g} GB of buffers, more than --max-memory {:.3g} GB "
                    "(raise --max-memory if the machine has it)",
                    recording.path, plan.bytes_per_channel / 1e9, plan.memory_limit_bytes / 1e9));
  const int workers = std::max(1, std::min<int>(plan.workers, static_cast<int>(channels.size())));
  std::vector<WorkerBuffers> pool(static_cast<std::size_t>(workers));
  for (WorkerBuffers& b : pool) b.threads = std::max(1, plan.threads_per_channel);
  std::vector<int> free_slots;
  for (int i = 0; i < workers; ++i) free_slots.push_back(i);
  std::mutex mutex;
  std::vector<std::optional<Result>> results(channels.size());
  std::optional<Error> first_error;
  ParallelFor(channels.size(), workers, [&](std::size_t i) {
    int slot = 0;
    {
      std::lock_guard lock(mutex);
      if (first_error) return;
      slot = free_slots.back();
      free_slots.pop_back();
    }
    WorkerBuffers& buffers = pool[static_cast<std::size_t>(slot)];
    Expected<Result> result = [&]() -> Expected<Result> {
      // An allocation that fails on a worker thread (a memory limit such as
      // ulimit -v below what --max-memory promised) becomes this channel's error.
      try {
        if (auto ok = ReadFiniteChannel(recording, *channels[i].signal, channels[i].axis, buffers.samples); !ok)
          return std::unexpected(ok.error());
        return work(channels[i], buffers);
      } catch (const std::bad_alloc&) {
        return InputError(
            fmt::format("{}: {}: out of memory ({:.3g} GB per channel planned, {} at once; lower "
                        "--max-memory or --jobs)",
                        recording.path, channels[i].name(), plan.bytes_per_channel / 1e9, workers));
      }
    }();
    std::lock_guard lock(mutex);
    free_slots.push_back(slot);
    if (result) {
      results[i] = std::move(*result);
    } else if (!first_error) {
      first_error = result.error();
    }
  });
  if (first_error) return std::unexpected(*first_error);
  std::vector<Result> out;
  out.reserve(results.size());
  for (auto& r : results) out.push_back(std::move(*r));
  return out;
}

}  // namespace sn
