// The upper-tail chi-square quantile the spectral line search needs for its
// false-alarm thresholds (down to tail probabilities of 1e-300), on top of the
// shared distribution functions of lib/chi_square.h.
#pragma once

#include "lib/chi_square.h"

namespace sn {

/// The x with P(chi^2_nu > x) = upper_tail, for upper_tail in (0, 1); found by
/// bisection in log x on the survival function (no 1 - p cancellation) to 1e-12 relative.
double ChiSquareUpperQuantile(double upper_tail, double nu);

}  // namespace sn
