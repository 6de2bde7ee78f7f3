// How well a fitted noise model follows the measured Allan deviation: the
// model's ADEV at every tau of the curve and the measured/model ratio against
// an acceptance band (docs/theory.md, "Fit quality"). The band at each tau is
// the wider of the measured OADEV's chi-square interval at `confidence` (from
// the curve's EDF) and +/- `floor` (10 %: a model right to 10 % in noise std is
// right for any filter design; the interval decides where the curve is noisier
// than that, at the longest taus).
#pragma once

#include <vector>

#include "lib/allan_curve.h"
#include "lib/noise_model.h"

namespace sn {

struct FitQuality {
  double confidence = 0.95;        ///< level of the measured curve's interval
  double floor = 0.10;             ///< relative tolerance below which a point is always inside
  std::vector<double> model_adev;  ///< the model's ADEV at every tau of the curve [units]
  std::vector<double> ratio;       ///< measured / model at every tau
  std::vector<double> low;         ///< accepted ratio range at every tau
  std::vector<double> high;
  std::vector<bool> judged;  ///< m <= n/4 and a finite measured value
  std::vector<bool> inside;  ///< judged and low <= ratio <= high
  int judged_count = 0;
  int outside_count = 0;
  double worst_ratio = 1.0;  ///< the judged ratio farthest from 1 (in log)
  double worst_tau_s = 0.0;  ///< its tau
};

/// Compares `model` (sampled forms, lib/noise_theory.h) with the OADEV curve.
FitQuality AssessFitQuality(const AllanCurve& curve, const NoiseModel& model, double confidence = 0.95,
                            double floor = 0.10);

}  // namespace sn
