#pragma once
// What a noise model means for the integrated signal: the 1-sigma error of
// integrating its stochastic part from t = 0, once (a gyro's angle, an
// accelerometer's velocity) or twice (an accelerometer's position), at each
// horizon t. The record's turn-on bias is taken as known at t = 0; a random
// walk starts from 0 there, a Gauss-Markov term from its stationary
// distribution (the integrator does not know its value). Closed forms, per
// independent term (x the rate, I1 = int_0^t x, I2 = int_0^t I1):
//   white N           Var I1 = N^2 t                 Var I2 = N^2 t^3 / 3
//   random walk K     Var I1 = K^2 t^3 / 3           Var I2 = K^2 t^5 / 20
//   GM (sigma, T)     Var I1 = 2 sigma^2 T^2 (x - 1 + e^-x),           x = t/T
//                     Var I2 = 2 sigma^2 T^4 (x^3/3 - x^2/2 + 1 - e^-x (1 + x))
//                     (from Var = sigma^2 iint (t-u)(t-v) e^(-|u-v|/T) du dv;
//                      -> the white N^2 = 2 sigma^2 T for t >> T, a constant
//                      bias of variance sigma^2 for t << T: sigma^2 t^2, t^4/4)
//   quantization Q    Var I1 = 2 Q^2 (the angle error of the two ends; AV = 3Q^2/tau^2
//                     is white angle noise of variance Q^2)   Var I2 = Q^2 t^2
//   bias instability  its GM-sum approximation over [tau0, flicker_max_time_s]
//                     (lib/flicker_fit.h), each GM as above. A flicker floor's
//                     integral grows with the low-frequency power it is given
//                     (the 1/f PSD's integral diverges at f -> 0), so the floor's
//                     longest time must be stated: by default the longest
//                     horizon, i.e. the floor assumed to hold up to it and no further
// A rate ramp is deterministic (R t^2 / 2 in I1) and tones are bounded: neither
// is part of the 1-sigma drift, and the result says so.
#include <span>
#include <string>
#include <vector>

#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

struct DriftCurve {
  int order = 1;  ///< 1: int x dt (angle, velocity); 2: the double integral (position)
  std::vector<double> horizon_s;
  std::vector<double> sigma;          ///< 1-sigma error of the integral [units * s^order]
  std::vector<std::string> left_out;  ///< terms not in the 1-sigma drift ("rate_ramp: deterministic")
};

/// The drift of `model` (sampled at sample_rate_hz, for the bias-instability
/// approximation) at each horizon (> 0, finite). Usage error for an order other
/// than 1 or 2 or a bad horizon; input error for a model term it cannot hold.
/// flicker_max_time_s: the bias-instability floor's longest time (see above);
/// 0 = the longest horizon.
Expected<DriftCurve> PredictDrift(const NoiseModel& model, double sample_rate_hz, std::span<const double> horizons_s,
                                  int order, double flicker_max_time_s = 0.0);

/// Horizons from `from_s` to `to_s`, `per_decade` log-spaced points per decade (both ends included).
std::vector<double> DriftHorizons(double from_s = 1.0, double to_s = 3600.0, int per_decade = 4);

}  // namespace sn
