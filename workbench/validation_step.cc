#include "workbench/validation_step.h"

#include "analyzers/allan_deviation.h"
#include "workbench/truth.h"

namespace sn {

ChannelValidationOptions StandardValidationOptions(int threads, bool smoother, double truth_constant_bias) {
  ChannelValidationOptions options;
  options.smoother = smoother;
  options.truth_constant_bias = truth_constant_bias;
  options.validation.whiteness.threads = threads;
  return options;
}

AllanFunction StandardValidationAllan(int threads) {
  AllanOptions allan;  // OADEV, octave taus, with EDF and intervals
  allan.threads = threads;
  return [allan](std::span<const double> x, double fs, SampleBuffer* phase) {
    return ComputeAllanCurve(x, fs, allan, nullptr, phase);
  };
}

Expected<ChannelValidation> ValidateOneChannel(const RecordingInfo& recording, const ChannelRef& ref,
                                               const NoiseModel& model, WorkerBuffers& buffers, bool smoother) {
  auto truth = ReadChannelTruth(recording, *ref.signal, ref.axis, buffers.truth);
  if (!truth) return std::unexpected(truth.error());
  const ChannelValidationOptions options = StandardValidationOptions(buffers.threads, smoother, truth->constant_bias);
  const AllanFunction adev = StandardValidationAllan(buffers.threads);
  std::span<const double> truth_span;
  // A cut record (--skip-start, --exclude) no longer lines up with its truth.
  if (truth->present && buffers.truth.size() == buffers.samples.size()) truth_span = buffers.truth.span();
  // The last stage that needs the samples: without the smoother, validate in
  // the samples' buffer and the scratch only (memory: 2 n-sample buffers, not 4).
  if (!smoother)
    return ValidateChannelConsuming(buffers.samples.span(), ref.signal->sample_rate_hz, model, adev, options,
                                    truth_span, buffers.scratch);
  return ValidateChannel(buffers.samples.span(), ref.signal->sample_rate_hz, model, adev, options, truth_span,
                         &buffers.validation);
}

}  // namespace sn
