// Seeded, chunked simulation of one channel of a composite noise model.
//
// Terms (docs/theory.md, Conventions): white, quantization (white angle error,
// differenced), any number of first-order Gauss-Markov terms with the exact
// discretisation of seed eq. (1), rate random walk, bias instability as a 1/f
// process, constant bias and a deterministic rate ramp. The stream is
// reproducible bit for bit for the same model, rate, seed and version, and
// independent of the chunk sizes the caller asks for.
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

struct SimulatorOptions {
  double sample_rate_hz = 100.0;   ///< fs [Hz]
  std::uint64_t seed = 1;          ///< one stream per (seed, stream_index)
  std::uint64_t stream_index = 0;  ///< distinguishes channels of one recording
  /// Longest correlation time [s] of the 1/f (bias instability) synthesis: the
  /// PSD is 1/f down to about 1/(2 pi * this) and flat below. Set it to the record
  /// length or longer for a flat Allan floor over the whole record.
  double flicker_max_time_s = 1.0e6;
  [[nodiscard]] Status Validate() const;
};

class ChannelSimulator {
 public:
  /// Fails (input error) on a model term with a non-positive or non-finite parameter.
  static Expected<ChannelSimulator> Create(const NoiseModel& model, const SimulatorOptions& options);
  ChannelSimulator(ChannelSimulator&&) noexcept;
  ChannelSimulator& operator=(ChannelSimulator&&) noexcept;
  ~ChannelSimulator();

  /// Writes the next out.size() samples [units]. When `bias_variation` is not
  /// empty (same size as out), it receives the sum of the GM, random-walk and
  /// flicker states: the slowly varying bias a Kalman filter estimates
  /// (excluding the constant bias and the ramp).
  void Generate(std::span<double> out, std::span<double> bias_variation = {});

 private:
  struct State;
  explicit ChannelSimulator(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace sn
