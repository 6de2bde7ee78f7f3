#include "analyzers/sample_screening.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "lib/chi_square.h"
#include "lib/interrupt.h"
#include "lib/parallel.h"
#include "lib/random.h"

namespace sn {
namespace {

constexpr std::size_t kBlock = 256;

double MedianOf(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

std::span<const double> Block(std::span<const double> y, std::size_t b) {
  const std::size_t start = b * kBlock;
  return y.subspan(start, std::min(kBlock, y.size() - start));
}

std::size_t BlockCount(std::span<const double> y) { return (y.size() + kBlock - 1) / kBlock; }

// What a block's mean says about its median m without finding it: for any
// sample set, |mean - m| <= mean |y - mean| (|E[y] - m| <= E|y - m| <=
// E|y - mean|, a median minimising E|y - c|; either middle element of an
// even block is one). So every |y_i - m| lies within mean_abs of
// |y_i - mean|, and a block whose farthest sample from its mean, plus
// mean_abs, stays below the rule's limit holds no outlier and cannot hold
// the record's largest residual unless its bound reaches the others'.
struct BlockBound {
  double mean = 0.0;
  double mean_abs = 0.0;  // mean |y - mean|
  double farthest = 0.0;  // max |y - mean|
  bool finite = true;
  double Upper() const { return farthest + mean_abs; }
  double Lower() const { return farthest - mean_abs; }
};

std::vector<BlockBound> BlockBounds(std::span<const double> y, int threads) {
  std::vector<BlockBound> bounds(BlockCount(y));
  ParallelRanges(bounds.size(), threads, [&](std::size_t, std::size_t first, std::size_t last) {
    for (std::size_t b = first; b < last; ++b) {
      if ((b & 1023) == 0) ThrowIfInterrupted();
      const auto block = Block(y, b);
      double sum = 0.0;
      for (double v : block) sum += v;
      BlockBound& out = bounds[b];
      out.mean = sum / static_cast<double>(block.size());
      double abs_sum = 0.0, farthest = 0.0;
      for (double v : block) {
        const double d = std::abs(v - out.mean);
        abs_sum += d;
        farthest = std::max(farthest, d);
      }
      out.mean_abs = abs_sum / static_cast<double>(block.size());
      out.farthest = farthest;
      out.finite = std::isfinite(out.mean) && std::isfinite(abs_sum);
    }
  });
  return bounds;
}

// The blocks whose bound reaches `reach` (at most the rule's limit), and
// those with a non-finite sample (no bound): the only ones that may hold a
// residual of at least `reach`. The margin covers the rounding of the bounds
// (1e-9 relative, far above it).
std::vector<std::size_t> BlocksReaching(const std::vector<BlockBound>& bounds, double reach, double limit) {
  std::vector<std::size_t> out;
  for (std::size_t b = 0; b < bounds.size(); ++b) {
    const BlockBound& bound = bounds[b];
    const double margin = 1e-9 * (std::abs(bound.mean) + bound.farthest + limit);
    if (!bound.finite || bound.Upper() + margin >= reach) out.push_back(b);
  }
  return out;
}

// The blocks whose median the rule's application needs: those that may hold
// an outlier or the record's largest residual (at least the largest Lower()).
std::vector<std::size_t> BlocksToResolve(const std::vector<BlockBound>& bounds, double limit) {
  double largest_lower = 0.0;
  for (const BlockBound& b : bounds)
    if (b.finite) largest_lower = std::max(largest_lower, b.Lower());
  return BlocksReaching(bounds, std::min(limit, largest_lower), limit);
}

// Medians of the listed blocks (medians[i] of blocks[i]); the blocks are
// independent, so `threads` split them without changing a bit.
std::vector<double> MediansOf(std::span<const double> y, const std::vector<std::size_t>& blocks, int threads) {
  std::vector<double> medians(blocks.size());
  ParallelRanges(blocks.size(), threads, [&](std::size_t, std::size_t first, std::size_t last) {
    std::vector<double> work;
    for (std::size_t i = first; i < last; ++i) {
      if ((i & 255) == 0) ThrowIfInterrupted();
      const auto block = Block(y, blocks[i]);
      work.assign(block.begin(), block.end());
      medians[i] = MedianOf(work);
    }
  });
  return medians;
}

// The change of a least-squares line through `parts` means of y over its span.
double LinearChange(std::span<const double> y, int parts) {
  const std::size_t len = y.size() / static_cast<std::size_t>(parts);
  if (len == 0) return 0.0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int p = 0; p < parts; ++p) {
    double mean = 0.0;
    for (std::size_t i = 0; i < len; ++i) mean += y[static_cast<std::size_t>(p) * len + i];
    mean /= static_cast<double>(len);
    const double x = (p + 0.5) / parts;
    sx += x, sy += mean, sxx += x * x, sxy += x * mean;
  }
  const double n = parts;
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);  // slope per unit span = change over the span
}

}  // namespace

Resolution EstimateResolution(std::span<const double> y, long long max_distinct) {
  Resolution r;
  std::unordered_set<double> values;
  for (double v : y) {
    if (!std::isfinite(v)) continue;
    values.insert(v);
    if (static_cast<long long>(values.size()) > max_distinct) {
      r.distinct_capped = true;
      break;
    }
  }
  r.distinct = static_cast<long long>(values.size());
  if (r.distinct_capped || r.distinct < 2) return r;
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < sorted.size(); ++i) step = std::min(step, sorted[i] - sorted[i - 1]);
  // Values converted from integer counts carry rounding of a few ulps: a gap is a
  // whole multiple of the step to 1e-6 of the step.
  bool whole = step > 0.0;
  for (std::size_t i = 1; i < sorted.size() && whole; ++i) {
    const double k = (sorted[i] - sorted[i - 1]) / step;
    whole = std::abs(k - std::round(k)) < 1e-6 * std::max(1.0, k);
  }
  // Quantized: whole multiples and far fewer values than samples would give.
  r.quantized = whole && static_cast<double>(r.distinct) < 0.1 * static_cast<double>(y.size());
  if (r.quantized) {
    // The mean step over the span refines the smallest one (rounding of the smallest gap).
    const double span = sorted.back() - sorted.front();
    r.lsb = span / std::round(span / step);
  }
  return r;
}

namespace {

// The robust sigma from the residuals of whole blocks spread evenly over the
// record, up to ~1e6 residuals (every block of a record up to ~1e6 samples):
// the MAD of 1e6 Gaussian residuals is within 0.2 % (1 sigma) of its limit,
// so the threshold's false-alarm rate does not depend on which blocks serve.
OutlierScan RuleOf(std::span<const double> y, double lsb, long long record_samples, int threads) {
  OutlierScan out;
  constexpr std::size_t kResiduals = 1000000;
  const std::size_t blocks = BlockCount(y);
  const std::size_t stride = std::max<std::size_t>(1, blocks / ((kResiduals + kBlock - 1) / kBlock));
  std::vector<std::size_t> chosen;
  for (std::size_t b = 0; b < blocks; b += stride) chosen.push_back(b);
  const std::vector<double> medians = MediansOf(y, chosen, threads);
  std::vector<double> abs_r;
  abs_r.reserve(chosen.size() * kBlock);
  for (std::size_t i = 0; i < chosen.size(); ++i)
    for (double v : Block(y, chosen[i])) abs_r.push_back(std::abs(v - medians[i]));
  out.robust_sigma = std::max(1.4826 * MedianOf(abs_r), lsb / std::sqrt(12.0));
  out.threshold_sigma =
      NormalQuantile(1.0 - 0.5 * out.expected_gaussian / static_cast<double>(std::max<long long>(record_samples, 1)));
  return out;
}

}  // namespace

OutlierScan OutlierRule(std::span<const double> y, double lsb, long long record_samples, int threads) {
  if (y.size() < 2 * kBlock) return OutlierScan{};
  return RuleOf(y, lsb, record_samples, threads);
}

// Only the blocks BlocksToResolve lists are looked at sample by sample (the
// others hold no outlier and not the largest residual), in order, so counts,
// positions and shocks are those of a pass over every sample.
OutlierScan ApplyOutlierRule(std::span<const double> y, const OutlierScan& rule, long long first_index, int threads) {
  OutlierScan out;
  out.robust_sigma = rule.robust_sigma;
  out.threshold_sigma = rule.threshold_sigma;
  out.expected_gaussian = rule.expected_gaussian;
  const std::size_t n = y.size();
  if (n == 0 || !(out.robust_sigma > 0.0)) return out;
  const double limit = out.threshold_sigma * out.robust_sigma;
  const std::vector<std::size_t> blocks = BlocksToResolve(BlockBounds(y, threads), limit);
  const std::vector<double> medians = MediansOf(y, blocks, threads);
  Shock run;
  long long last = -1000;
  auto close_run = [&] {
    if (run.samples >= 5 && out.shocks.size() < 20) out.shocks.push_back(run);
    run = Shock{};
  };
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::size_t start = blocks[k] * kBlock;
    const auto block = Block(y, blocks[k]);
    for (std::size_t j = 0; j < block.size(); ++j) {
      const double z = std::abs(block[j] - medians[k]) / out.robust_sigma;
      if (!std::isfinite(z)) continue;
      out.largest_sigma = std::max(out.largest_sigma, z);
      if (z * out.robust_sigma <= limit) continue;
      ++out.count;
      const auto at = first_index + static_cast<long long>(start + j);
      if (out.first_positions.size() < 10) out.first_positions.push_back(at);
      if (at - last > 10) {
        close_run();
        run.first = at;
      }
      run.samples = at - run.first + 1;
      run.peak_sigma = std::max(run.peak_sigma, z);
      last = at;
    }
  }
  close_run();
  out.fraction = static_cast<double>(out.count) / static_cast<double>(n);
  return out;
}

void MergeOutlierScan(OutlierScan& total, const OutlierScan& part) {
  total.count += part.count;
  total.largest_sigma = std::max(total.largest_sigma, part.largest_sigma);
  for (long long p : part.first_positions)
    if (total.first_positions.size() < 10) total.first_positions.push_back(p);
  for (const Shock& s : part.shocks)
    if (total.shocks.size() < 20) total.shocks.push_back(s);
}

OutlierScan ScanOutliers(std::span<const double> y, double lsb, int threads) {
  if (y.size() < 2 * kBlock) return OutlierScan{};
  return ApplyOutlierRule(y, RuleOf(y, lsb, static_cast<long long>(y.size()), threads), 0, threads);
}

long long CleanOutliers(std::span<double> y, const OutlierScan& scan, std::uint64_t seed, int threads) {
  if (!(scan.robust_sigma > 0.0)) return 0;
  const double limit = scan.threshold_sigma * scan.robust_sigma;
  // Only a block that may hold an outlier needs its median (BlockBound);
  // the draws come in sample order, so the replacements are those of a pass
  // over every sample.
  const std::vector<std::size_t> blocks = BlocksReaching(BlockBounds(y, threads), limit, limit);
  const std::vector<double> medians = MediansOf(y, blocks, threads);
  NormalStream normal(seed, 0x6f75746c69657273ULL);  // "outliers"
  long long replaced = 0;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const std::size_t start = blocks[k] * kBlock, end = std::min(y.size(), start + kBlock);
    const double base = medians[k];
    for (std::size_t i = start; i < end; ++i) {
      if (!(std::abs(y[i] - base) > limit)) continue;
      y[i] = base + scan.robust_sigma * normal.Next();
      ++replaced;
    }
  }
  return replaced;
}

WarmupDrift TestWarmupDrift(std::span<const double> y, double sample_rate_hz) {
  WarmupDrift out;
  const double duration = static_cast<double>(y.size()) / sample_rate_hz;
  out.window_s = std::min(duration / 10.0, 1800.0);
  const auto window = static_cast<std::size_t>(out.window_s * sample_rate_hz);
  if (window < 200 || y.size() < 4 * window) return out;
  out.change = LinearChange(y.first(window), 20);
  double sum = 0.0;
  int count = 0;
  for (std::size_t start = window; start + window <= y.size(); start += window, ++count) {
    const double c = LinearChange(y.subspan(start, window), 20);
    sum += c * c;
  }
  if (count < 3) return out;
  out.change_sigma = std::sqrt(sum / count);
  out.significant = std::abs(out.change) > 4.0 * out.change_sigma;
  return out;
}

WarmupDriftStream::WarmupDriftStream(long long record_samples, double sample_rate_hz) {
  result_.window_s = std::min(static_cast<double>(record_samples) / sample_rate_hz / 10.0, 1800.0);
  window_ = static_cast<long long>(result_.window_s * sample_rate_hz);
  active_ = window_ >= 200 && record_samples >= 4 * window_;
  part_ = window_ / kParts;
}

void WarmupDriftStream::Add(std::span<const double> y) {
  if (!active_ || part_ == 0) return;
  std::size_t i = 0;
  while (i < y.size()) {
    // The run of samples up to the end of the current part (or window).
    const long long in_window = seen_ % window_;
    const long long part = in_window / part_;
    const long long part_end = part < kParts ? (part + 1) * part_ : window_;
    const auto run =
        static_cast<std::size_t>(std::min<long long>(part_end - in_window, static_cast<long long>(y.size() - i)));
    if (part < kParts) {
      double& sum = part_sums_[static_cast<std::size_t>(part)];
      for (std::size_t k = 0; k < run; ++k) sum += y[i + k];
    }
    i += run;
    seen_ += static_cast<long long>(run);
    if (seen_ % window_ != 0) continue;
    // A whole window: the change of the line through its part means (as LinearChange).
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (int p = 0; p < kParts; ++p) {
      const double mean = part_sums_[static_cast<std::size_t>(p)] / static_cast<double>(part_);
      const double x = (p + 0.5) / kParts;
      sx += x, sy += mean, sxx += x * x, sxy += x * mean;
    }
    const double n = kParts;
    const double change = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    if (seen_ == window_) {
      result_.change = change;
    } else {
      sum_squares_ += change * change;
      ++later_;
    }
    part_sums_.fill(0.0);
  }
}

WarmupDrift WarmupDriftStream::Finish() const {
  WarmupDrift out = result_;
  if (!active_ || later_ < 3) return out;
  out.change_sigma = std::sqrt(sum_squares_ / later_);
  out.significant = std::abs(out.change) > 4.0 * out.change_sigma;
  return out;
}

}  // namespace sn
