#include "fitters/fit_quality.h"

#include <cmath>

#include "lib/chi_square.h"
#include "lib/noise_theory.h"

namespace sn {

FitQuality AssessFitQuality(const AllanCurve& curve, const NoiseModel& model, double confidence, double floor) {
  FitQuality q;
  q.confidence = confidence;
  q.floor = floor;
  const std::size_t J = curve.size();
  double worst_log = 0.0;
  for (std::size_t j = 0; j < J; ++j) {
    const long long m =
        j < curve.m.size() ? curve.m[j] : static_cast<long long>(std::llround(curve.tau_s[j] / curve.sample_period_s));
    const double model_adev = std::sqrt(theory::ModelAllanVariance(model, m, curve.sample_period_s));
    const double measured = j < curve.deviation.size() ? curve.deviation[j] : NAN;
    const double ratio = measured / model_adev;
    double lo = 1.0 - floor, hi = 1.0 + floor;
    const double edf = j < curve.edf.size() ? curve.edf[j] : NAN;
    if (std::isfinite(edf) && edf > 0.0) {
      // edf AV_hat / AV ~ chi^2_edf, so the ratio^2 lies in [chi2_{a/2}, chi2_{1-a/2}] / edf.
      const double a = 1.0 - confidence;
      const double clo = std::sqrt(ChiSquareQuantileOrNaN(0.5 * a, edf) / edf);
      const double chi = std::sqrt(ChiSquareQuantileOrNaN(1.0 - 0.5 * a, edf) / edf);
      if (std::isfinite(clo)) lo = std::min(lo, clo);
      if (std::isfinite(chi)) hi = std::max(hi, chi);
    }
    const bool judged = 4 * m <= curve.samples && std::isfinite(ratio) && ratio > 0.0;
    const bool inside = judged && ratio >= lo && ratio <= hi;
    q.model_adev.push_back(model_adev);
    q.ratio.push_back(ratio);
    q.low.push_back(lo);
    q.high.push_back(hi);
    q.judged.push_back(judged);
    q.inside.push_back(inside);
    if (!judged) continue;
    ++q.judged_count;
    if (!inside) ++q.outside_count;
    if (std::abs(std::log(ratio)) > worst_log) {
      worst_log = std::abs(std::log(ratio));
      q.worst_ratio = ratio;
      q.worst_tau_s = curve.tau_s[j];
    }
  }
  return q;
}

}  // namespace sn
