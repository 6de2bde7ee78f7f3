// `run --demo`: the seed paper's Table 1 sensor (Vaispacher, Breda, Ceskovic),
// simulated in-process into the run's staging folder, then run like any
// recording. docs/theory.md, "The seed paper's sensor (Table 1)".
#pragma once

#include <cstdint>

#include "lib/error.h"
#include "lib/output_folder.h"
#include "workbench/pipeline.h"

namespace sn {

/// The demo recording's name in OUTDIR (with --keep-recording).
inline constexpr const char* kDemoRecordingName = "table1_demo.h5";

struct DemoOptions {
  double duration_s = 200000.0;  ///< the paper's 2e5 s
  std::uint64_t seed = 1;
  bool keep_recording = false;  ///< publish the simulated recording into OUTDIR
  int jobs = 0;                 ///< simulation threads (0: all cores)
};

/// Simulates the Table 1 preset into `output`'s staging folder and points
/// `pipeline` at it (`pipeline.recording`, `pipeline.simulated_input`). The
/// caller lists kDemoRecordingName among the output names when it is kept.
/// Errors: those of the simulation (usage error for a duration the simulator
/// refuses; input error when the file cannot be written).
Status PrepareDemo(const DemoOptions& options, OutputFolder& output, PipelineOptions& pipeline);

}  // namespace sn
