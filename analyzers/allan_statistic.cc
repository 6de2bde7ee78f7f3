#include "analyzers/allan_statistic.h"
#include "lib/message_text.h"

#include <array>
#include <string>
#include <utility>

namespace sn {
namespace {

constexpr std::array<std::pair<AllanStatistic, std::string_view>, 5> kNames = {{
    {AllanStatistic::kOverlapping, "oadev"},
    {AllanStatistic::kNonOverlapping, "adev"},
    {AllanStatistic::kModified, "mdev"},
    {AllanStatistic::kOverlappingHadamard, "ohdev"},
    {AllanStatistic::kTotal, "totdev"},
}};

constexpr std::array<AllanStatistic, 5> kAll = {AllanStatistic::kOverlapping, AllanStatistic::kNonOverlapping,
                                                AllanStatistic::kModified, AllanStatistic::kOverlappingHadamard,
                                                AllanStatistic::kTotal};

}  // namespace

std::string_view AllanStatisticName(AllanStatistic statistic) {
  for (const auto& [value, name] : kNames) {
    if (value == statistic) return name;
  }
  return "unknown";
}

Expected<AllanStatistic> ParseAllanStatistic(std::string_view name) {
  for (const auto& [value, known] : kNames) {
    if (known == name) return value;
  }
  return UsageError("unknown Allan statistic " + Quote(name) + "; expected one of oadev, adev, mdev, ohdev, totdev");
}

std::span<const AllanStatistic> AllAllanStatistics() { return kAll; }

long long StopRatio(AllanStatistic statistic) {
  switch (statistic) {
    case AllanStatistic::kNonOverlapping:
      return 5;
    case AllanStatistic::kOverlapping:
    case AllanStatistic::kModified:
    case AllanStatistic::kOverlappingHadamard:
      return 4;
    case AllanStatistic::kTotal:
      return 2;
  }
  return 4;
}

int DifferenceOrder(AllanStatistic statistic) { return statistic == AllanStatistic::kOverlappingHadamard ? 3 : 2; }

long long TermCount(AllanStatistic statistic, long long phase_points, long long m) {
  const long long n_pts = phase_points;
  if (m < 1 || n_pts < 3) return 0;
  long long count = 0;
  switch (statistic) {
    case AllanStatistic::kNonOverlapping:
      count = (n_pts - 1) / m - 1;
      break;
    case AllanStatistic::kOverlapping:
      count = n_pts - 2 * m;
      break;
    case AllanStatistic::kModified:
      count = n_pts - 3 * m + 1;
      break;
    case AllanStatistic::kOverlappingHadamard:
      count = n_pts - 3 * m;
      break;
    case AllanStatistic::kTotal:
      count = (m <= n_pts - 2) ? n_pts - 2 : 0;
      break;
  }
  return count > 0 ? count : 0;
}

}  // namespace sn
