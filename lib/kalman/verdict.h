// The verdict of `sensornoise validate` (docs/results.md "The verdict";
// docs/theory.md, The Kalman bias estimator / The verdict): does the noise model explain the recording?
//
// A filter built from the right model has normalised innovations that are
// white N(0, 1), so (i) their overlapping Allan deviation follows
// sqrt(tau0/tau) within its white-FM EDF band at every tau, (ii) the NIS mean
// is 1 within chi-square bounds, (iii) their autocorrelation is 0 within
// +/- z/sqrt(n) and the Ljung-Box statistic is chi-square(L); and the
// corrected signal y - b_hat has the ADEV N sqrt(1-K)/sqrt(tau)
// (docs/theory.md, The Kalman bias estimator; generalised below for quantization). With
// simulated truth, (iv) the NEES mean is 1 within bounds at n_eff.
//
// Levels. One record tests ~2x(number of taus) ADEV points, 1 NIS, |lags|
// autocorrelations, 1 Ljung-Box (and 1 NEES): each test gets the Bonferroni
// level family_wise_level / (number of tests), so a TRUE model fails a record
// with probability <= family_wise_level (default 0.2 %; the Monte-Carlo test
// tests/kalman/verdict_test.cc measures it). With 1e6-1e8 samples these
// bounds resolve model errors far below practical interest (a 0.1 % error in N
// moves the NIS by 0.2 %; on the Table 1 sensor over 2e7 samples a 30 % error
// in the GM's random-walk equivalent sigma sqrt(2/T) moves the innovation ADEV
// by 25-35 %, and the band there is about +/-5 %, so even the few-% error a
// good fit leaves would fail at 1e8 samples), so each statistic also has a
// practical floor: a deviation smaller than the floor never fails. Defaults:
// ADEV within +/-10 % (the model's noise std right to 10 % at every time
// scale), NIS within +/-2 % (1 % in the white noise std), |autocorrelation|
// below 0.01, NEES within +/-25 % (the claimed bias std right to ~12 %).
// The wrong models (GM sigma x10 / x0.1, T x10, GM left out) move
// the innovation ADEV by factors of 2 to 10 and fail far beyond these floors.
// Both the statistical bound and the floor are reported.
//
// Front end and tones. A front-end GM term enters R at its white equivalent and
// a tone is no state, so over the short range they dominate
// (KalmanBiasModel::unmodelled_below_tau_s) the innovations are not white by
// construction: the NIS mean is 1 + (sum sigma_fe^2 - N_eq^2/dt + sum A^2/2)/S,
// the first lags are correlated, the ADEV there departs from the white line.
// Those statistics are reported with the range and the reason and judged apart;
// the verdict is decided at the taus above it, where the bias estimate matters
// (a filter time constant is seconds to hours).
//
// Expected values with quantization (the filter puts 2Q^2/dt^2 into R and
// ignores its MA(1) correlation, bias_model.h): with q = (2Q^2/dt^2)/S the
// quantization share of the innovation variance,
//   AV_nu(m) = (1 - q)/m + 1.5 q/m^2,  rho(1) = -q/2,
//   AV_corrected(m) = (1 - K)^2 S AV_nu(m)   (= N^2 (1 - K)/tau for Q = 0),
// valid while K << 1 (the filter's response to the MA(1) part is neglected).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/kalman/bias_model.h"
#include "lib/kalman/consistency.h"
#include "lib/power_law_edf.h"

namespace sn {

struct ValidationOptions {
  /// Probability that a true model fails one record (all statistics and taus together).
  double family_wise_level = 0.002;
  double nis_floor = 0.02;              ///< |NIS mean - 1| below this never fails
  double adev_floor = 0.10;             ///< |ADEV / expected - 1| below this never fails
  double autocorrelation_floor = 0.01;  ///< |rho - expected| below this never fails (also the
                                        ///< Ljung-Box effect-size floor on the rms of rho)
  double nees_floor = 0.25;             ///< |NEES mean - 1| below this never fails
  double display_confidence = 0.95;     ///< level of the reported NIS/NEES bounds and rho bound
  /// Let the NEES (truth given) decide too. It is never judged when the model
  /// has bias instability: the simulator's 1/f truth holds components shorter
  /// than the GM approximation's range, which no filter can separate from
  /// white noise, so the NEES is then biased high by construction.
  bool judge_nees = true;
  WhitenessOptions whiteness;  ///< lags; its confidence/expected_lag1 are set internally
  [[nodiscard]] Status Validate() const;
};

/// One tau of an ADEV-vs-expectation comparison.
struct AdevBandPoint {
  double tau_s = 0.0;
  long long m = 0;
  double observed = 0.0;  ///< ADEV of the curve [units of the curve]
  double expected = 0.0;  ///< the model's line at this tau
  double ratio = 0.0;     ///< observed / expected
  double edf = 0.0;       ///< white-FM EDF (docs/theory.md, EDF and confidence intervals) at (n, m)
  double low = 0.0;       ///< accepted ratio range: statistical band at the test level,
  double high = 0.0;      ///< widened to at least 1 -/+ adev_floor
  bool tested = false;    ///< edf >= 2 and not apart (else the point is shown but not judged)
  bool apart = false;     ///< inside the range the filter does not model (bias_model.h unmodelled_below_tau_s)
  [[nodiscard]] bool above() const { return tested && ratio > high; }
  [[nodiscard]] bool below() const { return tested && ratio < low; }
};

struct AdevComparison {
  std::string name;  ///< "normalised innovations" | "corrected signal"
  std::vector<AdevBandPoint> points;
  int above = 0;
  int below = 0;
};

struct ValidationResult {
  bool pass = true;
  std::vector<std::string> reasons;  ///< one sentence per failed statistic; empty on pass
  std::vector<std::string> notes;    ///< informational remarks (what was not judged and why)

  ValidationOptions options;  ///< the levels and practical floors used (write them into the results)
  SteadyState steady_state;   ///< K, S, tau_f of the model's filter
  int tests = 0;              ///< number of individual tests
  double test_level = 0.0;    ///< family_wise_level / tests

  NisResult nis;                ///< mean and its display-level chi-square bounds
  double nis_accept_low = 0.0;  ///< verdict's band: test-level bounds widened to the floor
  double nis_accept_high = 0.0;

  WhitenessResult whiteness;           ///< rho at the lags; bound at the display level
  double autocorrelation_limit = 0.0;  ///< the verdict's limit on |rho - expected|
  double expected_lag1 = 0.0;
  /// Statistics below this tau (and the NIS and Ljung-Box test) are reported,
  /// not judged: the front end and tones (KalmanBiasModel::unmodelled_below_tau_s).
  double judged_from_tau_s = 0.0;
  double expected_nis = 1.0;  ///< the NIS mean the model predicts with a front end or tones

  AdevComparison innovation_adev;  ///< against sqrt(tau0/tau) (AV_nu above)
  AdevComparison corrected_adev;   ///< against N sqrt(1-K)/sqrt(tau) (AV_corrected above)

  std::optional<TruthComparison> truth;  ///< simulated records only
  double nees_accept_low = 0.0;
  double nees_accept_high = 0.0;
};

/// Judges a filter run. `normalized_innovation`: BiasFilterOutputs::
/// normalized_innovation without its first model.diffuse_count() samples;
/// `corrected_adev` and `innovation_adev`: overlapping ADEV (e.g. analyzers'
/// ComputeAllanCurve) of y - b_hat and of the normalised innovations, computed
/// by the caller (lib/kalman sits below the analyzers); `truth`: from
/// TruthAccumulator/CompareWithTruth when the record is simulated.
/// Fails with an input error on empty curves or too few innovations.
Expected<ValidationResult> JudgeFilterRun(const KalmanBiasModel& model, std::span<const double> normalized_innovation,
                                          const AllanCurve& corrected_adev, const AllanCurve& innovation_adev,
                                          const std::optional<TruthComparison>& truth,
                                          const ValidationOptions& options = {});

/// The same from the lagged sums of a streamed record's innovations
/// (LaggedSumsStream over VerdictLags(options.whiteness)): the lags a record of
/// nu.samples innovations cannot estimate are left out as above.
Expected<ValidationResult> JudgeFilterRun(const KalmanBiasModel& model, const LaggedSums& nu,
                                          const AllanCurve& corrected_adev, const AllanCurve& innovation_adev,
                                          const std::optional<TruthComparison>& truth,
                                          const ValidationOptions& options = {});

}  // namespace sn
