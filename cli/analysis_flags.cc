#include "cli/analysis_flags.h"
#include <cmath>
#include <cstdlib>
#include "cli/flag_checks.h"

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
  app.add_option("--stats", stats,
                 "Allan statistics, comma separated: oadev,adev,mdev,ohdev,totdev (the first is fitted)")
      ->capture_default_str();
  app.add_option("--confidence", confidence, "two-sided confidence of the ADEV bounds")
      ->check(FiniteNumber(FlagBound::kPositive))
      ->capture_default_str();
  app.add_option("--psd-segment", psd_segment_s, "Welch segment length [s] (default: 2^16 samples or less)")
      ->check(FiniteNumber(FlagBound::kNonNegative));
  app.add_option("--psd-window", psd_window, "hann, hamming, blackman-harris, flat-top")->capture_default_str();
  app.add_option("--psd-overlap", psd_overlap, "Welch segment overlap in [0, 1)")
      ->check(FiniteNumber(FlagBound::kNonNegative))
      ->capture_default_str();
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

}  // namespace sn::cli
