#include "lib/chi_square.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "lib/message_text.h"

namespace sn {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr int kMaxIterations = 100000000;  // the series needs ~sqrt(a) terms; a <= 1e12

// log( x^a e^-x / Gamma(a + 1) ), the prefactor of the series and the CF.
double LogPrefactor(double a, double x) {
  if (x <= 0.0) return -std::numeric_limits<double>::infinity();
  if (a < 10.0) return a * std::log(x) - x - std::lgamma(a + 1.0);
  // x = a (1 + t): a ln x - x - lgamma(a+1)
  //   = a (log1p(t) - t) - 0.5 ln(2 pi a) - c(a),  c(a) = Stirling correction.
  const double t = (x - a) / a;
  const double a2 = a * a;
  const double stirling = (1.0 / 12.0 - (1.0 / 360.0 - 1.0 / (1260.0 * a2)) / a2) / a;
  const double log1p_minus =
      std::abs(t) < 1e-3 ? t * t * (-0.5 + t * (1.0 / 3.0 + t * (-0.25 + t * 0.2))) : std::log1p(t) - t;
  return a * log1p_minus - 0.5 * std::log(2.0 * std::numbers::pi * a) - stirling;
}

// P(a, x) by the series [2, 6.5.29]: e^-x x^a / Gamma(a+1) * sum x^n / ((a+1)...(a+n)).
double SeriesP(double a, double x) {
  double term = 1.0;
  double sum = 1.0;
  for (int n = 1; n < kMaxIterations; ++n) {
    term *= x / (a + n);
    sum += term;
    if (term < sum * kEps * 0.5) break;
  }
  return std::exp(LogPrefactor(a, x)) * sum;
}

// Q(a, x) by the continued fraction [2, 6.5.31], modified Lentz.
double ContinuedFractionQ(double a, double x) {
  constexpr double kTiny = 1e-300;
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxIterations; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEps) break;
  }
  // e^-x x^a / Gamma(a) * h = prefactor * a * h.
  return std::exp(LogPrefactor(a, x)) * a * h;
}

}  // namespace

double RegularizedGammaP(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  if (x < a + 1.0) return SeriesP(a, x);
  return 1.0 - ContinuedFractionQ(a, x);
}

double RegularizedGammaQ(double a, double x) {
  if (!(a > 0.0) || !(x >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  if (x < a + 1.0) return 1.0 - SeriesP(a, x);
  return ContinuedFractionQ(a, x);
}

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) return std::numeric_limits<double>::quiet_NaN();
  // Acklam's rational approximation (relative error 1.15e-9) ...
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01, -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double z = 0.0;
  if (p < kLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    z = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - kLow) {
    const double q = p - 0.5;
    const double r = q * q;
    z = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    z = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  // ... refined by one Halley step on Phi(z) = erfc(-z/sqrt2)/2 to full precision.
  const double e = 0.5 * std::erfc(-z / std::numbers::sqrt2) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * z * z);
  return z - u / (1.0 + 0.5 * z * u);
}

double ChiSquareCdf(double x, double dof) {
  if (x <= 0.0) return 0.0;
  return RegularizedGammaP(0.5 * dof, 0.5 * x);
}

Expected<double> ChiSquareQuantile(double p, double dof) {
  // p is a confidence the flags checked; a bad dof comes from the data (an EDF
  // of a record too short for the tau): both are input errors, not usage.
  if (!(p > 0.0 && p < 1.0)) {
    return InputError("chi-square quantile: p = " + FormatNumber(p) + "; required 0 < p < 1");
  }
  if (!(dof > 0.0) || !std::isfinite(dof)) {
    return InputError("chi-square quantile: dof = " + FormatNumber(dof) + "; required finite and > 0");
  }
  const double a = 0.5 * dof;  // work with the gamma variable g = x / 2
  const bool lower = p < 0.5;  // iterate on the smaller tail: no cancellation
  const double target = lower ? p : 1.0 - p;
  // Start: Wilson-Hilferty, or the leading term of the series for the lower
  // tail when Wilson-Hilferty fails (small dof, small p).
  const double z = NormalQuantile(p);
  const double h = 2.0 / (9.0 * dof);
  const double cube = 1.0 - h + z * std::sqrt(h);
  double g = 0.5 * dof * cube * cube * cube;
  const double series_start = std::exp((std::log(p) + std::lgamma(a + 1.0)) / a);
  if (!(cube > 0.0) || (lower && series_start < g && dof < 2.0)) g = series_start;
  if (!(g > 0.0)) g = std::numeric_limits<double>::min();
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 200; ++it) {
    const double tail = lower ? RegularizedGammaP(a, g) : RegularizedGammaQ(a, g);
    const double f = lower ? tail - target : target - tail;  // increasing in g either way
    if (f < 0.0)
      lo = g;
    else
      hi = g;
    // density of Gamma(a, 1) at g; Halley with f''/f' = (a - 1)/g - 1.
    const double density = std::exp(LogPrefactor(a, g)) * a / g;
    if (!(density > 0.0) || !std::isfinite(density)) {
      // Far in a tail where the density underflows: bisect (or expand) the bracket.
      g = std::isinf(hi) ? 2.0 * std::max(g, lo) + 1.0 : 0.5 * (lo + hi);
      continue;
    }
    const double step = f / density;
    const double curvature = (a - 1.0) / g - 1.0;
    const double halley = step / std::max(0.5, 1.0 - 0.5 * step * curvature);
    const double next = g - halley;
    if (std::abs(halley) <= 1e-14 * g) return 2.0 * next;  // converged
    if (next > lo && next < hi) {
      g = next;
    } else {  // safeguard: the Halley step left the bracket
      g = std::isinf(hi) ? 2.0 * std::max(g, lo) + 1.0 : 0.5 * (lo + hi);
    }
  }
  return 2.0 * g;
}

Expected<DeviationInterval> ChiSquareDeviationInterval(double deviation, double edf, double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0)) {
    return InputError("confidence = " + FormatNumber(confidence) + "; required 0 < c < 1");
  }
  // Samples near the double range overflow the variance sums: a data problem.
  if (!std::isfinite(deviation))
    return InputError("the deviation is not finite: the samples overflow double arithmetic (squares of |x| > 1e154)");
  const double tail = 0.5 * (1.0 - confidence);
  auto chi_low = ChiSquareQuantile(tail, edf);
  if (!chi_low) return std::unexpected(chi_low.error());
  auto chi_high = ChiSquareQuantile(1.0 - tail, edf);
  if (!chi_high) return std::unexpected(chi_high.error());
  return DeviationInterval{deviation * std::sqrt(edf / *chi_high), deviation * std::sqrt(edf / *chi_low)};
}

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double ChiSquareSurvival(double x, double dof) {
  if (!(x > 0.0)) return 1.0;
  return RegularizedGammaQ(0.5 * dof, 0.5 * x);
}

double ChiSquarePdf(double x, double dof) {
  if (!(x > 0.0)) return 0.0;
  const double a = 0.5 * dof;
  return std::exp((a - 1.0) * std::log(x) - 0.5 * x - a * std::numbers::ln2 - std::lgamma(a));
}

double ChiSquareQuantileOrNaN(double p, double dof) {
  auto q = ChiSquareQuantile(p, dof);
  return q ? *q : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace sn
