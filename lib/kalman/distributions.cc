#include "lib/kalman/distributions.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace sn {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kEps = 1e-16;
constexpr int kMaxIterations = 1000000;

// Regularized lower incomplete gamma P(a, x) by its series [2, eq. 6.2.5].
double GammaPSeries(double a, double x) {
  double sum = 1.0 / a;
  double term = sum;
  double ap = a;
  for (int i = 0; i < kMaxIterations; ++i) {
    ap += 1.0;
    term *= x / ap;
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEps) break;
  }
  return sum * std::exp(-x + a * std::log(x) - std::lgamma(a));
}

// Regularized upper incomplete gamma Q(a, x) by the Lentz continued fraction [2, eq. 6.2.7].
double GammaQContinuedFraction(double a, double x) {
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
    const double del = d * c;
    h *= del;
    if (std::abs(del - 1.0) < kEps) break;
  }
  return std::exp(-x + a * std::log(x) - std::lgamma(a)) * h;
}

// Wilson-Hilferty normal deviate of chi^2_k at x [3].
double WilsonHilfertyZ(double x, double dof) {
  const double v = 2.0 / (9.0 * dof);
  return (std::cbrt(x / dof) - (1.0 - v)) / std::sqrt(v);
}

constexpr double kWilsonHilfertyDof = 1e5;

}  // namespace

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::numbers::sqrt2); }

double NormalQuantile(double p) {
  if (!(p > 0.0 && p < 1.0)) return kNaN;
  // Acklam's coefficients.
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  constexpr double kLow = 0.02425;
  double z;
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
  // One Halley step on Phi(z) - p.
  const double e = NormalCdf(z) - p;
  const double u = e * std::sqrt(2.0 * std::numbers::pi) * std::exp(0.5 * z * z);
  return z - u / (1.0 + 0.5 * z * u);
}

double ChiSquareCdf(double x, double dof) {
  if (!(dof > 0.0) || std::isnan(x)) return kNaN;
  if (x <= 0.0) return 0.0;
  if (dof > kWilsonHilfertyDof) return NormalCdf(WilsonHilfertyZ(x, dof));
  const double a = 0.5 * dof;
  const double h = 0.5 * x;
  return h < a + 1.0 ? GammaPSeries(a, h) : 1.0 - GammaQContinuedFraction(a, h);
}

double ChiSquareSurvival(double x, double dof) {
  if (!(dof > 0.0) || std::isnan(x)) return kNaN;
  if (x <= 0.0) return 1.0;
  if (dof > kWilsonHilfertyDof) return NormalCdf(-WilsonHilfertyZ(x, dof));
  const double a = 0.5 * dof;
  const double h = 0.5 * x;
  return h < a + 1.0 ? 1.0 - GammaPSeries(a, h) : GammaQContinuedFraction(a, h);
}

double ChiSquareQuantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) return kNaN;
  const double z = NormalQuantile(p);
  const double v = 2.0 / (9.0 * dof);
  const double wh = dof * std::pow(std::max(1.0 - v + z * std::sqrt(v), 1e-3), 3.0);
  if (dof > kWilsonHilfertyDof) return wh;
  // Safeguarded Newton in log x on the tail that holds the digits (lower tail
  // for p < 1/2, upper tail otherwise), bracketed by bisection.
  const bool lower = p < 0.5;
  const double target = lower ? p : 1.0 - p;
  auto tail = [&](double x) { return lower ? ChiSquareCdf(x, dof) : ChiSquareSurvival(x, dof); };
  double lo = 0.0;
  double hi = std::numeric_limits<double>::infinity();
  double x = wh;
  const double a = 0.5 * dof;
  for (int i = 0; i < 200; ++i) {
    const double t = tail(x);
    const double f = lower ? t - target : target - t;  // increasing in x
    if (f > 0.0) hi = x; else lo = x;
    if (std::abs(f) <= 1e-14 * target) break;
    const double log_pdf = (a - 1.0) * std::log(x) - 0.5 * x - a * std::numbers::ln2 - std::lgamma(a);
    const double pdf = std::exp(log_pdf);
    double next = x - f / pdf;
    if (!(next > lo && next < hi) || !std::isfinite(next))
      next = std::isfinite(hi) ? 0.5 * (lo + hi) : 2.0 * x + 1.0;
    if (std::abs(next - x) <= 1e-15 * x) { x = next; break; }
    x = next;
  }
  return x;
}

}  // namespace sn
