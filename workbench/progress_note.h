// Progress of the long jobs, handed to the caller as text: the libraries never
// print. The command line shows it on a terminal (cli/progress.h); the Python
// module drops it.
#pragma once

#include <chrono>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>

namespace sn {

/// One status line ("run gyro/x: fit"); empty: nobody listens.
using ProgressNote = std::function<void(const std::string&)>;

inline void Note(const ProgressNote& note, const std::string& text) {
  if (note) note(text);
}

/// Channels finished out of all, with the sample rate so far and the ETA of
/// the rest: one note per finished channel (thread-safe).
class ChannelProgress {
 public:
  ChannelProgress(std::string label, int channels, long long samples_per_channel, ProgressNote note)
      : label_(std::move(label)),
        channels_(channels),
        per_channel_(samples_per_channel),
        note_(std::move(note)),
        start_(std::chrono::steady_clock::now()) {}
  void Done(const std::string& channel, const std::string& what) {
    if (!note_) return;
    std::lock_guard lock(mutex_);
    ++done_;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = elapsed > 0 ? static_cast<double>(done_) * static_cast<double>(per_channel_) / elapsed : 0.0;
    const double eta = elapsed * static_cast<double>(channels_ - done_) / static_cast<double>(done_);
    char buf[256];
    std::snprintf(buf, sizeof buf, "%s %s: %s  [%d/%d channels, %.3g samples/s, %.0f s elapsed, ETA %.0f s]",
                  label_.c_str(), channel.c_str(), what.c_str(), done_, channels_, rate, elapsed, eta);
    note_(buf);
  }

 private:
  std::string label_;
  int channels_ = 0;
  long long per_channel_ = 0;
  ProgressNote note_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
  int done_ = 0;
};

}  // namespace sn
