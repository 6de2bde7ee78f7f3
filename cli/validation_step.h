// The validation stage for one channel already in memory: truth (if the
// recording is simulated), the filter, the Allan curves it needs and the verdict.
// Shared by `validate` and `run`.
#pragma once

#include "cli/channel_runner.h"
#include "lib/kalman/validate_channel.h"

namespace sn::cli {

/// buffers.samples holds the channel and is CONSUMED (overwritten by the
/// innovations) unless `smoother`; buffers.scratch and buffers.truth are reused.
Expected<ChannelValidation> ValidateOneChannel(const RecordingInfo& recording, const ChannelRef& ref,
                                               const NoiseModel& model, WorkerBuffers& buffers, bool smoother);

}  // namespace sn::cli
