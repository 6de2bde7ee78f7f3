// Screening of a channel's samples before the noise analysis (docs/theory.md,
// "Real sensors"): the output resolution (LSB) and number of distinct values,
// outliers by a robust rule, shocks (runs of outliers), and warm-up drift.
//
// Outlier rule. The baseline is the median of each block of 256 samples (slow
// bias variation is flat over a block; a block median has a std of 0.08 sigma
// for Gaussian noise), the residual r = y - baseline, the robust sigma
// 1.4826 MAD(r) (at least LSB / sqrt(12) for quantized data, whose MAD can be 0)
// over the residuals of whole blocks spread evenly over the record, ~1e6 of
// them. A block's median is found only where |mean - median| <= mean |y - mean|
// leaves room for an outlier or for the record's largest residual.
// A sample is an outlier when |r| > z sigma with z chosen so that a Gaussian
// record of n samples holds 0.01 of them in expectation:
// z = Phi^-1(1 - 0.005 / n) (5.7 at n = 1e6, 6.4 at 1e8).
// Shocks: runs of outliers no more than 10 samples apart and at least 5 long.
//
// Robust mode (CleanOutliers) replaces each outlier by its block median plus a
// Gaussian draw of the robust sigma (seeded, so a run is reproducible): the
// white level of the Gaussian core is kept unbiased (replacing by the median
// alone would lower the per-sample variance by the outlier fraction).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace sn {

struct Resolution {
  long long distinct = 0;        ///< distinct values (counted up to max_distinct + 1)
  bool distinct_capped = false;  ///< more than max_distinct distinct values
  double lsb = 0.0;              ///< smallest step between distinct values [units]; 0 when not quantized
  bool quantized = false;        ///< every step between neighbouring values is a whole multiple of lsb
};

/// Distinct values and the output resolution. O(n) expected (hash of the values).
Resolution EstimateResolution(std::span<const double> y, long long max_distinct = 65536);

struct Shock {
  long long first = 0;      ///< first sample index
  long long samples = 0;    ///< length of the run
  double peak_sigma = 0.0;  ///< largest |r| / sigma in the run
};

struct OutlierScan {
  double robust_sigma = 0.0;     ///< 1.4826 MAD of the residuals [units]
  double threshold_sigma = 0.0;  ///< z of the rule
  long long count = 0;
  double fraction = 0.0;
  double largest_sigma = 0.0;              ///< largest |r| / robust sigma of the record
  double expected_gaussian = 0.01;         ///< outliers a Gaussian record would hold
  std::vector<long long> first_positions;  ///< up to 10 indices
  std::vector<Shock> shocks;               ///< up to 20, in order
  /// The fraction is far above Gaussian: at least 10 outliers and 1e-4 of the
  /// samples (1e4 times the Gaussian expectation); robust mode is then on by default.
  [[nodiscard]] bool far_above_gaussian() const { return count >= 10 && fraction >= 1e-4; }
};

/// `threads` split the block medians (the result does not depend on them).
OutlierScan ScanOutliers(std::span<const double> y, double lsb = 0.0, int threads = 1);

/// ScanOutliers in two steps, for a record screened in blocks (docs/streaming.md):
/// the rule (robust sigma of `y`, the threshold for a record of
/// record_samples) and its application to a stretch whose first sample is
/// record index first_index (counts, positions, shocks of that stretch; a
/// shock across two stretches is reported as two). ScanOutliers(y) is
/// ApplyOutlierRule(y, OutlierRule(y, lsb, y.size()), 0).
OutlierScan OutlierRule(std::span<const double> y, double lsb, long long record_samples, int threads = 1);
OutlierScan ApplyOutlierRule(std::span<const double> y, const OutlierScan& rule, long long first_index,
                             int threads = 1);
/// Adds a later stretch's counts, positions and shocks to `total` (its
/// fraction is the caller's: count over the record's samples).
void MergeOutlierScan(OutlierScan& total, const OutlierScan& part);

/// Replaces the outliers of `scan`'s rule in place (see the file comment);
/// returns how many were replaced.
long long CleanOutliers(std::span<double> y, const OutlierScan& scan, std::uint64_t seed = 1, int threads = 1);

struct WarmupDrift {
  double window_s = 0.0;      ///< the first part tested (a tenth of the record, at most 30 min)
  double change = 0.0;        ///< fitted linear change of the mean over the window [units]
  double change_sigma = 0.0;  ///< its standard error from the rest of the record's block-mean scatter
  bool significant = false;   ///< |change| > 4 sigma
};

/// Trend test over the first part of the record: a least-squares line through
/// 20 block means of the window, its change compared with the scatter of
/// equally long blocks in the rest of the record (which includes the sensor's
/// own slow noise, so ordinary bias wander does not count as warm-up).
WarmupDrift TestWarmupDrift(std::span<const double> y, double sample_rate_hz);

/// TestWarmupDrift of a record that arrives in blocks: the same windows and
/// part means, equal to it on the joined blocks.
class WarmupDriftStream {
 public:
  WarmupDriftStream(long long record_samples, double sample_rate_hz);
  void Add(std::span<const double> y);
  [[nodiscard]] WarmupDrift Finish() const;

 private:
  static constexpr int kParts = 20;
  WarmupDrift result_;
  long long window_ = 0;
  long long part_ = 0;
  bool active_ = false;
  long long seen_ = 0;
  std::array<double, kParts> part_sums_{};
  double sum_squares_ = 0.0;
  int later_ = 0;
};

}  // namespace sn
