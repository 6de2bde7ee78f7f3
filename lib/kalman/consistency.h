// Consistency statistics of a Kalman bias-filter run (docs/theory.md, The verdict;
// Bar-Shalom, Li, Kirubarajan 2001, sections 5.4 and 11.2): the normalised
// innovation squared (NIS), innovation whiteness (autocorrelation and the
// Ljung-Box portmanteau), and with simulated truth the bias RMSE and the
// normalised estimation error squared (NEES).
//
// All take the normalised innovations nu_k / sqrt(S_k) (BiasFilterOutputs::
// normalized_innovation), which are i.i.d. N(0, 1) when the model is right.
// Leave out the first samples that carried diffuse-prior information
// (KalmanBiasModel::diffuse_count()) by passing a subspan.
//
// References
//  [1] Bar-Shalom, Li, Kirubarajan, Estimation with Applications to Tracking
//      and Navigation (2001), section 5.4.2 (NIS, NEES and their chi-square bounds).
//  [2] G. M. Ljung, G. E. P. Box, "On a measure of lack of fit in time series
//      models", Biometrika 65(2), 1978, 297-303, eq. (2.2).
//  [3] docs/theory.md, The verdict (lags, bounds, n_eff of the NEES).
#pragma once

#include <span>
#include <vector>

#include "lib/error.h"

namespace sn {

/// Two-sided acceptance interval of a mean of chi-square variables.
struct ChiSquareInterval {
  double lower = 0.0;  ///< chi^2_{(1-c)/2, dof} / dof
  double upper = 0.0;  ///< chi^2_{(1+c)/2, dof} / dof
  double dof = 0.0;
  double confidence = 0.0;
};

/// [chi^2_{(1-c)/2, dof}/dof, chi^2_{(1+c)/2, dof}/dof]: the interval a mean of
/// chi-square(1) variables with `dof` effective samples falls in with
/// probability `confidence` [1]. Approximately 1 +/- z sqrt(2/dof).
ChiSquareInterval MeanChiSquareInterval(double dof, double confidence);

struct NisResult {
  long long samples = 0;
  double mean = 0.0;           ///< mean of nu_k^2 / S_k; 1 for a consistent filter
  ChiSquareInterval interval;  ///< n mean ~ chi^2_n [1]
  [[nodiscard]] bool inside() const { return mean >= interval.lower && mean <= interval.upper; }
};

/// NIS mean of the normalised innovations with its chi-square bounds at
/// `confidence` (0.95 is the customary display level; the verdict uses its own
/// family-wise level). Fails with an input error on fewer than 2 samples.
Expected<NisResult> ComputeNis(std::span<const double> normalized_innovation, double confidence = 0.95);

struct WhitenessOptions {
  /// Lags [samples] at which the normalised autocorrelation is reported.
  std::vector<long long> lags = {1, 2, 3, 5, 10, 20, 50, 100, 200, 500, 1000};
  int ljung_box_lags = 20;   ///< L of the portmanteau: lags 1..L
  int threads = 1;           ///< threads of the lagged-product pass (results do not depend on it)
  double confidence = 0.95;  ///< of the +/- z/sqrt(n) bound and the p-value display
  /// Expected lag-1 autocorrelation under the model (non-zero only for a
  /// quantization term: -(Q^2/dt^2)/S, see bias_model.h); subtracted before
  /// the bound and the portmanteau. Other lags are expected to be 0.
  double expected_lag1 = 0.0;
  [[nodiscard]] Status Validate() const;
};

struct WhitenessResult {
  long long samples = 0;
  std::vector<long long> lags;
  std::vector<double> autocorrelation;  ///< rho(l) = sum nu_k nu_{k+l} / sum nu_k^2 (not centred)
  double bound = 0.0;                   ///< z_{(1+c)/2} / sqrt(n)
  int outside = 0;                      ///< lags with |rho - expected| > bound
  int ljung_box_lags = 0;
  double ljung_box = 0.0;          ///< Q = n (n+2) sum_{l=1}^{L} (rho(l) - expected)^2 / (n - l) [2]
  double ljung_box_p_value = 1.0;  ///< P(chi^2_L > Q)
  double ljung_box_rms = 0.0;      ///< sqrt(mean over 1..L of (rho - expected)^2): the effect size
};

/// Normalised autocorrelation of the normalised innovations at the requested
/// lags and the Ljung-Box statistic over lags 1..L. O(n (|lags| + L)).
/// Fails with an input error when n <= 2 * (largest lag).
Expected<WhitenessResult> ComputeWhiteness(std::span<const double> normalized_innovation,
                                           const WhitenessOptions& options = {});

/// sum_k nu_k nu_{k+l} at the lags `lags` (sorted, unique) of `samples`
/// innovations: what the NIS (lag 0) and the whiteness read, for a record
/// whose innovations are never held whole (docs/streaming.md).
struct LaggedSums {
  long long samples = 0;
  std::vector<long long> lags;
  std::vector<double> products;
  /// The sum at `lag`; NaN when it was not accumulated.
  [[nodiscard]] double At(long long lag) const;
};

/// The lags the verdict reads for whiteness options `o`: 0, o.lags, 1..L.
std::vector<long long> VerdictLags(const WhitenessOptions& o);

/// LaggedSums of innovations that arrive in blocks: the last max(lags) values
/// are kept across blocks, so every pair is summed once.
class LaggedSumsStream {
 public:
  explicit LaggedSumsStream(std::vector<long long> lags);
  void Add(std::span<const double> nu);
  [[nodiscard]] LaggedSums Finish() const;

 private:
  std::vector<long long> lags_;
  std::vector<long double> totals_;
  std::vector<double> work_;  ///< [tail | block]
  std::size_t tail_ = 0;
  long long samples_ = 0;
};

/// ComputeNis and ComputeWhiteness from the sums (same checks and results up
/// to the summation's rounding).
Expected<NisResult> NisFromSums(const LaggedSums& sums, double confidence = 0.95);
Expected<WhitenessResult> WhitenessFromSums(const LaggedSums& sums, const WhitenessOptions& options = {});

struct TruthComparison {
  long long samples = 0;
  double bias_rmse = 0.0;      ///< sqrt(mean (b_k - b_hat_k)^2) [units]
  double predicted_rms = 0.0;  ///< sqrt(mean P_k): what the filter claims [units]
  double nees_mean = 0.0;      ///< mean (b_k - b_hat_k)^2 / P_k; 1 if consistent
  /// n_eff = n tau0 / (2 tau_f): the NEES samples are correlated over the
  /// filter time constant tau_f [3], so its mean has ~n_eff degrees of freedom.
  double effective_samples = 0.0;
  ChiSquareInterval interval;  ///< at n_eff
  [[nodiscard]] bool inside() const { return nees_mean >= interval.lower && nees_mean <= interval.upper; }
};

/// Compares the filter's bias estimate with simulated truth (the simulator's
/// /truth bias variation PLUS the model's constant bias, i.e. the same
/// quantity b_hat estimates). tau0_s = sample period, filter_time_constant_s =
/// SteadyState::time_constant_s. Fails with an input error on size mismatch or
/// a non-positive variance.
Expected<TruthComparison> CompareWithTruth(std::span<const double> bias_estimate, std::span<const double> bias_variance,
                                           std::span<const double> truth, double tau0_s, double filter_time_constant_s,
                                           double confidence = 0.95);

/// Streaming accumulator behind CompareWithTruth, for chunked runs.
struct TruthAccumulator {
  long long samples = 0;
  double sum_squared_error = 0.0;
  double sum_variance = 0.0;
  double sum_nees = 0.0;
  Status Add(std::span<const double> bias_estimate, std::span<const double> bias_variance,
             std::span<const double> truth);
  [[nodiscard]] Expected<TruthComparison> Finish(double tau0_s, double filter_time_constant_s, double confidence) const;
};

}  // namespace sn
