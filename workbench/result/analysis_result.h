// One channel's analysis as the analysers hand it on (workbench/channel_analysis.h
// makes it): the Allan family, the PSD, the FFT lines and the screening.
#pragma once

#include <string>
#include <vector>

#include "analyzers/sample_screening.h"
#include "analyzers/spectral_lines.h"
#include "lib/allan_curve.h"
#include "lib/psd_estimate.h"

namespace sn {

struct ChannelAnalysis {
  std::string name;  ///< "gyro/x"
  std::string units;
  double sample_rate_hz = 0.0;
  long long samples = 0;
  double mean = 0.0;              ///< the record's mean: the turn-on bias [units]
  std::vector<AllanCurve> allan;  ///< one per requested statistic, allan[0] = OADEV when requested first
  PsdEstimate psd;
  std::vector<SpectralLine> lines;
  Resolution resolution;              ///< LSB and distinct values (of the first 2^20 samples)
  OutlierScan outliers;               ///< robust outlier rule, shocks
  long long outliers_replaced = 0;    ///< robust mode: samples replaced before the analysis
  WarmupDrift warmup;                 ///< trend over the first part of the record
  std::vector<std::string> warnings;  ///< what the user should act on
  /// What the analysers did by design, e.g. the generated tau grid stopping at
  /// the statistic's largest tau (not a warning: nothing was asked for and lost).
  std::vector<std::string> notes;
  double seconds = 0.0;  ///< wall time of the analysis
};

}  // namespace sn
