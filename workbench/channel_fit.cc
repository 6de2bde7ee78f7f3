#include "workbench/channel_fit.h"

#include "fitters/cramer_rao.h"
#include "fitters/likelihood_fit.h"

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

Expected<FitResult> FitAndRefine(const ChannelAnalysis& analysis, const FitSamples& samples,
                                 const FitOptions& options) {
  const PsdEstimate* psd = analysis.psd.binned_freq_hz.empty() ? nullptr : &analysis.psd;
  auto fit = FitNoiseModel(analysis.allan[0], psd, options, analysis.lines);
  if (!fit || !options.refine_by_likelihood || !fit->usable) return fit;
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
  auto refined = ApplyLikelihoodRefinement(samples.samples(), analysis.sample_rate_hz, *fit);
  if (!refined) return std::unexpected(refined.error());
  if (*refined) fit->quality = AssessFitQuality(analysis.allan[0], fit->model);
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

}  // namespace sn
