// Regularised incomplete gamma functions, the chi-square distribution and its
// quantiles (no Boost in this project), and the chi-square confidence interval
// of a deviation: the one implementation the analysers, the spectral line
// search and the Kalman consistency tests share.
//
// References: [1] NIST SP 1065 (2008), sec. 5.3.1 eq. (45)-(46) (chi-square CI);
// [2] Abramowitz & Stegun 6.5.29, 6.5.31 (series and continued fraction);
// [3] DiDonato & Morris, ACM TOMS 12 (1986) 377 (inversion strategy);
// [4] P. J. Acklam, rational approximation of the normal quantile (2003).
#pragma once

#include "lib/error.h"

namespace sn {

/// P(a, x) = gamma(a, x) / Gamma(a), the regularised lower incomplete gamma
/// function, a > 0, x >= 0. Series [2, 6.5.29] for x < a + 1, Lentz continued
/// fraction for Q otherwise; log prefactor via a Stirling form for large a
/// (accurate for a up to ~1e12). Relative accuracy ~1e-14 for moderate a.
[[nodiscard]] double RegularizedGammaP(double a, double x);
/// Q(a, x) = 1 - P(a, x), computed directly (no cancellation in the upper tail).
[[nodiscard]] double RegularizedGammaQ(double a, double x);

/// Standard normal quantile Phi^-1(p), 0 < p < 1 ([4] + one Halley step on erfc;
/// ~1e-15 relative).
[[nodiscard]] double NormalQuantile(double p);

/// Standard normal CDF Phi(z).
[[nodiscard]] double NormalCdf(double z);

/// CDF of the chi-square distribution with `dof` > 0 degrees of freedom.
[[nodiscard]] double ChiSquareCdf(double x, double dof);

/// Upper tail P(chi^2_dof > x) = Q(dof/2, x/2), computed without cancellation (p-values).
[[nodiscard]] double ChiSquareSurvival(double x, double dof);

/// Density of chi^2_dof at x.
[[nodiscard]] double ChiSquarePdf(double x, double dof);

/// Quantile x with ChiSquareCdf(x, dof) = p, for 0 < p < 1 and dof > 0 (not
/// necessarily integer: EDFs are real). Wilson-Hilferty (or the small-x series)
/// start, then safeguarded Halley iterations on P or Q (whichever is the smaller
/// tail) to ~1e-13 relative. Input error on p outside (0, 1) or dof <= 0.
[[nodiscard]] Expected<double> ChiSquareQuantile(double p, double dof);

/// ChiSquareQuantile for callers whose p and dof are valid by construction; NaN
/// where ChiSquareQuantile would return an error.
[[nodiscard]] double ChiSquareQuantileOrNaN(double p, double dof);

/// Two-sided chi-square interval of a deviation [1, eq. (45)]:
/// low = dev sqrt(edf / chi2_{(1+c)/2}(edf)), high = dev sqrt(edf / chi2_{(1-c)/2}(edf)),
/// c = confidence (0.683 = "1 sigma" as in Stable32). Input error on c outside
/// (0, 1), edf <= 0 or a non-finite deviation.
struct DeviationInterval {
  double low = 0.0;
  double high = 0.0;
};
[[nodiscard]] Expected<DeviationInterval> ChiSquareDeviationInterval(double deviation, double edf, double confidence);

}  // namespace sn
