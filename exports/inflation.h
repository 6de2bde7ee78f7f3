// Principled inflation of what a consumer is given. A consumer (Kalibr,
// OpenVINS, VINS, PX4, ArduPilot: white N_eff + random walk K_eff; Gazebo:
// white + one GM) holds a simplified model, and the fitted model is itself
// uncertain and was chosen among close alternatives. The factor is the
// smallest a >= 1 such that the consumer model with a N_eff and a K_eff
// predicts an integrated-signal drift (lib/drift.h: a gyro's angle, an
// accelerometer's velocity and position) at least as large as that of
//   - the fitted model at its one-sided upper confidence bound, and
//   - every alternative the selection nearly chose, as fitted,
// at every horizon of [from, to]; and, for a consumer whose filter estimates
// the bias as a random walk, such that the filter's bias covariance a^2 K N
// bounds the bias error it actually makes under those models
// (BiasErrorVariance): its NEES stays at or below 1. Both parameters take the same factor: the
// filter's gain depends on their ratio only (the steady-state gain of a bias
// random walk in white noise is a function of K/N), so its estimate is kept
// and its covariance scaled by a^2: the inflation makes the filter honest
// without making it slower or faster.
//
// The fit's upper bound is the delta method on ln Var(t) over the log
// parameters: sd^2 = sum_i (d ln Var/d ln theta_i)^2 s_i^2, with
// s_i^2 = ln(1 + (stderr_i/theta_i)^2) (the log-normal of that relative
// error), independent parameters (params.yaml holds no correlations), and
// Var_up = Var exp(z sd), z = Phi^-1(confidence). A parameter without a
// standard error is taken at its value, and the result names it.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

struct InflationOptions {
  double horizon_from_s = 1.0;  ///< the shortest horizon the filter must be honest over [s]
  double horizon_to_s = 600.0;  ///< the longest [s]
  double confidence = 0.95;     ///< one-sided level of the fit-uncertainty bound
  int per_decade = 8;           ///< horizons per decade, log-spaced, both ends included
  /// A GM below this many sample periods is white to the consumer (the export's
  /// gm_random_walk_min_samples), so measurement noise, not bias, to its filter.
  double white_like_samples = 10.0;
  [[nodiscard]] Status Validate() const;
};

/// "FROM:TO" in seconds (e.g. "1:600"): usage error unless 0 < FROM < TO, both finite.
Status ParseHorizon(std::string_view text, InflationOptions& options);

struct Inflation {
  double factor = 1.0;                      ///< >= 1: the multiplier on the consumer's N_eff and K_eff
  double binding_horizon_s = 0.0;           ///< where the bound is tight (the first horizon when factor = 1)
  std::string binding_quantity;             ///< "angle", "velocity", "position"
  std::string binding;                      ///< what it bounds there: "the fitted model at its 95 % upper bound", ...
  std::vector<std::string> without_stderr;  ///< parameters taken at their value (no standard error)
  std::string reasoning;                    ///< the sentence written into every export
};

/// The factor for one channel: `consumer` is what the consumer holds (in the
/// channel's units), `orders` the integrals that matter (1: angle or velocity;
/// 2: position), `quantities` their names. Input error when a model's drift
/// cannot be predicted (lib/drift.h) or the consumer's drift is 0.
Expected<Inflation> InflationFor(const NoiseModel& fitted, std::span<const AlternativeModel> alternatives,
                                 const NoiseModel& consumer, double sample_rate_hz, std::span<const int> orders,
                                 std::span<const std::string> quantities, const InflationOptions& options);

/// The steady-state bias-error variance of a filter that holds the bias as a
/// random walk in white noise with gain `gain` = K/N [1/s] (continuous; gain
/// << fs), when the signal follows `model`: e' = b' - L e - L w gives, per
/// independent term, white N^2 L/2 (quantization as the white of its
/// per-sample variance, 2 Q^2 fs), random walk K^2/(2 L), a GM sigma^2 a/(a + L)
/// with a = 1/T, bias instability (B^2/(2 pi)) ln((w_hi^2 + L^2)/(w_lo^2 + L^2)),
/// w_hi = pi fs, w_lo = 2 pi / flicker_max_time_s (its PSD through the same
/// high-pass up to Nyquist). At the filter's own model it is K N, its covariance.
/// A GM faster than `white_like_samples` sample periods is what the consumer
/// holds as white (a front end): it enters as white of its level N_eq.
Expected<double> BiasErrorVariance(const NoiseModel& model, double gain, double sample_rate_hz,
                                   double flicker_max_time_s, double white_like_samples = 10.0);

/// The fitted model's drift at the one-sided `confidence` upper bound of its
/// parameters (see above) at each horizon; `without_stderr` gets the names of
/// parameters that have none.
Expected<std::vector<double>> UpperDrift(const NoiseModel& model, double sample_rate_hz,
                                         std::span<const double> horizons_s, int order, double confidence,
                                         std::vector<std::string>* without_stderr = nullptr);

}  // namespace sn
