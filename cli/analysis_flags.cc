#include <cmath>
#include <cstdlib>
#include "cli/analysis_flags.h"
#include "cli/flag_checks.h"
#include "lib/message_text.h"

namespace sn::cli {

void RecordingFlags::Add(CLI::App& app) {
  app.add_option("--dataset", datasets, "dataset to analyse (repeatable; default /gyro and /accel)");
  app.add_option("--rate", rate_hz, "sample rate [Hz] when the file has none")
      ->check(FiniteNumber(FlagBound::kPositive));
  app.add_flag("--allow-gaps", allow_gaps, "analyse despite time gaps (the samples are taken as regular)");
}

RecordingOptions RecordingFlags::ToOptions() const {
  RecordingOptions o;
  o.datasets = datasets;
  o.rate_hz = rate_hz;
  o.allow_gaps = allow_gaps;
  return o;
}

void AnalysisFlags::Add(CLI::App& app) {
  app.add_option("--taus", taus, "tau grid: octave, decade, all, or K (log-spaced per decade)")->capture_default_str();
  app.add_option("--stats", stats, "Allan statistics, comma separated: oadev,adev,mdev,ohdev,totdev (the first is fitted)")
      ->capture_default_str();
  app.add_option("--confidence", confidence, "two-sided confidence of the ADEV bounds")
      ->check(FiniteNumber(FlagBound::kPositive))->capture_default_str();
  app.add_option("--psd-segment", psd_segment_s, "Welch segment length [s] (default: 2^16 samples or less)")
      ->check(FiniteNumber(FlagBound::kNonNegative));
  app.add_option("--psd-window", psd_window, "hann, hamming, blackman-harris, flat-top")->capture_default_str();
  app.add_option("--psd-overlap", psd_overlap, "Welch segment overlap in [0, 1)")
      ->check(FiniteNumber(FlagBound::kNonNegative))->capture_default_str();
  app.add_option("--detrend", detrend, "per-segment detrend: none, mean, linear")->capture_default_str();
  app.add_flag("--no-lines", no_lines, "skip the FFT line search");
  app.add_flag("--phase", phase, "the samples are phase (angle, clock time error), not rate");
  app.add_flag("--robust", robust,
               "replace outliers (robust rule, docs/theory.md) before the analysis; on by default when a channel's "
               "outlier fraction is far above Gaussian");
  app.add_flag("--no-robust", no_robust, "never replace outliers (they are still counted and reported)");
  app.add_option("--skip-start", skip_start_s, "leave out the first S seconds (warm-up)")
      ->check(FiniteNumber(FlagBound::kNonNegative));
  app.add_option("--exclude", exclude,
                 "leave out the stretch T0:T1 [s from the first sample] (repeatable); the kept stretches are joined "
                 "end to end (docs/commands.md)");
}

Expected<AnalysisOptions> AnalysisFlags::ToOptions() const {
  AnalysisOptions o;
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

nlohmann::json AnalysisFlags::Describe() const {
  return {{"taus", taus},           {"stats", stats},           {"confidence", confidence},
          {"psd_segment_s", psd_segment_s}, {"psd_window", psd_window}, {"psd_overlap", psd_overlap},
          {"detrend", detrend},     {"lines", !no_lines},       {"phase_input", phase},
          {"robust", robust ? "on" : (no_robust ? "off" : "auto")},
          {"skip_start_s", skip_start_s}, {"exclude", exclude}};
}

}  // namespace sn::cli
