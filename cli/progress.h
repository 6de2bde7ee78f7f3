// Progress on stderr, only when stderr is a terminal and --quiet is not given
// (docs/commands.md): never on stdout, never into files.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <mutex>
#include <string>

#include "workbench/progress_note.h"

namespace sn::cli {

class Progress {
 public:
  Progress(std::string label, long long total, bool enabled)
      : label_(std::move(label)),
        total_(total),
        enabled_(enabled && isatty(STDERR_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}
  void Advance(long long done_now) {
    done_ += done_now;
    if (!enabled_) return;
    const double elapsed = Seconds();
    if (elapsed - last_print_ < 0.2 && done_ < total_) return;
    last_print_ = elapsed;
    const double fraction = total_ > 0 ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
    const double rate = elapsed > 0 ? static_cast<double>(done_) / elapsed : 0.0;
    const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "\r%s: %5.1f %%  %.3g samples/s  ETA %.0f s   ", label_.c_str(), 100.0 * fraction, rate, eta);
    std::fflush(stderr);
  }
  void Finish() {
    if (enabled_) std::fprintf(stderr, "\r%s: done in %.1f s%40s\n", label_.c_str(), Seconds(), "");
  }
  /// A one-off status line ("fit gyro/x"), also only on a terminal.
  static void Note(bool enabled, const std::string& text) {
    if (enabled && isatty(STDERR_FILENO) == 1) std::fprintf(stderr, "%s\n", text.c_str());
  }

 private:
  double Seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  std::string label_;
  long long total_ = 0;
  long long done_ = 0;
  bool enabled_ = false;
  std::chrono::steady_clock::time_point start_;
  double last_print_ = -1.0;
};

/// Progress notes for the libraries (workbench/progress_note.h): printed
/// on stderr when `enabled` and stderr is a terminal.
inline ProgressNote TerminalNotes(bool enabled) {
  if (!enabled || isatty(STDERR_FILENO) != 1) return {};
  return [](const std::string& text) { std::fprintf(stderr, "%s\n", text.c_str()); };
}

}  // namespace sn::cli
