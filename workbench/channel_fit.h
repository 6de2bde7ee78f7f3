// One channel through the fitter: the Allan/PSD fit of its analysis and, for a
// short record with the samples at hand, the exact-likelihood refinement
// (fitters/likelihood_fit.h). Shared by `fit` and `run`, so both give the same model.
#pragma once

#include <span>

#include "fitters/noise_fit.h"
#include "workbench/channel_analysis.h"

namespace sn {

/// The channel's samples as the fit gets them: the likelihood refinement needs
/// them all in memory; a fit from an analysis file or of a streamed record has
/// only the curves.
class FitSamples {
 public:
  enum class Source { kInMemory, kAnalysisFile, kStreamed };
  static FitSamples InMemory(std::span<const double> samples) { return {Source::kInMemory, samples}; }
  static FitSamples FromAnalysisFile() { return {Source::kAnalysisFile, {}}; }
  static FitSamples Streamed() { return {Source::kStreamed, {}}; }
  [[nodiscard]] Source source() const { return source_; }
  [[nodiscard]] std::span<const double> samples() const { return samples_; }

 private:
  FitSamples(Source source, std::span<const double> samples) : source_(source), samples_(samples) {}
  Source source_;
  std::span<const double> samples_;
};

/// Fits `analysis` (allan[0], and the PSD when present). With
/// options.refine_by_likelihood, a white + GM [+ RW] or white + RW fit is
/// refined by the likelihood of the samples when they are in
/// memory; otherwise the Allan fit is kept and the message says why.
/// Errors name nothing: callers add context.
Expected<FitResult> FitChannel(const ChannelAnalysis& analysis, const FitSamples& samples, const FitOptions& options);

/// The model that goes into params.yaml and the filter: the fit's terms, the
/// record's mean as the turn-on bias, and each GM flagged identifiable unless
/// it is random-walk-like or white-like.
NoiseModel FittedNoiseModel(const FitResult& fit, double bias);

/// The auto selection's clean runners-up within a BIC_w margin of 10 of its
/// best candidate, other than `chosen`, that a filter could be given (a
/// measurement noise): what the export's principled inflation must cover too
/// (params.yaml `alternatives`). Empty for a fixed spec.
/// A GM slower than random_walk_like_above_s (FitOptions::identifiable_max_fraction
/// of the record) is given as its random-walk equivalent.
std::vector<AlternativeModel> CloseAlternatives(const FitResult& fit, const std::string& chosen, double tau0_s,
                                                double random_walk_like_above_s);

}  // namespace sn
