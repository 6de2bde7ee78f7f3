// FitNoiseModel: the whole `sensornoise fit` of one channel: the
// weighted Allan fit (fitters/allan_fit.h) of a given spec or of the spec chosen
// by an information criterion, standard errors, identifiability flags, the
// IEEE-952 read-off figures, the PSD fit with its agreement, and an optional
// parametric bootstrap.
//
// Model selection (`--model auto`, FitOptions::auto_select): a beam search
// over the terms {quantization, white, bias_instability, gm (up to
// max_gauss_markov), random_walk, rate_ramp}: level k adds one term to each of
// the 3 best specs of level k-1 (a single greedy path gets stuck when a cheaper
// proxy wins early, e.g. bias instability standing in for a GM hump plus a
// random-walk rise), levels continue while the best criterion improves (and
// always up to three terms), then one backward sweep
// removing terms whose removal lowers it. The criterion is Schwarz's BIC on the
// weighted objective: the GMWM-style chi-square of the Allan fit with the full
// weighting matrix (docs/theory.md, The fit) plus ln det of that model-based
// covariance, i.e. the Gaussian -2 ln L of the AV estimates up to a constant
// (without the ln det term a wrong model that over-predicts the few-dof
// long-tau points would look good, since it inflates their sd):
//     BIC_w = chi2_w + ln det Sigma(theta) + k ln(n),
// k free parameters, n the record's sample count. The ln(n) penalty (rather than
// ln of the number of taus, or AIC's 2) makes the selection consistent: with
// 1e6-1e8 samples the chi-square resolves tiny systematic misfits of any
// closed-form model (EDF and correlation approximations, a synthesised 1/f
// floor), and a penalty that does not grow with n then adds spurious terms.
// GMWM's WVIC plays the same role. Measured (bench/fit_bench.cc,
// BM_SelectionComposite; true terms picked, 10 seeds per composite case):
//   penalty        white+gm+rw  white+gm+gm  quant+white+BI  Table 1 x at L=20T (5 seeds)
//   ln n           10/10        10/10        9/10            0/5 (white+random_walk)
//   ln(n)/2         9/10        10/10        9/10            2/5
//   ln(octaves)     7/10         8/10        8/10            4/5
// ln n is the default. Its price: a GM observed over only ~20 T whose hump
// barely shows (Table 1 at L = 20 T) is summarised as a random walk (K equal to
// the GM's K_eq); white+gm is then the listed runner-up (typically within a few
// units of the criterion), and a spec given by the user is fitted as asked.
// The exact likelihood of the block means (fitters/likelihood_fit.h) with the
// same ln(n_blocks) penalty agreed on the demo record (white+random_walk ahead
// by 7.0 / 5.0 / 0.8 on x / y / z); priced by a likelihood-ratio test instead
// (the second stage, below) it picks white+gm on all three axes.
// A candidate is rejected ("not clean") when a
// parameter ends at its lower bound (the term is not supported; the candidate is
// then refitted without those terms, "pruned"), a GM has T at a bound (white- or
// random-walk-like: the white / random_walk terms describe it with fewer
// parameters), or the solver did not converge. Every fitted candidate is listed
// with its criterion.
//
// This is the first stage. With the samples in memory (workbench's FitChannel)
// the terms are chosen again by the exact likelihood of the record
// (fitters/likelihood_selection.h): the Allan criterion's ln(n) penalty rejects
// weak slow terms that the record does hold (a random walk ~3 standard errors
// out over 3 h: found on 14/40 records here, 33/40 there).
//
// Identifiability (docs/theory.md, "Likelihood refinement and achievable accuracy"): a GM with T >
// identifiable_max_fraction * L cannot be told from a random walk; it is reported identifiable = false with the
// well-determined random-walk equivalent K = sigma sqrt(2/T). A GM with T below white_like_samples sample periods is
// white-like (identifiable = false, white equivalent N = sigma sqrt(2 T)).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fitters/allan_fit.h"
#include "fitters/classical_figures.h"
#include "fitters/cramer_rao.h"
#include "fitters/fit_quality.h"
#include "fitters/psd_fit.h"
#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/model_spec.h"
#include "lib/noise_model.h"
#include "lib/psd_estimate.h"

namespace sn {

/// The BIC's sample size n in k ln(n).
enum class SelectionPenalty {
  kLogSamples,      ///< n = the record's sample count (see the file comment)
  kHalfLogSamples,  ///< (1/2) ln(n) per parameter
  kLogOctaves,      ///< n = octaves the curve covers (lighter; adds spurious terms on long records)
};

struct FitOptions {
  ModelSpec spec;            ///< terms to fit when auto_select is false
  bool auto_select = true;   ///< choose the terms by BIC_w (see the file comment)
  int max_gauss_markov = 3;  ///< auto selection: at most this many GM terms (0..3)
  int max_sinusoids = 2;     ///< auto selection: at most this many tones from the FFT lines (0..4)
  SelectionPenalty penalty = SelectionPenalty::kLogSamples;  ///< BIC sample size
  int reweight_passes = 3;                                   ///< IRLS passes of each fit (docs/theory.md, The fit: 2-3)
  bool correlated_weights = true;                ///< full weighting matrix (see fitters/allan_fit.h) or diagonal
  bool model_discrepancy = true;                 ///< estimate the model-discrepancy floor (fitters/allan_fit.h)
  int max_iterations = 200;                      ///< Ceres iterations per pass
  bool fit_psd = true;                           ///< also fit the PSD when one is given
  double agreement_z = 3.0;                      ///< |z| above which Allan and PSD fits "disagree"
  double identifiable_max_fraction = 1.0 / 3.0;  ///< GM with T > this * L is random-walk-like
  double white_like_samples = 5.0;               ///< GM with T < this * tau0 is white-like
  int bootstrap = 0;                             ///< parametric bootstrap replicates B (0 = off)
  std::uint64_t bootstrap_seed = 1;              ///< seed of the bootstrap simulations
  int bootstrap_threads = 1;                     ///< worker threads of the bootstrap (results independent of it)
  /// Refine white + GM [+ RW] and white + RW fits by the exact likelihood of
  /// the samples (ApplyLikelihoodRefinement; workbench's FitChannel).
  bool refine_by_likelihood = true;
  /// auto_select with the samples in memory: choose the terms again by the exact
  /// likelihood of the samples (fitters/likelihood_selection.h; workbench's
  /// FitChannel); false: the Allan criterion alone. Needs refine_by_likelihood.
  bool select_by_likelihood = true;
  [[nodiscard]] Status Validate() const;
};

/// One model considered by the selection.
struct Candidate {
  std::string spec;        ///< canonical spec text
  int parameters = 0;      ///< k
  double objective = 0.0;  ///< weighted chi-square
  double criterion = 0.0;  ///< BIC_w = objective + ln det Sigma + k ln(n)
  bool clean = false;      ///< usable as a winner (see the file comment)
  std::string note;        ///< why not clean, or "selected"
  NoiseModel model;        ///< the candidate's Allan-fitted values (empty when its fit failed)
};

/// Per-GM-term report beside the NoiseModel's (sigma, T, identifiable).
struct GaussMarkovDiagnostics {
  bool random_walk_like = false;     ///< T > identifiable_max_fraction * L
  bool white_like = false;           ///< T < white_like_samples * tau0
  Parameter random_walk_equivalent;  ///< K_eq = sigma sqrt(2/T) [units/sqrt(s)], with stderr
  Parameter white_equivalent;        ///< N_eq = sigma sqrt(2T) [units/sqrt(Hz)], with stderr
};

/// Parametric-bootstrap summary of one parameter.
struct BootstrapInterval {
  std::string name;     ///< layout name, "white.density", ...
  double value = 0.0;   ///< the fit's value
  double stddev = 0.0;  ///< std of the replicates
  double low = 0.0;     ///< 2.5 % quantile of the replicates
  double high = 0.0;    ///< 97.5 % quantile
  int replicates = 0;   ///< usable replicates behind the numbers
};

struct FitResult {
  NoiseModel model;                   ///< fitted terms with stderr_ (ceres::Covariance, delta method); bias not set
  ModelSpec spec;                     ///< the fitted (or selected) spec
  bool usable = false;                ///< converged and no parameter at a bound (T at L excepted, see notes)
  std::string termination;            ///< Ceres termination type of the final pass
  std::string message;                ///< solver message and our notes, one line
  int iterations = 0;                 ///< Ceres iterations of the final model's fit
  double objective = 0.0;             ///< weighted chi-square of the final model
  double effective_points = 0.0;      ///< J_eff
  double discrepancy = 0.0;           ///< model-discrepancy floor eps of the final fit (fitters/allan_fit.h)
  FitQuality quality;                 ///< the final model against the measured curve (also after a refinement)
  std::vector<Candidate> candidates;  ///< auto selection: every model tried, in order
  std::string selection_reason;       ///< why the winner won
  std::vector<GaussMarkovDiagnostics> gauss_markov;  ///< parallel to model.gauss_markov
  ClassicalFigures classical;                        ///< IEEE-952 read-off figures of the curve
  PsdFitAgreement psd;                               ///< PSD fit and agreement (performed = false without a PSD)
  std::vector<BootstrapInterval> bootstrap;          ///< empty unless FitOptions::bootstrap > 0
  SpecFit allan_fit;                                 ///< the raw fit (log parameters and covariance)
  /// The Cramér-Rao bound of every parameter for the fitted record (also in
  /// model's Parameter::crb); absent when the record's shape is not known.
  std::optional<PrecisionSummary> precision;
};

/// Fits the noise model of one channel to its overlapping Allan curve (and its
/// PSD when `psd` is not null). See the file comment for the estimator, the
/// selection and the flags; fitters/allan_fit.h for the weighting.
/// Errors: usage error for invalid options; input error for an unusable curve;
/// numerical error when no candidate gives a finite fit. A fit that ran but did
/// not converge or ended at a bound is NOT an error: it returns usable = false
/// with the termination and message (the CLI maps it to exit code 4).
/// Never returns NaN values (stderr_ is NaN only when not available, by the
/// Parameter convention; writers omit it then).
/// `lines` (the FFT line search of the same record) seed the sinusoidal terms of
/// the auto selection; empty: no tones.
Expected<FitResult> FitNoiseModel(const AllanCurve& allan, const PsdEstimate* psd, const FitOptions& options,
                                  std::span<const SpectralLine> lines = {});

/// Second stage (docs/theory.md, "Likelihood refinement and achievable accuracy", fitters/likelihood_fit.h): when the
/// fitted spec is white + GM(s) [+ random walk] or white + random walk (ShouldRefineByLikelihood; or `force`), refines
/// the white, GM and random-walk values and standard errors in `result` by the exact Gaussian likelihood of the rate
/// samples, and notes it in result.message. Returns
/// true when the model was replaced; false when not applicable or the refinement did not converge (noted; the Allan fit
/// is kept). The flags and the PSD comparison keep the Allan fit's values. Cost O(n) per evaluation, ~0.2 s per 1e5
/// samples.
Expected<bool> ApplyLikelihoodRefinement(std::span<const double> samples, double sample_rate_hz, FitResult& result,
                                         bool force = false);

}  // namespace sn
