// The few distribution functions the consistency tests need: the standard
// normal quantile and the chi-square CDF / quantile (any real dof > 0).
//
// References
//  [1] P. J. Acklam's rational approximation of the normal quantile, refined by
//      one Halley step (relative error < 1e-15 over (0, 1)).
//  [2] W. H. Press et al., Numerical Recipes, 3rd ed. (2007), section 6.2:
//      regularized incomplete gamma P(a, x) by series (x < a + 1) and by the
//      Lentz continued fraction otherwise.
//  [3] E. B. Wilson, M. M. Hilferty, "The distribution of chi-square",
//      PNAS 17 (1931) 684-688: chi^2_k / k ~ N(1 - 2/(9k), 2/(9k))^3, used for
//      k > 1e5 where its relative quantile error is below 1e-7.
#pragma once

namespace sn {

/// Standard normal CDF Phi(z).
double NormalCdf(double z);

/// Standard normal quantile Phi^{-1}(p), 0 < p < 1 [1]; NaN outside (0, 1).
double NormalQuantile(double p);

/// Chi-square CDF with `dof` > 0 degrees of freedom (real dof allowed: EDFs are
/// not integers) [2]; NaN for dof <= 0.
double ChiSquareCdf(double x, double dof);

/// Upper tail 1 - ChiSquareCdf(x, dof), computed without cancellation (p-values).
double ChiSquareSurvival(double x, double dof);

/// Chi-square quantile: x with ChiSquareCdf(x, dof) = p, 0 < p < 1 [2, 3]
/// (bracketed Newton on the CDF for dof <= 1e5, Wilson-Hilferty above).
double ChiSquareQuantile(double p, double dof);

}  // namespace sn
