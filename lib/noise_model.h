// The noise-model vocabulary shared by the simulator, the fitters, the Kalman
// estimator and the writers (contract.md section 3). Values are in the signal's
// own units and seconds; only the report converts to conventional units.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sn {

/// A fitted or given value with its standard error (NaN when the source gives none).
struct Parameter {
  double value = 0.0;
  double stderr_ = std::numeric_limits<double>::quiet_NaN();
  [[nodiscard]] bool has_stderr() const { return std::isfinite(stderr_); }
};

/// First-order Gauss-Markov term (noise-models.md section 1):
/// db/dt = -b/T + sqrt(2 sigma^2 / T) w(t); sigma^2 is the *stationary* variance.
struct GaussMarkovTerm {
  Parameter sigma;               ///< stationary std [units]
  Parameter correlation_time_s;  ///< T [s]
  /// false when the record cannot separate sigma from T (T beyond ~L/3: random-walk
  /// like; or T of a few samples: white-like). Only the equivalent is then meaningful.
  bool identifiable = true;
  /// Driving intensity q = 2 sigma^2 / T [units^2/s]; also the random-walk
  /// equivalent K^2 for tau << T (noise-models.md section 2.1).
  [[nodiscard]] double DrivingPsd() const {
    return 2.0 * sigma.value * sigma.value / correlation_time_s.value;
  }
};

/// One channel's composite model; a term is present only if it is part of the model.
struct NoiseModel {
  std::optional<Parameter> quantization;      ///< Q [units*s]; AV = 3 Q^2 / tau^2
  std::optional<Parameter> white;             ///< N [units/sqrt(Hz)]; AV = N^2 / tau
  std::optional<Parameter> bias_instability;  ///< B [units]; AV floor (2 ln2/pi) B^2
  std::vector<GaussMarkovTerm> gauss_markov;  ///< any number of GM terms
  std::optional<Parameter> random_walk;       ///< K [units/sqrt(s)]; AV = K^2 tau / 3
  std::optional<Parameter> rate_ramp;         ///< R [units/s]; AV = R^2 tau^2 / 2
  Parameter bias;                             ///< constant (turn-on) bias [units]; not a noise term

  [[nodiscard]] bool HasAnyNoiseTerm() const {
    return quantization || white || bias_instability || !gauss_markov.empty() || random_walk ||
           rate_ramp;
  }
};

}  // namespace sn
