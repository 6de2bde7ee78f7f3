// Equivalent degrees of freedom of the overlapping Allan variance AT A MODEL,
// for the weights of the Allan fit (docs/theory.md, The fit / EDF and confidence intervals).
#pragma once

#include <span>
#include <vector>

#include "lib/noise_model.h"
#include "lib/power_law_edf.h"

namespace sn {

// The power-law EDFs of the overlapping AV (WhitePmEdf, WhiteFmEdf, FlickerFmEdf,
// RandomWalkFmEdf) are in lib/power_law_edf.h.

/// EDF of the overlapping AV at factor m for a record of n samples whose true
/// model is `model`, by the LOCAL POWER LAW of the model's own curve: the ADEV
/// slope mu of the model at m (ModelAllanSlope) places the point between the
/// power laws of the table (mu = -1 white PM,
/// -1/2 white FM, 0 flicker FM, +1/2 random-walk FM) and log EDF is
/// interpolated linearly in mu (clipped outside [-1, 1/2]).
///
/// This is a documented approximation to the exact Gaussian EDF of a mixture
/// (docs/theory.md, EDF and confidence intervals): it is exact for each pure power law, follows a GM
/// from its random-walk-like side (tau << T) through its peak (flicker-like) to its
/// white side (tau >> T), and treats a mixture by its dominant local behaviour.
/// The fitter needs the EDF only to ~10-20 % (it sets weights), which this meets
/// on the docs/theory.md table (see tests/fitters). Always >= 1.
double ModelAllanEdf(const NoiseModel& model, long long m, double tau0_s, long long n);

/// Local ADEV slope mu of the model at m: the terms' nominal slopes (quantization
/// -1, white -1/2, flicker 0, random walk +1/2, ramp +1, GM: the local slope of
/// its continuous form) weighted by their shares of the AV at m; clipped to
/// [-1, 1/2]; 0 for a degenerate model.
double ModelAllanSlope(const NoiseModel& model, long long m, double tau0_s);

/// Correlation between the overlapping AV estimates at factors m1 and m2 of one
/// record, for the full weighting matrix of the Allan fit. Model (fitted to a
/// Monte Carlo of 400 records of 2^16 samples per noise type, octave grid):
/// rho = exp(-|s(m1) - s(m2)|^1.5) with the warped log-tau coordinate
/// ds = c(mu)^(1/1.5) d log2(m), c = 1.9 / 0.67 / 0.39 / 0.14 at mu = -1 / -1/2 / 0 / +1/2
/// (white PM / white FM / flicker FM / RW FM; measured adjacent-octave
/// correlations 0.15 / 0.51 / 0.68 / 0.87, two octaves 0.3 / 0.17 / 0.28 / 0.64),
/// linear in mu between. The warped form keeps the matrix positive definite
/// (exp(-|x|^p) is a positive-definite kernel for p <= 2).
/// `slopes` are ModelAllanSlope at each m (sorted ascending); returns the J x J
/// matrix row-major.
std::vector<double> AllanCorrelationMatrix(std::span<const long long> m, std::span<const double> slopes);

}  // namespace sn
