#include "analyzers/spectral_chi_square.h"

#include <cmath>

namespace sn {

double ChiSquareUpperQuantile(double upper_tail, double nu) {
  double lo = std::log(1e-300);
  double hi = std::log(1e300);
  // Bracket around the mean first so most bisections start tight.
  const double spread = 40.0 * std::sqrt(2.0 * nu) + 2.0 * -std::log(upper_tail) + 10.0;
  if (ChiSquareSurvival(nu + spread, nu) < upper_tail) hi = std::log(nu + spread);
  for (int i = 0; i < 400 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (ChiSquareSurvival(std::exp(mid), nu) > upper_tail) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::exp(0.5 * (lo + hi));
}

}  // namespace sn
