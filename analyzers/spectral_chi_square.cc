#include "analyzers/spectral_chi_square.h"

#include <cmath>
#include <limits>

namespace sn {
namespace {

constexpr int kMaxIterations = 100000;
constexpr double kEps = 1e-16;

// Lower regularised gamma P(a, x) by its series, for x < a + 1 (NR eq. 6.2.5).
double GammaPSeries(double a, double x) {
  double term = 1.0 / a;
  double sum = term;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Upper regularised gamma Q(a, x) by Lentz's continued fraction, for x >= a + 1
// (NR eq. 6.2.7).
double GammaQFraction(double a, double x) {
  const double tiny = std::numeric_limits<double>::min() / kEps;
  double b = x + 1.0 - a;
  double c = 1.0 / tiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (std::abs(c) < tiny) c = tiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

}  // namespace

double ChiSquareSurvival(double x, double nu) {
  if (!(x > 0.0)) return 1.0;
  if (nu == 2.0) return std::exp(-0.5 * x);  // one periodogram: exponential
  const double a = 0.5 * nu;
  const double z = 0.5 * x;
  if (z < a + 1.0) return 1.0 - GammaPSeries(a, z);
  return GammaQFraction(a, z);
}

double ChiSquarePdf(double x, double nu) {
  if (!(x > 0.0)) return 0.0;
  const double a = 0.5 * nu;
  return std::exp((a - 1.0) * std::log(x) - 0.5 * x - a * std::log(2.0) - std::lgamma(a));
}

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
