#include "cli/validation_step.h"

#include "analyzers/allan_deviation.h"
#include "cli/truth.h"

namespace sn::cli {

Expected<ChannelValidation> ValidateOneChannel(const RecordingInfo& recording, const ChannelRef& ref,
                                               const NoiseModel& model, WorkerBuffers& buffers, bool smoother) {
  auto truth = ReadChannelTruth(recording, *ref.signal, ref.axis, buffers.truth);
  if (!truth) return std::unexpected(truth.error());
  ChannelValidationOptions options;
  options.smoother = smoother;
  options.truth_constant_bias = truth->constant_bias;
  AllanOptions allan;  // OADEV, octave taus, with EDF and intervals
  const AllanFunction adev = [&](std::span<const double> x, double fs) {
    return ComputeAllanCurve(x, fs, allan, nullptr, &buffers.scratch);
  };
  std::span<const double> truth_span;
  if (truth->present) truth_span = buffers.truth.span();
  return ValidateChannel(buffers.samples.span(), ref.signal->sample_rate_hz, model, adev, options, truth_span,
                         &buffers.validation);
}

}  // namespace sn::cli
