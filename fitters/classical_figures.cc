#include "fitters/classical_figures.h"

#include <cmath>

#include "lib/units.h"

namespace sn {
namespace {

constexpr double kSlopeTolerance = 0.15;
// sqrt(2 ln2 / pi): ADEV plateau of bias instability B (IEEE 952 eq. C.21).
const double kFlickerFloor = std::sqrt(2.0 * 0.69314718055994530942 / 3.14159265358979323846);

}  // namespace

ClassicalFigures ReadClassicalFigures(const AllanCurve& curve) {
  ClassicalFigures out;
  const std::size_t n = std::min(curve.tau_s.size(), curve.deviation.size());
  std::vector<double> lt, ld;
  for (std::size_t j = 0; j < n; ++j) {
    if (curve.tau_s[j] > 0.0 && curve.deviation[j] > 0.0 && std::isfinite(curve.deviation[j])) {
      lt.push_back(std::log(curve.tau_s[j]));
      ld.push_back(std::log(curve.deviation[j]));
    }
  }
  if (lt.size() < 2) return out;
  double best_white = kSlopeTolerance, best_rw = kSlopeTolerance;
  for (std::size_t j = 0; j + 1 < lt.size(); ++j) {
    if (lt[j + 1] <= lt[j]) continue;
    const double slope = (ld[j + 1] - ld[j]) / (lt[j + 1] - lt[j]);
    const double mid_lt = 0.5 * (lt[j] + lt[j + 1]), mid_ld = 0.5 * (ld[j] + ld[j + 1]);
    if (std::abs(slope + 0.5) < best_white) {
      best_white = std::abs(slope + 0.5);
      // ADEV = N / sqrt(tau) through the segment's midpoint; read at tau = 1 s.
      out.white_density = std::exp(mid_ld + 0.5 * mid_lt);
      out.white_tau_s = std::exp(mid_lt);
    }
    if (std::abs(slope - 0.5) < best_rw) {
      best_rw = std::abs(slope - 0.5);
      // ADEV = K sqrt(tau / 3); at tau = 3 s ADEV = K.
      out.random_walk = std::exp(mid_ld - 0.5 * mid_lt) * std::sqrt(3.0);
      out.random_walk_tau_s = std::exp(mid_lt);
    }
  }
  std::size_t jmin = 0;
  for (std::size_t j = 1; j < ld.size(); ++j)
    if (ld[j] < ld[jmin]) jmin = j;
  if (jmin > 0 && jmin + 1 < ld.size()) {
    out.bias_instability = std::exp(ld[jmin]) / kFlickerFloor;
    out.bias_instability_tau_s = std::exp(lt[jmin]);
  }
  return out;
}

std::vector<ConventionalFigure> ToConventionalUnits(std::optional<double> white_density,
                                                    std::optional<double> bias_instability,
                                                    std::optional<double> random_walk, SensorKind kind) {
  std::vector<ConventionalFigure> out;
  const std::string two_sided = "IEEE-952 N = sqrt of the two-sided PSD (AV = N^2/tau); one-sided density is sqrt(2) N";
  if (kind == SensorKind::kGyro) {
    if (white_density)
      out.push_back({"ARW", units::RadPerSqrtSToDegPerSqrtH(*white_density), "deg/sqrt(h)", two_sided});
    if (bias_instability)
      out.push_back(
          {"bias instability", units::RadPerSToDegPerH(*bias_instability), "deg/h", "B = ADEV floor / 0.664"});
    if (random_walk)
      out.push_back({"RRW", units::RadPerS15ToDegPerH15(*random_walk), "deg/h/sqrt(h)", "AV = K^2 tau / 3"});
  } else if (kind == SensorKind::kAccelerometer) {
    if (white_density) {
      out.push_back({"VRW", units::MPerS15ToMPerSPerSqrtH(*white_density), "m/s/sqrt(h)", two_sided});
      out.push_back(
          {"noise density", units::MPerS2PerSqrtHzToMicroGPerSqrtHz(*white_density), "ug/sqrt(Hz)", two_sided});
    }
    if (bias_instability)
      out.push_back({"bias instability", units::MPerS2ToMicroG(*bias_instability), "ug", "B = ADEV floor / 0.664"});
    if (random_walk)
      out.push_back({"acceleration random walk", units::MPerS25ToMPerSPerHPerSqrtH(*random_walk), "m/s/h/sqrt(h)",
                     "AV = K^2 tau / 3"});
  }
  return out;
}

}  // namespace sn
