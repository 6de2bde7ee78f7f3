// The members of the Allan family this library computes, their names and the
// properties the tau grid and the EDF need.
//
// References (numbered as in every Allan-family file):
//  [1] W. J. Riley, Handbook of Frequency Stability Analysis, NIST SP 1065 (2008).
//  [2] W. J. Riley, "The Evolution of the Stable32 Program", Table III (stop ratios).
//  [3] C. A. Greenhall, W. J. Riley, "Uncertainty of stability variances based on
//      finite differences", Proc. 35th PTTI (2003/2004).
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "lib/error.h"

namespace sn {

enum class AllanStatistic {
  kOverlapping,          ///< overlapping Allan deviation, "oadev" [1] eq. (11)
  kNonOverlapping,       ///< non-overlapping Allan deviation, "adev" [1] eq. (7)
  kModified,             ///< modified Allan deviation, "mdev" [1] eq. (14)
  kOverlappingHadamard,  ///< overlapping Hadamard deviation, "ohdev" [1] eq. (19)
  kTotal,                ///< total deviation (doubly reflected), "totdev" [1] eq. (25)
};

/// The one enum <-> string table ("oadev", "adev", "mdev", "ohdev", "totdev"),
/// used by the CLI, the config reader and the report.
[[nodiscard]] std::string_view AllanStatisticName(AllanStatistic statistic);
/// Inverse of AllanStatisticName; a usage error names the unknown string.
[[nodiscard]] Expected<AllanStatistic> ParseAllanStatistic(std::string_view name);
/// Every statistic, in table order.
[[nodiscard]] std::span<const AllanStatistic> AllAllanStatistics();

/// Stable32's stop ratio [2, Table III]: the largest averaging factor keeps
/// m <= n / ratio, n = number of rate samples (phase points - 1). 5 for the
/// non-overlapping ADEV (at least 4 differences), 4 for OADEV, MDEV and OHDEV,
/// 2 for TOTDEV (its reflected series stays defined up to m = n/2).
[[nodiscard]] long long StopRatio(AllanStatistic statistic);

/// Order d of the phase difference behind the statistic: 2 for the Allan
/// family, 3 for the Hadamard one [3, sec. 2].
[[nodiscard]] int DifferenceOrder(AllanStatistic statistic);

/// Number of terms the estimator averages with N phase points at averaging
/// factor m (Stable32's '#' column); 0 when m is too large for one term.
/// adev: floor((N-1)/m) - 1; oadev: N - 2m; mdev: N - 3m + 1; ohdev: N - 3m;
/// totdev: N - 2 ([1] eqs. 7, 11, 14, 19, 25).
[[nodiscard]] long long TermCount(AllanStatistic statistic, long long phase_points, long long m);

}  // namespace sn
