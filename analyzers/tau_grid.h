// Tau grids: which averaging factors m (tau = m * tau0) a curve is computed at.
//
// The largest m keeps enough differences for the statistic: m <= n / StopRatio
// (Stable32's stop ratios, allan_statistic.h): n/5 for ADEV, n/4 for OADEV, MDEV
// and OHDEV, n/2 for TOTDEV, n = number of rate samples. This reproduces the
// grids of every Stable32 result file in the reference set. Factors beyond that
// bound are clipped and reported, so the caller can warn.
#pragma once

#include <string_view>
#include <vector>

#include "analyzers/allan_statistic.h"
#include "lib/error.h"

namespace sn {

enum class TauGridKind {
  kOctave,     ///< m = 1, 2, 4, 8, ... (powers of two)
  kDecade,     ///< m = 1, 2, 4, 10, 20, 40, 100, ... (Stable32 "decade")
  kAll,        ///< every integer m = 1, 2, 3, ... (O(n) per m: short records only)
  kPerDecade,  ///< K log-spaced m per decade: unique round(10^(k/K)), k = 0, 1, ...
};

/// The one enum <-> string table: "octave", "decade", "all", "per_decade".
[[nodiscard]] std::string_view TauGridKindName(TauGridKind kind);
/// Parses the CLI's --taus value: "octave", "decade", "all", or an integer K > 0
/// (then kind = kPerDecade and *taus_per_decade = K). Usage error otherwise.
[[nodiscard]] Expected<TauGridKind> ParseTauGrid(std::string_view text, int* taus_per_decade);

struct TauGrid {
  std::vector<long long> m;     ///< averaging factors, strictly increasing
  long long max_m = 0;          ///< the bound that was applied: n / StopRatio
  long long clipped = 0;        ///< requested factors dropped because they exceed max_m
  long long first_clipped = 0;  ///< smallest dropped factor (0 when none)
};

/// Largest averaging factor the statistic supports on n rate samples
/// (n / StopRatio(statistic), integer division); 0 when n is too short.
[[nodiscard]] long long MaxAveragingFactor(AllanStatistic statistic, long long rate_samples);

/// Builds the grid for n rate samples. Fails (input error) when not even m = 1
/// fits (n < StopRatio), usage error on taus_per_decade < 1 for kPerDecade.
/// `clipped` counts the factors of the same kind in (max_m, n - 1] that the
/// stop ratio removed (for kAll: every integer there), so the caller can warn
/// "taus above X s dropped: fewer than R differences".
[[nodiscard]] Expected<TauGrid> MakeTauGrid(TauGridKind kind, int taus_per_decade, AllanStatistic statistic,
                                            long long rate_samples);

/// Validates an explicit list of averaging factors for n rate samples: sorts,
/// removes duplicates, drops (and counts) those above the statistic's bound.
/// Input error on m < 1 or when nothing is left.
[[nodiscard]] Expected<TauGrid> MakeTauGridFromFactors(std::vector<long long> factors, AllanStatistic statistic,
                                                       long long rate_samples);

}  // namespace sn
