// The validation stage for one channel already in memory: truth (if the
// recording is simulated), the filter, the Allan curves it needs and the verdict.
// Shared by `validate` and `run`.
#pragma once

#include "lib/kalman/validate_channel.h"
#include "workbench/channel_runner.h"

namespace sn {

/// The validation's settings everywhere (`validate`, `run`, the Python module):
/// `threads` inside the filter's whiteness products and the Allan walks.
ChannelValidationOptions StandardValidationOptions(int threads, bool smoother, double truth_constant_bias = 0.0);

/// The Allan curves of the validation: OADEV on octave taus with EDF and intervals.
AllanFunction StandardValidationAllan(int threads);

/// buffers.samples holds the channel and is CONSUMED (overwritten by the
/// innovations) unless `smoother`; buffers.scratch and buffers.truth are reused.
Expected<ChannelValidation> ValidateOneChannel(const RecordingInfo& recording, const ChannelRef& ref,
                                               const NoiseModel& model, WorkerBuffers& buffers, bool smoother);

}  // namespace sn
