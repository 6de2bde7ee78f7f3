#include "workbench/truth.h"

#include <nlohmann/json.hpp>

namespace sn {

bool RecordingHasTruth(const std::string& path) { return ReadStringAttribute(path, "/truth", "model").has_value(); }

Expected<ChannelTruth> ReadChannelTruth(const RecordingInfo& recording, const SignalInfo& signal, int axis,
                                        SampleBuffer& out) {
  ChannelTruth truth;
  const std::string path = "/truth/" + signal.name + "_bias";
  RecordingOptions options;
  options.datasets = {path};
  options.rate_hz = signal.sample_rate_hz;
  options.check_timestamps = false;
  auto info = InspectRecording(recording.path, options);
  if (!info) return truth;  // no truth: an ordinary recording
  const SignalInfo& t = info->signals[0];
  if (t.samples != signal.samples || t.axis_count() != signal.axis_count()) return truth;
  if (auto ok = ReadFiniteChannel(*info, t, axis, out); !ok) return std::unexpected(ok.error());
  truth.present = true;
  auto bias = TruthConstantBias(recording.path, signal.ChannelName(axis));
  if (!bias) return std::unexpected(bias.error());
  truth.constant_bias = *bias;
  return truth;
}

Expected<double> TruthConstantBias(const std::string& recording_path, const std::string& channel_name) {
  auto model = ReadStringAttribute(recording_path, "/truth", "model");
  if (!model) return 0.0;
  try {
    const auto j = nlohmann::json::parse(*model);
    if (j.contains("channels") && j["channels"].contains(channel_name) && j["channels"][channel_name].contains("bias"))
      return j["channels"][channel_name]["bias"].value("value", 0.0);
  } catch (const nlohmann::json::exception&) {
    return InputError(recording_path + ": /truth attribute 'model' is not valid JSON");
  }
  return 0.0;
}

}  // namespace sn
