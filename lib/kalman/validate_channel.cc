#include "lib/kalman/validate_channel.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "lib/interrupt.h"
#include "lib/kalman/bias_filter.h"

namespace sn {

namespace {

// Where the filter's outputs go and which phase buffer each ADEV uses. In the
// consuming layout `innovations` aliases the samples (the filter reads y_k
// before it writes nu_k) and the corrected signal's phase is built in place.
struct ValidationBuffers {
  std::span<double> corrected;
  std::span<double> innovations;
  SampleBuffer* corrected_phase = nullptr;
  SampleBuffer* innovation_phase = nullptr;
};

Expected<ChannelValidation> Validate(std::span<const double> y, double sample_rate_hz, const NoiseModel& noise_model,
                                     const AllanFunction& allan, const ChannelValidationOptions& options,
                                     std::span<const double> truth, const ValidationBuffers& buffers) {
  const std::size_t n = y.size();
  KalmanModelOptions mo = options.model;
  mo.sample_rate_hz = sample_rate_hz;
  mo.record_duration_s = static_cast<double>(n) / sample_rate_hz;
  auto model = BuildKalmanBiasModel(noise_model, mo);
  if (!model) return std::unexpected(model.error());
  auto filter = BiasFilter::Create(*model);
  if (!filter) return std::unexpected(filter.error());

  ChannelValidation out;
  out.samples = static_cast<long long>(n);
  const std::size_t chunk = std::min(n, std::max<std::size_t>(options.chunk_samples, 1024));
  std::vector<double> bias_chunk, var_chunk, truth_chunk;
  TruthAccumulator acc;
  const bool with_truth = !truth.empty();
  if (with_truth) {
    bias_chunk.resize(chunk);
    var_chunk.resize(chunk);
    truth_chunk.resize(chunk);
  }
  for (std::size_t start = 0; start < n; start += chunk) {
    ThrowIfInterrupted();
    const std::size_t len = std::min(chunk, n - start);
    BiasFilterOutputs o;
    o.corrected = buffers.corrected.subspan(start, len);
    o.normalized_innovation = buffers.innovations.subspan(start, len);
    if (with_truth) {
      o.bias = std::span<double>(bias_chunk).first(len);
      o.bias_variance = std::span<double>(var_chunk).first(len);
    }
    if (auto ok = filter->Process(y.subspan(start, len), o); !ok) return std::unexpected(ok.error());
    if (with_truth) {
      for (std::size_t k = 0; k < len; ++k) truth_chunk[k] = truth[start + k] + options.truth_constant_bias;
      if (auto ok = acc.Add(o.bias, o.bias_variance, std::span<const double>(truth_chunk).first(len)); !ok)
        return std::unexpected(ok.error());
    }
  }
  // From the filter's state, not y - corrected: y may hold the innovations by now.
  out.final_bias = (model->H * filter->state())(0);
  out.final_bias_std = std::sqrt(std::max(0.0, (model->H * filter->covariance() * model->H.transpose())(0, 0)));

  auto steady = SolveSteadyState(*model);
  if (!steady) return std::unexpected(steady.error());
  std::optional<TruthComparison> truth_result;
  if (with_truth) {
    auto t = acc.Finish(model->dt_s, steady->time_constant_s, options.validation.display_confidence);
    if (!t) return std::unexpected(t.error());
    truth_result = *t;
  }

  // The first innovations carry the diffuse prior (nu ~ 0 with S ~ huge): leave them out.
  const auto skip = static_cast<std::size_t>(model->diffuse_count());
  const std::span<const double> nu_used = std::span<const double>(buffers.innovations).subspan(skip);
  auto corrected_curve = allan(buffers.corrected, sample_rate_hz, buffers.corrected_phase);
  if (!corrected_curve) return std::unexpected(corrected_curve.error().WithContext("ADEV of the corrected signal"));
  auto innovation_curve = allan(nu_used, sample_rate_hz, buffers.innovation_phase);
  if (!innovation_curve)
    return std::unexpected(innovation_curve.error().WithContext("ADEV of the normalised innovations"));
  auto judged = JudgeFilterRun(*model, nu_used, *corrected_curve, *innovation_curve, truth_result, options.validation);
  if (!judged) return std::unexpected(judged.error());
  out.result = *std::move(judged);
  out.corrected_adev = *std::move(corrected_curve);
  out.innovation_adev = *std::move(innovation_curve);

  if (options.smoother) {
    std::vector<double> smoothed(n), smoothed_var(with_truth ? n : 0);
    SmootherOutputs so;
    so.bias = smoothed;
    so.bias_variance = smoothed_var;
    if (auto ok = SmoothBias(*model, y, so); !ok) return std::unexpected(ok.error().WithContext("smoother"));
    if (with_truth) {
      TruthAccumulator sacc;
      for (std::size_t start = 0; start < n; start += chunk) {
        ThrowIfInterrupted();
        const std::size_t len = std::min(chunk, n - start);
        truth_chunk.resize(std::max(truth_chunk.size(), len));
        for (std::size_t k = 0; k < len; ++k) truth_chunk[k] = truth[start + k] + options.truth_constant_bias;
        if (auto ok = sacc.Add(std::span<const double>(smoothed).subspan(start, len),
                               std::span<const double>(smoothed_var).subspan(start, len),
                               std::span<const double>(truth_chunk).first(len));
            !ok)
          return std::unexpected(ok.error());
      }
      auto t = sacc.Finish(model->dt_s, steady->time_constant_s, options.validation.display_confidence);
      if (!t) return std::unexpected(t.error());
      out.smoothed_truth = *t;
    }
    if (options.keep_smoothed_bias) out.smoothed_bias = std::move(smoothed);
  }
  if (options.keep_corrected) out.corrected.assign(buffers.corrected.begin(), buffers.corrected.end());
  out.model = *std::move(model);
  return out;
}

Status CheckInputs(std::size_t n, std::size_t truth_size, const AllanFunction& allan) {
  if (n < 100) return InputError("validate: " + std::to_string(n) + " samples; need at least 100");
  if (truth_size != 0 && truth_size != n)
    return InputError("validate: truth has " + std::to_string(truth_size) + " samples, the signal " +
                      std::to_string(n));
  if (!allan) return UsageError("validate: no Allan deviation function given");
  return {};
}

}  // namespace

Expected<ChannelValidation> ValidateChannel(std::span<const double> y, double sample_rate_hz,
                                            const NoiseModel& noise_model, const AllanFunction& allan,
                                            const ChannelValidationOptions& options, std::span<const double> truth,
                                            ValidationWorkspace* workspace) {
  if (auto ok = CheckInputs(y.size(), truth.size(), allan); !ok) return std::unexpected(ok.error());
  ValidationWorkspace local;
  ValidationWorkspace& ws = workspace != nullptr ? *workspace : local;
  ws.corrected.Resize(y.size());
  ws.innovations.Resize(y.size());
  return Validate(y, sample_rate_hz, noise_model, allan, options, truth,
                  {ws.corrected.span(), ws.innovations.span(), &ws.phase, &ws.phase});
}

Expected<ChannelValidation> ValidateChannelConsuming(std::span<double> y, double sample_rate_hz,
                                                     const NoiseModel& noise_model, const AllanFunction& allan,
                                                     const ChannelValidationOptions& options,
                                                     std::span<const double> truth, SampleBuffer& scratch) {
  if (auto ok = CheckInputs(y.size(), truth.size(), allan); !ok) return std::unexpected(ok.error());
  if (options.smoother || options.keep_corrected)
    return UsageError("validate: the smoother and keep_corrected need the samples kept (use ValidateChannel)");
  scratch.Resize(y.size() + 1);  // room for the corrected signal's phase in place
  scratch.Resize(y.size());
  return Validate(y, sample_rate_hz, noise_model, allan, options, truth, {scratch.span(), y, &scratch, &scratch});
}

}  // namespace sn
