// Weighted least-squares fit of a composite noise model of a FIXED spec to an
// overlapping Allan curve (Ceres). The building block of FitNoiseModel
// (fitters/noise_fit.h), which adds model selection, the PSD fit and the
// report-level flags; exposed for tests, benchmarks and the bootstrap.
//
// Estimator (docs/theory.md, The fit / EDF and confidence intervals):
//   minimise sum_j w_j [(AV_hat_j - AV(theta; m_j)) / sd_j]^2,
//   sd_j = AV(theta_prev; m_j) sqrt(2 / edf(theta_prev; m_j)),
// in LINEAR space (a log-space fit is biased by E log chi^2_nu/nu = -1/nu), with
// the sd from the EDF at the CURRENT model (iteratively reweighted: each pass
// takes the weights from the previous pass's model; weights from the noisy
// empirical AV would bias the fit low). theta are log-parameters
// (fitters/parameter_layout.h); AV(theta) uses the sampled forms of
// lib/noise_theory.h.
//
// Correlation between taus: the overlapping estimates at neighbouring taus are
// strongly correlated (adjacent octaves: 0.5 for white FM, 0.87 for random walk,
// measured). By default (AllanFitOptions::correlated) we use a FULL weighting
// matrix, GMWM-style: Sigma = D R D with D = diag(sd_j) from the model EDF and R
// the correlation model of fitters/model_edf.h (AllanCorrelationMatrix, from the
// model's local power law), refreshed with the weights at every pass; the
// residuals are whitened by the inverse Cholesky factor of R. With
// correlated = false the DIAGONAL approximation is used, with one correction: a
// point's weight w_j is divided by the local number of grid points per octave
// (w_j = min(1, ln 2 / local log spacing)), so a 10-per-decade grid does not count
// its nearly redundant points as independent information; its standard errors
// are then optimistic. The parametric bootstrap (fitters/bootstrap.h) is the
// calibrated alternative in both modes.
//
// Model discrepancy. A real sensor is never exactly a sum of the closed-form
// terms (anti-alias filtering, band-limited excess noise, tones, slow thermal
// effects), and at short tau the EDF is 1e5-1e6, so intervals of 0.3 % would
// let a 5 % systematic misfit there outweigh the whole curve. Each point's
// variance is therefore (2/edf + eps^2) AV^2: the sampling variance plus a
// relative discrepancy eps, the same at every tau, estimated at every pass by
// maximising the Gaussian likelihood of the AV estimates over eps >= 0 (a
// profile likelihood; Kennedy & O'Hagan's model-discrepancy term in its
// simplest form). On data from the model family eps comes out at ~0 and the fit
// is the plain EDF-weighted one; on real sensors it is the size of the misfit
// the closed-form terms leave (measured: 1-5 % on the ADIS16405 gyros).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "fitters/allan_cost.h"
#include "fitters/parameter_layout.h"
#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/model_spec.h"
#include "lib/noise_model.h"

namespace sn {

/// The Allan curve prepared for fitting: AV points with their octave-density weight.
struct AllanFitData {
  double tau0_s = 0.0;                 ///< sample period [s]
  long long samples = 0;               ///< n rate samples behind the curve
  std::vector<long long> m;            ///< averaging factors used
  std::vector<double> av;              ///< AV_hat = deviation^2 [units^2]
  std::vector<double> density_weight;  ///< w_j in (0, 1], see the header comment
  [[nodiscard]] double RecordLengthS() const { return tau0_s * static_cast<double>(samples); }
  /// Octaves covered, log2(m_max / m_min) + 1: the effective number of independent
  /// points (the BIC's n; equals J on an octave grid).
  [[nodiscard]] double EffectivePoints() const;
};

/// Checks the curve (statistic oadev or adev, sample period > 0, samples > 0, sizes agree, m >= 1, finite
/// (m is derived as round(tau_s / sample_period_s) when the curve has none),
/// positive deviations, at least 3 usable points) and prepares it. Points with a
/// non-positive or non-finite deviation are dropped; grids denser than 20 points
/// per decade are thinned to 20 per decade. Input error naming the field otherwise.
Expected<AllanFitData> PrepareAllanFitData(const AllanCurve& curve);

struct AllanFitOptions {
  int reweight_passes = 3;         ///< solves, each with weights from the previous model (>= 1)
  int max_iterations = 200;        ///< Ceres iterations per solve
  int start_passes = 2;            ///< passes spent on each start before the best one is kept
  bool compute_covariance = true;  ///< ceres::Covariance at the solution
  bool correlated = true;          ///< full weighting matrix (true) or diagonal (see the file comment)
  /// Estimate the model-discrepancy floor eps (see the file comment) at every
  /// pass; off fits with the sampling variance alone.
  bool estimate_discrepancy = true;
  [[nodiscard]] Status Validate() const;
};

/// Lower/upper bounds of the log-parameters (see BoundsFor).
struct ParameterBounds {
  std::vector<double> lower, upper;
};

/// Bounds for a layout: amplitudes between a level whose AV is 1e-8 of the
/// curve's smallest value (the term is then absent) and 20x the IEEE-952
/// tangent-line envelope (no term can exceed its tangent); GM correlation times
/// between 2 sample periods and the record length L.
ParameterBounds BoundsFor(const ParameterLayout& layout, const AllanFitData& data);

/// IEEE-952 slope-line (tangent) envelope of each term: the largest amplitude
/// whose AV stays below the curve everywhere, e.g. N_env^2 = min_j AV_j tau_j.
/// A start model built from these (each term at half its envelope AV, GM terms
/// at the given correlation times with sigma read from the curve near 1.89 T).
NoiseModel TangentStart(const AllanFitData& data, const ModelSpec& spec, std::span<const double> gm_times_s);

/// A few start models for a spec: the tangent start with the GM correlation
/// times on a log grid between a few tau0 and L/3 (all combinations for one
/// GM, spread subsets for two or three), at most `max_starts`.
std::vector<NoiseModel> DefaultStarts(const AllanFitData& data, const ModelSpec& spec, int max_starts = 10);

/// One fixed-spec fit.
struct SpecFit {
  ModelSpec spec;
  NoiseModel model;                    ///< values and stderr_ (delta method from the log covariance)
  std::vector<double> log_params;      ///< theta at the solution
  std::vector<double> log_covariance;  ///< P x P row-major; empty when not available
  double objective = 0.0;  ///< chi2_w: sum of squared weighted residuals, weights at the solution's own model
  /// ln det Sigma(theta) of that weighting; objective + log_det is the Gaussian
  /// -2 ln L of the AV estimates up to a constant (used to compare starts and
  /// models: with model-based weights, chi2_w alone rewards a model that
  /// over-predicts the noisy long-tau points, since it inflates their sd).
  double log_det = 0.0;
  double effective_points = 0.0;  ///< AllanFitData::EffectivePoints()
  double discrepancy = 0.0;       ///< model-discrepancy floor eps of the final weighting (relative)
  /// The information the curve carries, in samples: sum over taus of the
  /// discrepancy-limited EDF, 1 / (1/edf_j + eps^2/2), at most the record's n
  /// (= n when eps = 0). The selection's BIC takes its log per parameter.
  double information_samples = 0.0;
  int iterations = 0;                       ///< Ceres iterations, all passes
  bool converged = false;                   ///< every pass ended with CONVERGENCE
  std::string termination;                  ///< Ceres termination type of the last pass
  std::string message;                      ///< Ceres message / our notes
  std::vector<std::string> at_lower_bound;  ///< parameter names ending at their lower bound
  std::vector<std::string> at_upper_bound;  ///< ... at their upper bound
};

/// Fits `spec` from each start (start_passes passes), keeps the lowest
/// objective + log_det and finishes it (reweight_passes in total) with the covariance.
/// Never returns NaN values: a non-finite outcome is a numerical error.
Expected<SpecFit> FitAllanSpec(const AllanFitData& data, const ModelSpec& spec, const std::vector<NoiseModel>& starts,
                               const AllanFitOptions& options = {});

/// The weighting (sd_j from the model EDF, whitening from the correlation model)
/// the fit uses at `model`.
Weighting AllanWeighting(const AllanFitData& data, const NoiseModel& model, bool correlated = true,
                         double discrepancy = 0.0);

/// The weighted residuals of the Ceres functor with the weighting fixed from
/// `weight_model`: (AV_hat_j - AV(theta)) / sd_j whitened by L^-1 (correlated),
/// or times sqrt(w_j) (diagonal). For tests and diagnostics.
std::vector<double> AllanResiduals(const AllanFitData& data, const ParameterLayout& layout,
                                   std::span<const double> log_params, const NoiseModel& weight_model,
                                   bool correlated = true, double discrepancy = 0.0);

}  // namespace sn
