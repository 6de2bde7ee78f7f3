// Runs a function over every channel of a recording, reading each channel once
// into a buffer from a small pool (one per worker: memory is bounded by --jobs,
// not by the number of channels), in parallel, and collects the results in
// channel order. The first error wins and is returned.
#pragma once

#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "lib/error.h"
#include "lib/kalman/validate_channel.h"
#include "lib/parallel.h"
#include "lib/recording.h"
#include "lib/sample_buffer.h"

namespace sn::cli {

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
/// the truth and the validation's buffers, all reused from channel to channel.
struct WorkerBuffers {
  SampleBuffer samples;
  SampleBuffer scratch;
  SampleBuffer truth;
  ValidationWorkspace validation;
};

template <typename Result>
Expected<std::vector<Result>> ForEachChannel(
    const RecordingInfo& recording, int jobs,
    const std::function<Expected<Result>(const ChannelRef&, WorkerBuffers&)>& work) {
  const std::vector<ChannelRef> channels = ListChannels(recording);
  const int workers = std::max(1, std::min<int>(jobs, static_cast<int>(channels.size())));
  std::vector<WorkerBuffers> pool(static_cast<std::size_t>(workers));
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
      if (auto ok = ReadFiniteChannel(recording, *channels[i].signal, channels[i].axis, buffers.samples); !ok)
        return std::unexpected(ok.error());
      return work(channels[i], buffers);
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

}  // namespace sn::cli
