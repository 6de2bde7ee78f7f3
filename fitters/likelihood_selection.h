// Model selection by the exact likelihood of the samples: the second stage of
// `--model auto` when the record is in memory (workbench's FitChannel).
//
// The Allan criterion (fitters/model_selection.h) sees the record through ~20
// correlated AV estimates; the terms that matter most for a filter (a random
// walk a few standard errors out, a GM whose hump barely shows, a flicker
// floor) are decided by the lowest frequencies, where those estimates have a
// few degrees of freedom and the weighted objective cannot price what it does
// not resolve. Here each candidate of the family
//     white [+ bias_instability] [+ gm [+ gm]] [+ random_walk]
// (three GM terms when the Allan winner has three) is fitted by maximising the
// exact Gaussian likelihood of the SAME block means (fitters/likelihood_fit.h:
// one block length m for every candidate, the white density held at the Allan
// winner's value, which the discarded high frequencies determine to ~0.1 %),
// and the winner minimises
//     -2 ln L + sum over its J slow terms of the (1 - alpha / J) point of
//     chi2(the term's parameter count),       alpha = 5 %,
// a likelihood-ratio test of each term at the Bonferroni level of the model's
// terms. One term costs 3.84 (a random walk or a flicker floor) or 5.99 (a GM):
// absent from the truth it enters with probability ~5 % or less (a
// one-parameter term on the boundary of its space, K = 0 or B = 0, with
// P(chi2_1 > 3.84) / 2 = 2.5 %; Self & Liang 1987), and a term about two
// standard errors out is kept. Each further term costs more (two terms: 5.02
// and 7.38 each), so a model that already has its slow terms gains a spurious
// one no more often than white noise gains its first. Bias
// instability enters only when it beats the best model without it by a further
// flicker_margin (2, "positive" evidence on the Kass-Raftery scale): its state
// form is an approximation, and over a few hundred block means a flicker floor
// and a random walk or GM differ by a unit or two of -2 ln L, where the Markov
// term is the one the filter carries exactly. A rate ramp is deterministic and
// is tested, not fitted: the GLS slope of the block means under the winner's
// noise (TestRateRamp), kept when |z| > ramp_z (2.81, two-sided 0.5 %: a
// static record's drift that a temperature change causes shows at many
// standard errors). Together a white record gains a random walk or a ramp on
// ~3 % of records.
// Measured (bench/python/crb_study.py; docs/theory.md, "Model selection by the
// likelihood"): see that section's table.
//
// Not applicable (the Allan selection stands): a front-end term (quantization)
// or tones in the Allan winner, a model discrepancy above 1 % (a real sensor
// whose curve no closed form follows exactly), or fewer than 64 blocks.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fitters/likelihood_fit.h"
#include "fitters/noise_fit.h"
#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/model_spec.h"
#include "lib/psd_estimate.h"

namespace sn {

struct LikelihoodSelectionOptions {
  double false_alarm = 0.05;    ///< alpha of the terms' prices (see the file comment)
  double flicker_margin = 2.0;  ///< what bias instability must win by beyond its price
  double ramp_z = 2.81;         ///< |z| of the slope above which a rate ramp is kept
  [[nodiscard]] Status Validate() const;
};

/// One candidate of the likelihood stage.
struct LikelihoodCandidate {
  std::string spec;
  int parameters = 0;                ///< free parameters over the block means (N held)
  double neg2_log_likelihood = 0.0;  ///< at its maximum
  double criterion = 0.0;            ///< -2 ln L + the prices of its terms
  bool usable = false;               ///< converged, Hessian positive definite
  std::string note;
};

struct LikelihoodSelection {
  bool applied = false;  ///< false: not applicable here, `reason` says why
  ModelSpec spec;        ///< the winner (a kept rate ramp included)
  long long block_size = 1;
  std::vector<LikelihoodCandidate> candidates;
  std::optional<RampTest> ramp;  ///< the slope test under the winner's noise
  std::string reason;
};

/// Chooses the terms of one channel by the likelihood of its rate samples y.
/// `allan_winner` is the Allan selection's fit of the same record (its curve
/// `allan`, PSD `psd` and FitOptions `options`, which fit the candidates'
/// starts). Errors: usage error for invalid options.
Expected<LikelihoodSelection> SelectByLikelihood(std::span<const double> y, double sample_rate_hz,
                                                 const AllanCurve& allan, const FitResult& allan_winner,
                                                 const FitOptions& options,
                                                 const LikelihoodSelectionOptions& selection = {});

}  // namespace sn
