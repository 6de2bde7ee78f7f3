// Fit of a composite noise model to the log-binned one-sided Welch PSD, and
// its agreement with the Allan fit.
//
// Estimator: minimise sum_b [(G_hat_b - G(theta; f_b)) / sd_b]^2, sd_b =
// G(theta_prev; f_b) sqrt(2 / edf_b), in linear space, re-weighted from the
// current model like the Allan fit (fitters/allan_fit.h). edf_b is the bin's
// chi-square EDF from the analyser (binned_edf; falls back to 2 x ordinates x
// segments when absent). Bins are treated as independent: log bins pool disjoint
// Welch ordinates, and the residual overlap correlation is inside binned_edf.
// G(theta) uses the sampled forms (aliasing included; lib/noise_theory.h). Bins
// below 3 frequency resolutions (window leakage and mean removal bias them) are
// not used. The rate ramp has no PSD and is left out of the PSD fit.
#pragma once

#include <string>
#include <vector>

#include "fitters/allan_fit.h"
#include "lib/psd_estimate.h"

namespace sn {

struct PsdFitData {
  double tau0_s = 0.0;
  std::vector<double> freq_hz, density, edf;
};

/// Checks and prepares the binned PSD (input error naming the field when the
/// sizes disagree, the rate is not positive, or fewer than 3 bins are usable).
Expected<PsdFitData> PreparePsdFitData(const PsdEstimate& psd);

/// Fits `spec` (without its rate ramp) to the PSD from `start` (a model of the
/// same spec, e.g. the Allan fit). Same result type and guarantees as FitAllanSpec.
Expected<SpecFit> FitPsdSpec(const PsdFitData& data, const ModelSpec& spec, const NoiseModel& start,
                             const AllanFitOptions& options = {});

/// Comparison of one parameter between the Allan and the PSD fit.
struct ParameterAgreement {
  std::string name;    ///< "white.density", "gauss_markov[0].tau_c_s", ...
  double allan = 0.0;  ///< value from the Allan fit
  double psd = 0.0;    ///< value from the PSD fit
  double z = 0.0;      ///< (ln allan - ln psd) / sqrt(var_ln_allan + var_ln_psd); 0 when no errors
  bool agree = true;   ///< |z| <= threshold
  /// false when the PSD cannot determine this parameter (a GM whose corner
  /// 1/(2 pi T) lies below the lowest PSD frequency): reported, not compared.
  bool identifiable = true;
};

/// Both fits and their agreement.
struct PsdFitAgreement {
  bool performed = false;   ///< a PSD was given and fitted
  bool usable = false;      ///< the PSD fit converged, no parameter at a bound
  NoiseModel model;         ///< the PSD fit's model
  std::string termination;  ///< its Ceres termination
  std::vector<ParameterAgreement> parameters;
  bool agree = true;  ///< every parameter within the threshold
  double threshold_z = 3.0;
  std::string summary;  ///< one line: agreement, or which parameters disagree and what it usually means
};

/// Compares two fits of the same spec parameter by parameter in log space with
/// their log-covariances (z-scores), and writes the summary. A GM whose corner
/// frequency 1/(2 pi T) (T from the Allan fit) lies below half the lowest PSD
/// frequency `lowest_freq_hz` shows in the PSD only as its random-walk part
/// K_eq^2/(4 pi^2 f^2), K_eq = sigma sqrt(2/T): its sigma and T are marked not
/// identifiable from the PSD and K_eq is compared instead.
PsdFitAgreement CompareFits(const SpecFit& allan, const SpecFit& psd, double threshold_z, double lowest_freq_hz = 0.0);

}  // namespace sn
