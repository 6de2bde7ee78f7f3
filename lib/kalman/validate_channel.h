// One call that does what `sensornoise validate` needs for one channel:
// build the filter from the noise model, run it over the recording (in
// chunks), compute the Allan deviations of the corrected signal and of the
// normalised innovations through a caller-supplied function (the analyzers
// sit above lib/kalman), the consistency statistics, optionally the RTS
// smoother and the comparison with simulated truth, and the verdict.
#pragma once

#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/kalman/bias_model.h"
#include "lib/kalman/consistency.h"
#include "lib/kalman/verdict.h"
#include "lib/noise_model.h"
#include "lib/sample_buffer.h"

namespace sn {

/// Buffers ValidateChannel may reuse from call to call (a worker validating one
/// channel after another): no allocation, zeroing and page faults per channel.
struct ValidationWorkspace {
  SampleBuffer corrected;
  SampleBuffer innovations;
  SampleBuffer phase;
};

/// Overlapping ADEV of rate samples at sample_rate_hz, with a phase workspace
/// (which may hold the samples themselves: then the phase is built over them), e.g.
///   [&](std::span<const double> x, double fs, SampleBuffer* w) { return ComputeAllanCurve(x, fs, o, nullptr, w); }
using AllanFunction = std::function<Expected<AllanCurve>(std::span<const double>, double, SampleBuffer*)>;

struct ChannelValidationOptions {
  KalmanModelOptions model;  ///< sample_rate_hz and record_duration_s are filled in from the call
  ValidationOptions validation;
  bool smoother = false;            ///< also run the RTS smoother (memory: SmootherWorkspaceSize)
  bool keep_smoothed_bias = false;  ///< return the smoothed bias series (n doubles)
  bool keep_corrected = false;      ///< return y - b_hat (n doubles), e.g. for plots
  /// Added to `truth` before comparing: the simulation's constant bias (the
  /// /truth dataset holds only the bias VARIATION, docs/formats.md, Recordings).
  double truth_constant_bias = 0.0;
  std::size_t chunk_samples = std::size_t{1} << 20;  ///< filter chunk (bounds the scratch memory)
};

struct ChannelValidation {
  KalmanBiasModel model;  ///< what goes into params.yaml's kalman block
  long long samples = 0;
  double final_bias = 0.0;      ///< b_hat at the last sample [units]
  double final_bias_std = 0.0;  ///< sqrt(H P+ H^T) there
  AllanCurve corrected_adev;    ///< `allan_after` of results.json
  AllanCurve innovation_adev;
  ValidationResult result;                        ///< verdict, reasons and every statistic
  std::optional<TruthComparison> smoothed_truth;  ///< smoother vs truth (smoother && truth)
  std::vector<double> smoothed_bias;              ///< when keep_smoothed_bias
  std::vector<double> corrected;                  ///< when keep_corrected
};

/// Validates `model` on the rate samples y [units] at sample_rate_hz.
/// Memory: three n-sample buffers (corrected signal, normalised innovations,
/// phase; in `workspace` when given, else allocated) plus one chunk of scratch;
/// the smoother adds SmootherWorkspaceSize doubles.
/// `truth` (optional, y.size()): simulated bias variation.
/// Fails with the errors of BuildKalmanBiasModel, BiasFilter, the Allan
/// function (with context) and JudgeFilterRun; an input error when y is
/// shorter than 100 samples or truth has the wrong size.
Expected<ChannelValidation> ValidateChannel(std::span<const double> y, double sample_rate_hz, const NoiseModel& model,
                                            const AllanFunction& allan, const ChannelValidationOptions& options = {},
                                            std::span<const double> truth = {},
                                            ValidationWorkspace* workspace = nullptr);

/// The same validation in ONE n-sample buffer beyond the samples, for long
/// records: the filter writes the normalised innovations over `y` (the samples
/// are destroyed) and the corrected signal into `scratch`, whose ADEV phase is
/// then built in place; the innovations' ADEV uses `scratch` as its phase
/// buffer. Results equal ValidateChannel's. Usage error with options.smoother or
/// options.keep_corrected (they need the samples or a second buffer).
Expected<ChannelValidation> ValidateChannelConsuming(std::span<double> y, double sample_rate_hz,
                                                     const NoiseModel& model, const AllanFunction& allan,
                                                     const ChannelValidationOptions& options,
                                                     std::span<const double> truth, SampleBuffer& scratch);

}  // namespace sn
