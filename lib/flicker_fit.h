// Bias instability (flicker FM, PSD B^2/(pi f)) has no finite-dimensional
// state model. For the Kalman filter and the exact likelihood
// (fitters/likelihood_fit.h) it is replaced by a sum of 2-6
// first-order Gauss-Markov terms whose summed Allan variance is fitted to the
// flicker plateau (2 ln2/pi) B^2 over the recording's tau range. The same
// device the simulator uses in the frequency domain (Keshner 1982); here the
// fit is in the Allan domain because that is where the model was fitted.
//
// Fit: the AV of a GM is linear in sigma^2, so for fixed correlation times
// T_1 < ... < T_n (log-spaced between T_lo and T_hi) the variances follow from
// a non-negative linear least-squares problem in the relative error
//   min_s sum_j (sum_i s_i A_i(tau_j) / A_B - 1)^2,  s_i = sigma_i^2 >= 0,
// with A_i the sampled GM AV (docs/theory.md, Conventions, lib/noise_theory.h)
// on 8 taus per decade. T_lo and T_hi are chosen by a grid search minimising
// the worst relative error; the smallest n in [min_terms, max_terms] whose
// worst error is below target_relative_error wins (else max_terms).
#pragma once

#include <vector>

#include "lib/error.h"

namespace sn {

struct FlickerFitOptions {
  int min_terms = 2;                    ///< fewest GM terms tried
  int max_terms = 6;                    ///< most GM terms tried
  double target_relative_error = 0.05;  ///< stop adding terms below this worst |AV error| / AV (2.5 % in ADEV)
  [[nodiscard]] Status Validate() const;
};

struct FlickerFit {
  std::vector<double> sigma;               ///< stationary std of each GM [units]
  std::vector<double> correlation_time_s;  ///< T of each GM [s]
  double tau_min_s = 0.0;                  ///< fitted range
  double tau_max_s = 0.0;
  /// max over the range of |AV_sum(tau) / ((2 ln2/pi) B^2) - 1| (relative error of the AV;
  /// the ADEV error is about half of it).
  double worst_relative_error = 0.0;
  double worst_error_tau_s = 0.0;  ///< where it occurs
};

/// Fits the GM sum to the bias-instability plateau of coefficient b [units]
/// over tau in [tau_min_s, tau_max_s], for rate samples at tau0_s.
/// Fails with an input error on b <= 0, tau0_s <= 0 or tau_max_s <= tau_min_s < tau0_s.
Expected<FlickerFit> FitFlickerWithGaussMarkov(double b, double tau0_s, double tau_min_s, double tau_max_s,
                                               const FlickerFitOptions& options = {});

/// The fit for b = 1 over [tau0_s, tau_max_s] (tau_min_s = tau0_s), memoised:
/// the objective is the relative AV error, so the sigmas scale with b and one
/// fit serves every b (sigma_i(b) = b sigma_i(1)).
Expected<FlickerFit> UnitFlickerFit(double tau0_s, double tau_max_s);

}  // namespace sn
