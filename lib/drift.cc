#include "lib/drift.h"

#include <algorithm>
#include <cmath>

#include "lib/flicker_fit.h"
#include "lib/message_text.h"

namespace sn {
namespace {

// x - 1 + e^-x, by its series below x = 1e-3 (where the difference cancels).
double GmFirst(double x) {
  if (x < 1e-3) return x * x / 2.0 - x * x * x / 6.0 + x * x * x * x / 24.0;
  return x + std::expm1(-x);
}

// x^3/3 - x^2/2 + 1 - e^-x (1 + x) = sum_{k >= 4} (-1)^k (k - 1) x^k / k!, by the
// series below x = 0.5.
double GmSecond(double x) {
  if (x < 0.5) {
    double term = x * x * x / 6.0;  // x^3 / 3!
    double sum = 0.0;
    for (int k = 4; k < 30; ++k) {
      term *= x / k;  // x^k / k!
      sum += ((k % 2 == 0) ? 1.0 : -1.0) * (k - 1) * term;
    }
    return sum;
  }
  return x * x * x / 3.0 - x * x / 2.0 - std::expm1(-x) - x * std::exp(-x);
}

double GmVariance(double sigma, double t_c, double t, int order) {
  const double x = t / t_c, s2 = sigma * sigma;
  if (order == 1) return 2.0 * s2 * t_c * t_c * GmFirst(x);
  return 2.0 * s2 * std::pow(t_c, 4) * GmSecond(x);
}

}  // namespace

std::vector<double> DriftHorizons(double from_s, double to_s, int per_decade) {
  std::vector<double> out;
  if (!(from_s > 0.0) || !(to_s >= from_s) || per_decade < 1) return out;
  const int steps = static_cast<int>(std::ceil(std::log10(to_s / from_s) * per_decade - 1e-9));
  for (int i = 0; i <= steps; ++i)
    out.push_back(std::min(to_s, from_s * std::pow(10.0, static_cast<double>(i) / per_decade)));
  return out;
}

Expected<DriftCurve> PredictDrift(const NoiseModel& model, double sample_rate_hz, std::span<const double> horizons_s,
                                  int order, double flicker_max_time_s) {
  if (order != 1 && order != 2) return UsageError("drift: order " + std::to_string(order) + "; expected 1 or 2");
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz))
    return UsageError("drift: sample rate " + FormatNumber(sample_rate_hz) + " Hz; required finite and > 0");
  double longest = 0.0;
  for (double t : horizons_s) {
    if (!(t > 0.0) || !std::isfinite(t)) return UsageError("drift: horizon " + FormatNumber(t) + " s; required > 0");
    longest = std::max(longest, t);
  }
  DriftCurve out;
  out.order = order;
  out.horizon_s.assign(horizons_s.begin(), horizons_s.end());
  const double tau0 = 1.0 / sample_rate_hz;
  std::vector<GaussMarkovTerm> gms = model.gauss_markov;
  if (model.bias_instability && model.bias_instability->value > 0.0 && longest > tau0) {
    const double t_max = std::max(flicker_max_time_s > 0.0 ? flicker_max_time_s : longest, 10.0 * tau0);
    auto flicker = UnitFlickerFit(tau0, t_max);
    if (!flicker) return std::unexpected(flicker.error().WithContext("drift: bias instability"));
    const double b = model.bias_instability->value;
    for (std::size_t i = 0; i < flicker->sigma.size(); ++i)
      gms.push_back({Parameter{b * flicker->sigma[i]}, Parameter{flicker->correlation_time_s[i]}, true});
  }
  if (model.rate_ramp) out.left_out.push_back("rate_ramp: deterministic (R t^2 / 2 in the first integral)");
  if (!model.sinusoids.empty()) out.left_out.push_back("sinusoid: bounded, not a drift");
  for (double t : horizons_s) {
    double v = 0.0;
    if (model.white) {
      const double n2 = model.white->value * model.white->value;
      v += order == 1 ? n2 * t : n2 * t * t * t / 3.0;
    }
    if (model.random_walk) {
      const double k2 = model.random_walk->value * model.random_walk->value;
      v += order == 1 ? k2 * t * t * t / 3.0 : k2 * std::pow(t, 5) / 20.0;
    }
    if (model.quantization) {
      const double q2 = model.quantization->value * model.quantization->value;
      v += order == 1 ? 2.0 * q2 : q2 * t * t;
    }
    for (const GaussMarkovTerm& gm : gms) v += GmVariance(gm.sigma.value, gm.correlation_time_s.value, t, order);
    out.sigma.push_back(std::sqrt(v));
  }
  return out;
}

}  // namespace sn
