#include "analyzers/tau_grid.h"
#include "lib/message_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>

namespace sn {

std::string_view TauGridKindName(TauGridKind kind) {
  switch (kind) {
    case TauGridKind::kOctave:
      return "octave";
    case TauGridKind::kDecade:
      return "decade";
    case TauGridKind::kAll:
      return "all";
    case TauGridKind::kPerDecade:
      return "per_decade";
  }
  return "unknown";
}

Expected<TauGridKind> ParseTauGrid(std::string_view text, int* taus_per_decade) {
  if (text == "octave") return TauGridKind::kOctave;
  if (text == "decade") return TauGridKind::kDecade;
  if (text == "all") return TauGridKind::kAll;
  int k = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), k);
  if (ec == std::errc() && ptr == text.data() + text.size() && k > 0 && k <= 1000) {
    if (taus_per_decade != nullptr) *taus_per_decade = k;
    return TauGridKind::kPerDecade;
  }
  return UsageError("--taus " + Quote(text) +
                    ": expected octave, decade, all or an integer K in [1, 1000] (K per decade)");
}

long long MaxAveragingFactor(AllanStatistic statistic, long long rate_samples) {
  if (rate_samples <= 0) return 0;
  return rate_samples / StopRatio(statistic);
}

namespace {

// Candidate factors of the grid kind up to `limit` (inclusive), increasing.
std::vector<long long> Candidates(TauGridKind kind, int per_decade, long long limit) {
  std::vector<long long> out;
  switch (kind) {
    case TauGridKind::kOctave:
      for (long long m = 1; m <= limit; m *= 2) out.push_back(m);
      break;
    case TauGridKind::kDecade:
      for (long long decade = 1; decade <= limit; decade *= 10) {
        for (long long f : {1LL, 2LL, 4LL}) {
          if (f * decade <= limit) out.push_back(f * decade);
        }
      }
      break;
    case TauGridKind::kAll:
      out.reserve(static_cast<std::size_t>(std::min<long long>(limit, 1 << 20)));
      for (long long m = 1; m <= limit; ++m) out.push_back(m);
      break;
    case TauGridKind::kPerDecade:
      for (long long k = 0;; ++k) {
        const double value = std::round(std::pow(10.0, static_cast<double>(k) / per_decade));
        if (value > static_cast<double>(limit)) break;
        const auto m = static_cast<long long>(value);
        if (out.empty() || m > out.back()) out.push_back(m);
      }
      break;
  }
  return out;
}

}  // namespace

Expected<TauGrid> MakeTauGrid(TauGridKind kind, int taus_per_decade, AllanStatistic statistic, long long rate_samples) {
  if (kind == TauGridKind::kPerDecade && taus_per_decade < 1) {
    return UsageError("taus_per_decade = " + std::to_string(taus_per_decade) + "; required > 0");
  }
  TauGrid grid;
  grid.max_m = MaxAveragingFactor(statistic, rate_samples);
  if (grid.max_m < 1) {
    return InputError(std::to_string(rate_samples) + " samples are too few for " +
                      std::string(AllanStatisticName(statistic)) + ": it needs at least " +
                      std::to_string(StopRatio(statistic)) + " (m <= n/" + std::to_string(StopRatio(statistic)) + ")");
  }
  grid.m = Candidates(kind, taus_per_decade, grid.max_m);
  if (kind == TauGridKind::kAll) {
    // "Every m" of a naive request would run to n - 1.
    grid.clipped = std::max<long long>(0, rate_samples - 1 - grid.max_m);
  } else {
    grid.clipped = static_cast<long long>(Candidates(kind, taus_per_decade, rate_samples - 1).size() - grid.m.size());
  }
  if (grid.clipped > 0) {
    grid.first_clipped =
        kind == TauGridKind::kAll ? grid.max_m + 1 : Candidates(kind, taus_per_decade, rate_samples - 1)[grid.m.size()];
  }
  return grid;
}

Expected<TauGrid> MakeTauGridFromFactors(std::vector<long long> factors, AllanStatistic statistic,
                                         long long rate_samples) {
  TauGrid grid;
  grid.max_m = MaxAveragingFactor(statistic, rate_samples);
  std::sort(factors.begin(), factors.end());
  factors.erase(std::unique(factors.begin(), factors.end()), factors.end());
  for (long long m : factors) {
    if (m < 1) return InputError("averaging factor m = " + std::to_string(m) + "; required >= 1");
    if (m > grid.max_m) {
      if (grid.clipped == 0) grid.first_clipped = m;
      ++grid.clipped;
    } else {
      grid.m.push_back(m);
    }
  }
  if (grid.m.empty()) {
    return InputError("no averaging factor fits " + std::to_string(rate_samples) + " samples for " +
                      std::string(AllanStatisticName(statistic)) + " (largest allowed m = " +
                      std::to_string(grid.max_m) + " = n/" + std::to_string(StopRatio(statistic)) + ")");
  }
  return grid;
}

}  // namespace sn
