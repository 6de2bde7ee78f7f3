// Simulated recordings carry their truth (docs/formats.md, Recordings): the bias
// variation per signal in /truth/<signal>_bias and the model as JSON in the
// /truth attribute `model`. Used to check the filter against what was simulated.
#pragma once

#include <optional>
#include <string>

#include "lib/recording.h"

namespace sn {

struct ChannelTruth {
  bool present = false;
  double constant_bias = 0.0;  ///< the simulated constant bias of the channel [units]
};

/// True when the recording carries a simulated truth (/truth with its model).
bool RecordingHasTruth(const std::string& path);

/// Reads the truth of one channel into `out` when the recording has one.
Expected<ChannelTruth> ReadChannelTruth(const RecordingInfo& recording, const SignalInfo& signal, int axis,
                                        SampleBuffer& out);

/// The simulated constant bias of a channel (/truth attribute `model`), which
/// /truth's bias variation leaves out; 0 without a truth model.
Expected<double> TruthConstantBias(const std::string& recording_path, const std::string& channel_name);

}  // namespace sn
