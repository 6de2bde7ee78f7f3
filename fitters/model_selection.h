// Model selection (`--model auto`, FitOptions::auto_select) for FitNoiseModel:
// the beam search over the terms, the tones seeded from the FFT lines and PSD
// bands, and the tie-break on the fit quality (fitters/noise_fit.h describes
// the method and its measured accuracy).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "fitters/allan_fit.h"
#include "fitters/noise_fit.h"
#include "lib/allan_curve.h"
#include "lib/error.h"
#include "lib/psd_estimate.h"

namespace sn {

/// The selection's winner, every candidate fitted, and why the winner won.
struct ModelSelection {
  SpecFit fit;
  std::vector<Candidate> candidates;
  std::string reason;
};

/// The Allan fit options of one spec under `options`.
AllanFitOptions SpecFitOptions(const FitOptions& options);

/// Chooses the terms for `allan` (prepared as `data`): the beam search with the
/// BIC_w criterion of fitters/noise_fit.h, run again with the information the
/// curve carries when the model discrepancy limits it, then with the tones of
/// `lines` and the bands of `psd` (may be null) held. Errors: numerical error
/// when no candidate gives a finite fit.
Expected<ModelSelection> SelectNoiseModel(const AllanCurve& allan, const AllanFitData& data, const PsdEstimate* psd,
                                          const FitOptions& options, std::span<const SpectralLine> lines);

}  // namespace sn
