// Exact Gaussian likelihood refinement of a white + Gauss-Markov (+ random
// walk) or white + random walk model: efficient where the Allan fit is not
// (short records, L < ~100-300 T, where the AV-WLS fit overestimates T by
// 15-24 % on average and has heavy tails; a random walk seen over a few
// crossover times; docs/theory.md, "Likelihood refinement and achievable accuracy").
//
// The likelihood is the Kalman-filter prediction-error decomposition
// (docs/theory.md, "Likelihood refinement and achievable accuracy"; Brown & Hwang 1997, ch. 5; Harvey 1989, 3.4):
//     -2 ln L(theta) = sum_k [ln S_k + nu_k^2 / S_k]  (+ const),
// state = the GM states (exact discretisation phi_i = exp(-tau0/T_i),
// Qd_i = sigma_i^2 (1 - phi_i^2), stationary start P0 = sigma_i^2) and, when
// present, the random-walk state (Qd = K^2 tau0, started at 0); measurement
// y_k = sum of the states + white noise of variance R = N^2 / tau0.
// The unknown constant bias (and the random walk's unknown start) is
// concentrated out EXACTLY: the innovations are affine in a constant offset b,
// nu_k(b) = nu_k - b g_k, with g_k the same filter's innovations of the constant
// sequence 1; b is profiled out by GLS and the restricted (REML) term
// ln(sum g_k^2 / S_k) is added, which is the diffuse-prior likelihood.
// Once the Riccati recursion has converged (the gain changes by < 1e-12
// relative, derivatives included) the steady-state gain is used: O(n) per
// evaluation with a few operations per sample.
//
// Long records: the likelihood of BLOCK MEANS. The time-domain likelihood costs
// O(n) per evaluation (~1 s per 1e6 samples with derivatives); docs/theory.md, "Likelihood refinement and achievable
// accuracy" suggests the debiased Whittle likelihood for n >= 1e7. We use instead the exact Gaussian likelihood of the
// means of blocks of m samples, which is as cheap (O(n/m + m) per evaluation after one O(n) pass) and exact, not an
// asymptotic approximation: block means of a GM (or random walk) plus white noise
// are again a linear state-space model, one state per term (the term's value at
// the block start, with process noise correlated with the block's measurement
// noise; formulas in likelihood_fit.cc). Averaging discards only frequencies
// above 1/(2 m tau0); m is chosen (LikelihoodBlockSize) so that there the
// correlated terms' PSD, K_tot^2 / (4 pi^2 f^2) with K_tot^2 = sum 2 sigma_i^2/T_i
// + K^2, is at most 1 % of the white level N^2: the Fisher information on sigma,
// T, K above that frequency is a fraction ~0.4 eps^1.5 = 4e-4 of the total
// (it falls as (S_corr/N^2)^2 per ordinate). Also m tau0 <= T_min / 10 and at
// least 200 blocks. The white density carries most of its information in those
// high frequencies, so with m > 1 it is held at the Allan fit's value (that fit
// already reaches the efficient limit for N: q95 0.3 %, docs/theory.md, "Likelihood refinement and achievable
// accuracy"). For Table 1 (T = 1e4 s, 100 Hz) m = 220: a 2e7-sample refinement in ~0.1 s.
//
// Minimised over log-parameters with Ceres' L-BFGS (GradientProblemSolver), from
// the Allan fit; standard errors from the inverse of a finite-difference Hessian
// of -ln L (central differences of the analytic gradient).
#pragma once

#include <span>
#include <string>

#include "lib/error.h"
#include "lib/model_spec.h"
#include "lib/noise_model.h"

namespace sn {

/// Largest Allan-fit model discrepancy eps at which the likelihood's family is
/// taken to describe the record (refinement and selection): above it a real
/// sensor's curve follows no closed form exactly.
inline constexpr double kLikelihoodMaxDiscrepancy = 0.01;

/// The likelihood's view of a record at one block length: the means of its
/// blocks of block_size mean-removed samples (a trailing partial block
/// dropped) and the squared deviations within those blocks. One pass over the
/// samples; a model selection takes it once for all its members instead of
/// once per fit.
struct BlockMeans {
  long long block_size = 1;
  long long samples = 0;  ///< of the record it was taken from
  std::vector<double> means;
  long double within_sum_squares = 0.0L;
  long long within_blocks = 0;
  static BlockMeans Of(std::span<const double> y, long long block_size);
};

struct LikelihoodFitOptions {
  int max_iterations = 100;  ///< L-BFGS iterations
  long long block_size = 0;  ///< samples per block mean: 0 = LikelihoodBlockSize, 1 = every sample
  /// The record's BlockMeans at the block size the fit uses, taken before;
  /// null (or of another block size or record length): taken here.
  const BlockMeans* block_means = nullptr;
  [[nodiscard]] Status Validate() const;
};

struct LikelihoodFit {
  NoiseModel model;                  ///< refined terms with stderr_ (inverse Hessian, delta method)
  bool usable = false;               ///< converged, finite, Hessian positive definite
  std::string termination;           ///< Ceres termination type
  std::string message;               ///< solver message / notes
  double neg2_log_likelihood = 0.0;  ///< at the solution (up to the constant n ln 2 pi)
  int iterations = 0;
  long long block_size = 1;  ///< samples per block mean the likelihood used
};

/// True when the model can be refined here: terms only white (required), GM
/// and random walk, at least one of them.
bool SupportsLikelihoodRefinement(const ModelSpec& spec);

/// True when the likelihood can be evaluated and maximised for the spec: white
/// (required), up to three GM terms, random walk, and bias instability as its
/// GM-sum approximation over the taus the block means resolve (a B that scales
/// held variances; lib/flicker_fit.h). Model selection compares these;
/// the refinement keeps to SupportsLikelihoodRefinement.
bool SupportsLikelihood(const ModelSpec& spec);

/// True when refinement is advised: whenever it is supported, whatever the
/// record length. The gate does not look at the fitted T: a gate on T (the
/// earlier "L < 300 T") is decided by the very estimate it is meant to improve,
/// and a short T-hat then kept the Allan fit where it was least efficient
/// (docs/theory.md, "Likelihood refinement and achievable accuracy"). The
/// block-mean likelihood costs O(n) once and O(n/m) per evaluation, so long
/// records pay little for it.
bool ShouldRefineByLikelihood(const NoiseModel& model);

/// The block length (samples) for the likelihood of a record of `samples` at a
/// model (see the file comment); 1 when blocks would not help (m < 4).
long long LikelihoodBlockSize(const NoiseModel& model, double sample_rate_hz, long long samples);

/// -2 ln L of the means of blocks of `block_size` rate samples y at a model
/// (SupportsLikelihood; block_size = 1: of the samples). Usage error for an
/// unsupported model or a block size outside [1, samples].
Expected<double> GaussMarkovNeg2LogLikelihood(std::span<const double> y, double sample_rate_hz, const NoiseModel& model,
                                              long long block_size = 1, const BlockMeans* block_means = nullptr);

/// The generalised-least-squares slope of the rate (a rate ramp R = slope) in the
/// block means of y under the noise `model` (SupportsLikelihood), the constant
/// offset profiled out: z = slope / stderr is N(0, 1) without a ramp, and z^2 is
/// the drop of -2 ln L that a ramp term would buy.
struct RampTest {
  double slope = 0.0;    ///< [units/s]
  double stderr_ = 0.0;  ///< [units/s]
  double z = 0.0;
  long long block_size = 1;
};
Expected<RampTest> TestRateRamp(std::span<const double> y, double sample_rate_hz, const NoiseModel& model,
                                long long block_size, const BlockMeans* block_means = nullptr);

/// Refines `start` (e.g. the Allan fit) by maximising the exact likelihood of
/// the rate samples y (any SupportsLikelihood model; white alone over block
/// means has no free parameter and is evaluated). Usage error for an unsupported model or too few samples
/// (< 16); a non-converged solve returns usable = false, never NaN values.
Expected<LikelihoodFit> RefineByLikelihood(std::span<const double> y, double sample_rate_hz, const NoiseModel& start,
                                           const LikelihoodFitOptions& options = {});

}  // namespace sn
