// --jobs and --max-memory, shared by the commands that read whole channels
// (analyze, fit, validate, run): how many channels run at once and how many
// threads each gets (workbench/channel_runner.h PlanChannels).
#pragma once

#include <CLI/CLI.hpp>

#include "cli/flag_checks.h"
#include "lib/parallel.h"
#include "lib/recording.h"
#include "workbench/channel_runner.h"

namespace sn::cli {

struct ResourceFlags {
  int jobs = 0;                ///< threads in all (0: all cores)
  double max_memory_gb = 2.0;  ///< channel buffers at once [GB, 1e9 bytes]
  void Add(CLI::App& app) {
    app.add_option("--jobs", jobs,
                   "threads (default: all cores); channels run in parallel as far as "
                   "--max-memory allows, the rest of the threads work inside each channel")
        ->check(NonNegativeInteger());
    app.add_option("--max-memory", max_memory_gb,
                   "GB of channel buffers at once (16 bytes per sample and "
                   "channel; at least one channel is always held)")
        ->check(FiniteNumber(FlagBound::kPositive))
        ->capture_default_str();
  }
  [[nodiscard]] int Jobs() const { return jobs > 0 ? jobs : DefaultJobs(); }
  /// `has_truth`: the channels' simulated truth is read too (validate, run).
  [[nodiscard]] ChannelPlan Plan(const RecordingInfo& recording, bool has_truth = false) const {
    return PlanChannels(recording, Jobs(), max_memory_gb * 1e9, has_truth);
  }
};

}  // namespace sn::cli
