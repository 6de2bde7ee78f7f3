#include "workbench/analysis_settings.h"

#include <cmath>
#include <cstdlib>

#include "analyzers/window.h"
#include "lib/message_text.h"
#include "lib/parallel.h"

namespace sn {

Expected<AnalysisOptions> AnalysisSettings::ToOptions() const {
  AnalysisOptions o;
  // The command line checks these as it parses; a caller of the library may not.
  if (!std::isfinite(confidence) || !(confidence > 0.0)) return UsageError("--confidence must be > 0 and < 1");
  if (!std::isfinite(psd_segment_s) || !std::isfinite(psd_overlap) || psd_overlap < 0.0)
    return UsageError("--psd-segment/--psd-overlap: finite numbers, the overlap in [0, 1)");
  if (!std::isfinite(skip_start_s) || skip_start_s < 0.0) return UsageError("--skip-start must be >= 0 s");
  int per_decade = 0;
  auto grid = ParseTauGrid(taus, &per_decade);
  if (!grid) return UsageError(grid.error().message);
  o.allan.grid = *grid;
  if (per_decade > 0) o.allan.taus_per_decade = per_decade;
  o.allan.confidence = confidence;
  o.allan.phase_input = phase;
  if (auto ok = o.allan.Validate(); !ok) return UsageError("--confidence/--taus: " + ok.error().message);
  o.statistics.clear();
  std::size_t start = 0;
  while (start <= stats.size()) {
    const std::size_t end = std::min(stats.find(',', start), stats.size());
    auto s = ParseAllanStatistic(stats.substr(start, end - start));
    if (!s) return UsageError("--stats " + Quote(stats) + ": " + s.error().message);
    o.statistics.push_back(*s);
    start = end + 1;
  }
  auto window = ParseWindowKind(psd_window);
  if (!window) return UsageError("--psd-window: " + window.error().message);
  auto d = ParseDetrend(detrend);
  if (!d) return UsageError("--detrend: " + d.error().message);
  o.welch.window = *window;
  o.welch.overlap = psd_overlap;
  o.welch.detrend = *d;
  o.welch.segment_s = psd_segment_s;
  if (psd_segment_s < 0) return UsageError("--psd-segment must be > 0 s");
  if (auto ok = o.welch.Validate(); !ok) return UsageError("--psd-*: " + ok.error().message);
  o.find_lines = !no_lines;
  if (robust && no_robust) return UsageError("--robust and --no-robust exclude each other");
  o.robust = robust ? RobustMode::kOn : (no_robust ? RobustMode::kOff : RobustMode::kAuto);
  if (skip_start_s > 0.0) o.cuts.push_back({0.0, skip_start_s});
  for (const std::string& e : exclude) {
    const std::size_t colon = e.find(':');
    char* end0 = nullptr;
    char* end1 = nullptr;
    const double t0 = colon == std::string::npos ? 0.0 : std::strtod(e.c_str(), &end0);
    const double t1 = colon == std::string::npos ? 0.0 : std::strtod(e.c_str() + colon + 1, &end1);
    if (colon == std::string::npos || end0 != e.c_str() + colon || end1 == e.c_str() + colon + 1 || *end1 != '\0' ||
        !std::isfinite(t0) || !std::isfinite(t1) || t0 < 0.0 || !(t1 > t0))
      return UsageError("--exclude " + Quote(e) + ": expected T0:T1 in seconds with 0 <= T0 < T1");
    o.cuts.push_back({t0, t1});
  }
  return o;
}

nlohmann::json AnalysisSettings::Describe() const {
  return {{"taus", taus},
          {"stats", stats},
          {"confidence", confidence},
          {"psd_segment_s", psd_segment_s},
          {"psd_window", psd_window},
          {"psd_overlap", psd_overlap},
          {"detrend", detrend},
          {"lines", !no_lines},
          {"phase_input", phase},
          {"robust", robust ? "on" : (no_robust ? "off" : "auto")},
          {"skip_start_s", skip_start_s},
          {"exclude", exclude}};
}

nlohmann::json FitSettings::Describe() const {
  return {{"model", model}, {"max_gm", max_gm}, {"bootstrap", bootstrap},
          {"seed", seed},   {"refine", refine}, {"selection", selection}};
}

Expected<FitOptions> FitSettings::ToOptions() const {
  FitOptions o;
  o.auto_select = model == "auto";
  if (!o.auto_select) {
    auto spec = ParseModelSpec(model);
    if (!spec) return UsageError("--model: " + spec.error().message);
    o.spec = *spec;
  }
  if (max_gm < 0 || max_gm > 3) return UsageError("--max-gm must be between 0 and 3");
  if (bootstrap < 0) return UsageError("--bootstrap must be >= 0");
  o.max_gauss_markov = max_gm;
  o.bootstrap = bootstrap;
  o.bootstrap_seed = seed;
  o.refine_by_likelihood = refine;
  if (selection != "likelihood" && selection != "allan")
    return UsageError("--selection must be 'likelihood' or 'allan', not '" + selection + "'");
  o.select_by_likelihood = selection == "likelihood";
  // Replicates are independent: the results do not depend on the thread count.
  o.bootstrap_threads = bootstrap_threads > 0 ? bootstrap_threads : DefaultJobs();
  if (auto ok = o.Validate(); !ok) return UsageError(ok.error().message);
  return o;
}

}  // namespace sn
