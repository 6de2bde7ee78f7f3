#include "analyzers/blocked_phase.h"

#include <algorithm>

#include "analyzers/allan_kernels.h"
#include "lib/interrupt.h"

namespace sn {

BlockedPhase::BlockedPhase(std::span<const double> rate) : rate_(rate), mean_(AccurateMean(rate)) {
  const long long n = static_cast<long long>(rate.size());
  checkpoints_.reserve(static_cast<std::size_t>(n / kCheckpointSpacing + 1));
  long double acc = 0.0L;
  checkpoints_.push_back(0.0L);
  for (long long b = 0; b + kCheckpointSpacing <= n; b += kCheckpointSpacing) {
    ThrowIfInterrupted();
    double s = 0.0;
    for (long long i = b; i < b + kCheckpointSpacing; ++i) s += rate[static_cast<std::size_t>(i)] - mean_;
    acc += static_cast<long double>(s);
    checkpoints_.push_back(acc);
  }
}

void BlockedPhase::Start(long long i, double& hi, double& lo) const {
  const long long j = i / kCheckpointSpacing;
  const long double c = checkpoints_[static_cast<std::size_t>(j)];
  double s = 0.0;
  for (long long t = j * kCheckpointSpacing; t < i; ++t) s += rate_[static_cast<std::size_t>(t)] - mean_;
  const long double x = c + static_cast<long double>(s);
  hi = static_cast<double>(x);
  lo = static_cast<double>(x - static_cast<long double>(hi));
}

void BlockedPhase::Values(long long first, std::span<double> out) const {
  const std::size_t len = out.size();
  if (len == 0) return;
  double hi = 0.0, lo = 0.0;
  Start(first, hi, lo);
  const double* y = rate_.data() + first;
  // x[first + j] - x[first] = sum of y - mean over [first, first + j): the
  // inclusive prefix sums of the len - 1 samples, written from v[1], in
  // independent segments (no long chain of dependent additions), then each
  // segment's offset; the remainder continues the last segment.
  double* v = out.data();
  v[0] = 0.0;
  const std::size_t count = len - 1;
  double* w = v + 1;
  const std::size_t seg = count / 4;
  if (seg >= 16) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (std::size_t k = 0; k < seg; ++k) {
      w[k] = (s0 += y[k] - mean_);
      w[seg + k] = (s1 += y[seg + k] - mean_);
      w[2 * seg + k] = (s2 += y[2 * seg + k] - mean_);
      w[3 * seg + k] = (s3 += y[3 * seg + k] - mean_);
    }
    for (std::size_t k = 4 * seg; k < count; ++k) w[k] = (s3 += y[k] - mean_);
    // Each segment's offset and the start, in one pass: x = hi + (lo + (offset + local)).
    const double o1 = s0, o2 = s0 + s1, o3 = (s0 + s1) + s2;
    v[0] = hi + lo;
    for (std::size_t k = 0; k < seg; ++k) {
      w[k] = hi + (lo + w[k]);
      w[seg + k] = hi + (lo + (w[seg + k] + o1));
      w[2 * seg + k] = hi + (lo + (w[2 * seg + k] + o2));
    }
    for (std::size_t k = 3 * seg; k < count; ++k) w[k] = hi + (lo + (w[k] + o3));
    return;
  }
  double acc = 0.0;
  for (std::size_t k = 0; k < count; ++k) w[k] = (acc += y[k] - mean_);
  for (std::size_t j = 0; j < len; ++j) v[j] = hi + (lo + v[j]);
}

std::vector<double> BlockedPhase::Sums(long long m, long long count) const {
  std::vector<double> out(static_cast<std::size_t>(count));
  if (m < kCheckpointSpacing) {
    // Short sums: the phase over [0, count m] in windows, every m-th point.
    constexpr long long kWindow = 16384;
    std::vector<double> x;
    double previous = 0.0;  // x[0]
    for (long long k0 = 0; k0 < count; k0 += kWindow / m) {
      const long long k1 = std::min(count, k0 + kWindow / m);
      x.resize(static_cast<std::size_t>((k1 - k0) * m + 1));
      Values(k0 * m, x);
      previous = x[0];
      for (long long k = k0; k < k1; ++k) {
        const double next = x[static_cast<std::size_t>((k + 1 - k0) * m)];
        out[static_cast<std::size_t>(k)] = next - previous;
        previous = next;
      }
    }
    return out;
  }
  // Long sums: each end from its checkpoint (at most kCheckpointSpacing - 1 samples).
  double hi0 = 0.0, lo0 = 0.0;
  Start(0, hi0, lo0);
  for (long long k = 0; k < count; ++k) {
    double hi1 = 0.0, lo1 = 0.0;
    Start((k + 1) * m, hi1, lo1);
    out[static_cast<std::size_t>(k)] = (hi1 - hi0) + (lo1 - lo0);
    hi0 = hi1;
    lo0 = lo1;
  }
  return out;
}

}  // namespace sn
