#include "workbench/channel_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fitters/cramer_rao.h"
#include "fitters/likelihood_fit.h"
#include "fitters/likelihood_selection.h"
#include "fitters/parameter_layout.h"

namespace sn {

namespace {

// The bound of each fitted parameter for this record (fitters/cramer_rao.h). A
// model the bound cannot take (a term fitted to 0) is noted, not an error.
void AddPrecision(const ChannelAnalysis& analysis, FitResult& fit) {
  if (!fit.model.HasAnyNoiseTerm() || analysis.samples < 16) return;
  auto bounds = CramerRaoBounds(fit.model, RecordShape::Contiguous(analysis.sample_rate_hz, analysis.samples));
  if (!bounds) {
    fit.message += "; no Cramér-Rao bound: " + bounds.error().message;
    return;
  }
  ApplyBounds(*bounds, fit.model);
  fit.precision = std::move(*bounds);
}

// The second stage of `--model auto` (fitters/likelihood_selection.h): the
// terms chosen by the likelihood of the samples. The Allan selection's
// candidates stay listed; a different winner is fitted as a fixed spec.
Expected<FitResult> SelectBySamples(const ChannelAnalysis& analysis, const PsdEstimate* psd,
                                    std::span<const double> samples, const FitOptions& options, FitResult fit) {
  if (!fit.allan_fit.converged) return fit;
  auto chosen = SelectByLikelihood(samples, analysis.sample_rate_hz, analysis.allan[0], fit, options);
  if (!chosen) return std::unexpected(chosen.error());
  if (!chosen->applied) {
    fit.selection_reason += "; the likelihood stage: " + chosen->reason;
    return fit;
  }
  const std::string allan_choice = fit.spec.ToString();
  if (chosen->spec == fit.spec) {
    fit.selection_reason = chosen->reason + "; the Allan criterion agrees: " + fit.selection_reason;
    return fit;
  }
  FitOptions fixed = options;
  fixed.auto_select = false;
  fixed.spec = chosen->spec;
  auto refit = FitNoiseModel(analysis.allan[0], psd, fixed, analysis.lines);
  if (!refit) return std::unexpected(refit.error());
  refit->candidates = std::move(fit.candidates);
  for (Candidate& c : refit->candidates)
    if (c.note == "selected") c.note = "the Allan criterion's choice";
  refit->selection_reason = chosen->reason + "; the Allan criterion alone chose '" + allan_choice + "'";
  return refit;
}

Expected<FitResult> FitAndRefine(const ChannelAnalysis& analysis, const FitSamples& samples,
                                 const FitOptions& options) {
  const PsdEstimate* psd = analysis.psd.binned_freq_hz.empty() ? nullptr : &analysis.psd;
  auto fit = FitNoiseModel(analysis.allan[0], psd, options, analysis.lines);
  if (!fit || !options.refine_by_likelihood) return fit;
  if (options.auto_select && options.select_by_likelihood && samples.source() == FitSamples::Source::kInMemory) {
    fit = SelectBySamples(analysis, psd, samples.samples(), options, std::move(*fit));
    if (!fit) return fit;
  }
  // A fit whose only fault is a term left at its lower bound (the curve does
  // not show it) is refined too: the samples' likelihood may well determine it.
  const bool at_bound_only = !fit->usable && fit->allan_fit.converged && !fit->allan_fit.at_lower_bound.empty() &&
                             fit->allan_fit.at_upper_bound.empty();
  if (!fit->usable && !at_bound_only) return fit;
  if (!ShouldRefineByLikelihood(fit->model)) return fit;
  switch (samples.source()) {
    case FitSamples::Source::kAnalysisFile:
      fit->message +=
          "; not refined by the likelihood: the fit came from an analysis file, "
          "fit the recording itself to refine";
      return fit;
    case FitSamples::Source::kStreamed:
      fit->message +=
          "; not refined by the likelihood: the record was streamed, and the "
          "likelihood needs its samples in memory (a larger --max-memory)";
      return fit;
    case FitSamples::Source::kInMemory:
      break;
  }
  // A random walk left at its bound starts where it would just show at a
  // quarter of the record (K^2 tau / 3 = N^2 / tau at tau = L/4): from ~0 the
  // likelihood's gradient in ln K vanishes and the search cannot leave.
  const NoiseModel allan_model = fit->model;
  const double quarter = 0.25 * static_cast<double>(analysis.samples) / analysis.sample_rate_hz;
  if (at_bound_only && fit->model.random_walk && fit->model.white &&
      std::find(fit->allan_fit.at_lower_bound.begin(), fit->allan_fit.at_lower_bound.end(), "random_walk.density") !=
          fit->allan_fit.at_lower_bound.end())
    fit->model.random_walk->value = std::sqrt(3.0) * fit->model.white->value / quarter;
  auto refined = ApplyLikelihoodRefinement(samples.samples(), analysis.sample_rate_hz, *fit);
  if (!refined) return std::unexpected(refined.error());
  if (!*refined) fit->model = allan_model;
  if (*refined) fit->quality = AssessFitQuality(analysis.allan[0], fit->model);
  if (*refined && at_bound_only) {
    // Usable when the likelihood determines each such term: its value at
    // least one standard error above 0.
    const ParameterLayout layout = ParameterLayout::ForModel(fit->model);
    bool determined = true;
    for (const std::string& name : fit->allan_fit.at_lower_bound) {
      const Parameter* p = layout.At(fit->model, layout.Index(name));
      determined = determined && p && p->has_stderr() && p->value > p->stderr_;
    }
    if (determined) {
      fit->usable = true;
      fit->message += "; the likelihood of the samples determines what the Allan fit left at its lower bound";
    }
  }
  return fit;
}

}  // namespace

Expected<FitResult> FitChannel(const ChannelAnalysis& analysis, const FitSamples& samples, const FitOptions& options) {
  auto fit = FitAndRefine(analysis, samples, options);
  if (fit) AddPrecision(analysis, *fit);
  return fit;
}

NoiseModel FittedNoiseModel(const FitResult& fit, double bias) {
  NoiseModel model = fit.model;
  model.bias = Parameter{bias};
  for (std::size_t i = 0; i < fit.gauss_markov.size() && i < model.gauss_markov.size(); ++i)
    model.gauss_markov[i].identifiable = !fit.gauss_markov[i].random_walk_like && !fit.gauss_markov[i].white_like;
  return model;
}

// A BIC difference above 10 is "very strong" evidence against the worse model
// (Kass & Raftery 1995, J. Am. Stat. Assoc. 90:773, section 3.2): within it, a
// runner-up is a model the record does not rule out.
constexpr double kAlternativeCriterionBand = 10.0;

std::vector<AlternativeModel> CloseAlternatives(const FitResult& fit, const std::string& chosen, double tau0_s,
                                                double random_walk_like_above_s) {
  double best = std::numeric_limits<double>::infinity();
  for (const Candidate& c : fit.candidates)
    if (c.clean) best = std::min(best, c.criterion);
  std::vector<AlternativeModel> out;
  for (const Candidate& c : fit.candidates) {
    if (!c.clean || c.spec == chosen || c.criterion - best > kAlternativeCriterionBand) continue;
    if (!c.model.HasAnyNoiseTerm() || !HasMeasurementNoise(c.model, tau0_s)) continue;
    // A GM the record cannot tell from a random walk (T beyond the fraction of
    // L, often at the fit's bound) is kept as that random walk, K^2 = 2 sigma^2
    // / T, as every export maps it: its sigma alone, a stationary offset the
    // record never saw vary, would stand for a drift nobody measured.
    NoiseModel model = c.model;
    double k2 = model.random_walk ? model.random_walk->value * model.random_walk->value : 0.0;
    bool walk = model.random_walk.has_value();
    std::vector<GaussMarkovTerm> kept;
    for (const GaussMarkovTerm& gm : model.gauss_markov) {
      if (gm.correlation_time_s.value > random_walk_like_above_s) {
        k2 += gm.DrivingPsd();
        walk = true;
      } else {
        kept.push_back(gm);
      }
    }
    model.gauss_markov = std::move(kept);
    if (walk) model.random_walk = Parameter{std::sqrt(k2)};
    out.push_back({c.spec, c.criterion - best, std::move(model)});
  }
  return out;
}

}  // namespace sn
