// Chi-square distribution functions for the spectral analysers: the
// distribution of averaged periodogram ordinates, nu * G_hat / G ~ chi^2_nu.
//
// Regularised incomplete gamma functions by series and continued fraction
// (W. H. Press et al., "Numerical Recipes", 3rd ed., 2007, section 6.2,
// eqs. (6.2.5) and (6.2.7)); the survival function is computed directly in the
// upper tail, so probabilities down to 1e-300 keep full relative accuracy.
#pragma once

namespace sn {

/// P(chi^2_nu > x) for nu > 0, x >= 0 (= exp(-x/2) for nu = 2).
double ChiSquareSurvival(double x, double nu);


/// Density of chi^2_nu at x.
double ChiSquarePdf(double x, double nu);

/// The x with P(chi^2_nu > x) = upper_tail, for upper_tail in (0, 1); found by
/// bisection in log x to 1e-12 relative.
double ChiSquareUpperQuantile(double upper_tail, double nu);

}  // namespace sn
