// One channel through the fitter: the Allan/PSD fit of its analysis and, for a
// short record with the samples at hand, the exact-likelihood refinement
// (fitters/likelihood_fit.h). Shared by `fit` and `run`, so both give the same model.
#pragma once

#include <span>

#include "lib/workbench/channel_analysis.h"
#include "fitters/noise_fit.h"

namespace sn {

/// Fits `analysis` (allan[0], and the PSD when present). With `refine`, a
/// white + GM [+ RW] fit of a record shorter than 300 T is refined by the
/// likelihood of `samples`; empty samples (a fit from analysis.json) leave the
/// Allan fit and say so in the message. Errors name nothing: callers add context.
Expected<FitResult> FitChannel(const ChannelAnalysis& analysis, std::span<const double> samples,
                               const FitOptions& options, bool refine);

/// The model that goes into params.yaml and the filter: the fit's terms, the
/// record's mean as the turn-on bias, and each GM flagged identifiable unless
/// it is random-walk-like or white-like.
NoiseModel FittedNoiseModel(const FitResult& fit, double bias);

}  // namespace sn
