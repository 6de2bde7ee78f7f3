// Reads the signals of a recording block by block, every axis of every signal
// in one hyperslab per signal: the reader of a record whose channels do not fit
// in memory (docs/streaming.md). A block costs one read of the file's rows, so
// one pass over the file reads it once, whatever the number of channels.
#pragma once

#include <memory>
#include <vector>

#include "lib/error.h"
#include "lib/recording.h"

namespace sn {

class RecordingBlockReader {
 public:
  /// Opens the file of `recording` (InspectRecording's result) for block reads.
  static Expected<RecordingBlockReader> Open(const RecordingInfo& recording);
  RecordingBlockReader();
  ~RecordingBlockReader();
  RecordingBlockReader(RecordingBlockReader&&) noexcept;
  RecordingBlockReader& operator=(RecordingBlockReader&&) noexcept;

  /// Channels in file order (signal by signal, axis by axis).
  [[nodiscard]] int channels() const;
  /// Any one thread at a time may read.
  /// Rows [first, first + count) of every signal, clipped to each signal's own
  /// length, into out[channel] (resized), as float64 with offset + scale_factor
  /// * count. Input error naming the file, the dataset, the axis and the index
  /// of the first NaN or Inf sample, or of a failed read (checksum, truncation).
  Status Read(long long first, long long count, std::vector<std::vector<double>>& out);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace sn
