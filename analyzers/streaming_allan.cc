#include "analyzers/streaming_allan.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "analyzers/allan_statistic.h"
#include "analyzers/noise_identification.h"

namespace sn {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

long long LargestExact(std::span<const long long> factors, long long exact_limit) {
  long long largest = 0;
  for (long long m : factors)
    if (m <= exact_limit) largest = std::max(largest, m);
  return largest;
}

bool AnyStrided(std::span<const long long> factors, long long exact_limit) {
  return std::any_of(factors.begin(), factors.end(), [&](long long m) { return m > exact_limit; });
}

}  // namespace

OverlappingAllanStream::OverlappingAllanStream(long long n_rate, std::vector<long long> factors, long long exact_limit,
                                               long long stride, long long block)
    : n_rate_(n_rate),
      factors_(std::move(factors)),
      exact_limit_(exact_limit),
      stride_(std::max<long long>(1, stride)),
      block_(std::max<long long>(1, block)) {
  window_ = std::max<long long>(1, 2 * LargestExact(factors_, exact_limit_));
  buffer_.assign(static_cast<std::size_t>(window_ + block_ + 1), 0.0);
  kept_ = 1;  // x_0 = 0
  exact_sums_.assign(factors_.size(), 0.0L);
  id_sums_.resize(factors_.size());
  if (AnyStrided(factors_, exact_limit_)) {
    strided_.reserve(static_cast<std::size_t>(n_rate_ / stride_ + 1));
    strided_.push_back(0.0);
  }
}

std::size_t OverlappingAllanStream::PlannedBytes(long long n_rate, std::span<const long long> factors,
                                                 long long exact_limit, long long stride, long long block) {
  const long long window = std::max<long long>(1, 2 * LargestExact(factors, exact_limit));
  std::size_t doubles = static_cast<std::size_t>(window + block + 1);
  for (long long m : factors)
    if (m <= exact_limit) doubles += static_cast<std::size_t>(AveragesForIdentification(n_rate + 1, m));
  if (AnyStrided(factors, exact_limit))
    doubles += static_cast<std::size_t>(n_rate / std::max<long long>(1, stride) + 1);
  return doubles * sizeof(double);
}

std::size_t OverlappingAllanStream::bytes() const {
  std::size_t doubles = buffer_.capacity() + strided_.capacity();
  for (const auto& s : id_sums_) doubles += s.capacity();
  return doubles * sizeof(double);
}

std::size_t OverlappingAllanStream::FactorIndex(long long m) const {
  return static_cast<std::size_t>(std::find(factors_.begin(), factors_.end(), m) - factors_.begin());
}

long long OverlappingAllanStream::TermsAt(long long m) const {
  const long long n_pts = points();
  if (m <= exact_limit_) return TermCount(AllanStatistic::kOverlapping, n_pts, m);
  const long long span = n_pts - 1 - 2 * m;
  return span < 0 ? 0 : span / stride_ + 1;
}

double OverlappingAllanStream::mean() const {
  return added_ > 0 ? static_cast<double>(rate_sum_ / static_cast<long double>(added_)) : 0.0;
}

void OverlappingAllanStream::Add(std::span<const double> y) {
  for (std::size_t at = 0; at < y.size(); at += static_cast<std::size_t>(block_))
    AddBlock(y.subspan(at, std::min(y.size() - at, static_cast<std::size_t>(block_))));
}

void OverlappingAllanStream::AddBlock(std::span<const double> y) {
  const auto len = static_cast<long long>(y.size());
  if (len == 0) return;
  if (added_ == 0) {
    long double s = 0.0L;
    for (double v : y) s += v;
    reference_ = static_cast<double>(s / static_cast<long double>(len));
  }
  double* b = buffer_.data();
  // The cumulative sum in long double, as the in-memory phase (allan_kernels.h);
  // the rate's sum follows from it: sum y = (run_end - run_start) + len c.
  const long double run_start = b[kept_ - 1];
  long double run = run_start;
  for (long long t = 0; t < len; ++t) {
    run += y[static_cast<std::size_t>(t)] - reference_;
    b[kept_ + t] = static_cast<double>(run);
  }
  rate_sum_ += (run - run_start) + static_cast<long double>(len) * reference_;
  const long long g0 = added_ + 1 - kept_;  // global phase index of b[0]
  const long long end = kept_ + len;        // b[kept_ .. end) are new
  // NIST SP 1065 eq. (11): the terms ending at the new points, tile by tile
  // over every factor, so that the phase at the lags j - m and j - 2m of one
  // factor (j - 2m is j - m of the next octave) is read from the cache, not
  // from memory once per factor.
  constexpr long long kTile = 2048;
  std::vector<double> partial(factors_.size(), 0.0);
  for (long long t0 = kept_; t0 < end; t0 += kTile) {
    const long long t1 = std::min(end, t0 + kTile);
    for (std::size_t f = 0; f < factors_.size(); ++f) {
      const long long m = factors_[f];
      if (m > exact_limit_) continue;
      const long long lo = std::max(t0, 2 * m - g0);
      if (lo >= t1) continue;
      const double* x2 = b + lo;
      const double* x1 = b + (lo - m);
      const double* x0 = b + (lo - 2 * m);
      const long long count = t1 - lo;
      // A vectorised reduction over 8 lanes (-fopenmp-simd, as allan_kernels.cc).
      double s0 = 0.0;
#pragma omp simd reduction(+ : s0) simdlen(8)
      for (long long j = 0; j < count; ++j) {
        const double d = x2[j] - 2.0 * x1[j] + x0[j];
        s0 += d * d;
      }
      partial[f] += s0;
    }
  }
  for (std::size_t f = 0; f < factors_.size(); ++f) {
    const long long m = factors_[f];
    if (m > exact_limit_) continue;
    exact_sums_[f] += static_cast<long double>(partial[f]);
    // The first m-sample sums, for the noise identification.
    std::vector<double>& sums = id_sums_[f];
    const auto wanted = static_cast<std::size_t>(AveragesForIdentification(points(), m));
    while (sums.size() < wanted) {
      const long long g = static_cast<long long>(sums.size() + 1) * m;
      if (g >= g0 + end) break;
      sums.push_back(b[g - g0] - b[g - g0 - m]);
    }
  }
  if (!strided_.empty()) {
    const long long first_new = g0 + kept_;
    for (long long g = (first_new + stride_ - 1) / stride_ * stride_; g < g0 + end; g += stride_)
      strided_.push_back(static_cast<double>(base_ + static_cast<long double>(b[g - g0])));
  }
  added_ += len;
  // Keep the window behind the next block, re-based on its first value.
  const long long keep = std::min(window_, end);
  const long long from = end - keep;
  const double origin = b[from];
  for (long long i = 0; i < keep; ++i) b[i] = b[from + i] - origin;
  base_ += origin;
  kept_ = keep;
}

std::vector<double> OverlappingAllanStream::Variances() const {
  std::vector<double> out(factors_.size(), kNaN);
  for (std::size_t f = 0; f < factors_.size(); ++f) {
    const long long m = factors_[f];
    const long long terms = TermsAt(m);
    if (terms < 1) continue;
    const long double mm = static_cast<long double>(m);
    long double total = 0.0L;
    if (m <= exact_limit_) {
      total = exact_sums_[f];
    } else {
      const long long q = m / stride_;
      const double* x = strided_.data();
      double s0 = 0.0, s1 = 0.0;
      long long i = 0;
      for (; i + 2 <= terms; i += 2) {
        const double d0 = x[i + 2 * q] - 2.0 * x[i + q] + x[i];
        const double d1 = x[i + 1 + 2 * q] - 2.0 * x[i + 1 + q] + x[i + 1];
        s0 += d0 * d0;
        s1 += d1 * d1;
      }
      for (; i < terms; ++i) {
        const double d = x[i + 2 * q] - 2.0 * x[i + q] + x[i];
        s0 += d * d;
      }
      total = static_cast<long double>(s0 + s1);
    }
    out[f] = static_cast<double>(total / (2.0L * mm * mm * static_cast<long double>(terms)));
  }
  return out;
}

std::vector<double> OverlappingAllanStream::IdentificationSums(long long m) const {
  const auto wanted = static_cast<std::size_t>(AveragesForIdentification(points(), m));
  // The sums were taken with c; the record's own mean turns them into those of
  // the mean-removed phase the in-memory identification reads.
  const double shift = static_cast<double>(m) * (mean() - reference_);
  std::vector<double> out;
  out.reserve(wanted);
  if (m <= exact_limit_) {
    for (double s : id_sums_[FactorIndex(m)]) out.push_back(s - shift);
  } else {
    const long long q = m / stride_;
    for (std::size_t k = 0; k < wanted; ++k)
      out.push_back(strided_[(k + 1) * static_cast<std::size_t>(q)] - strided_[k * static_cast<std::size_t>(q)] -
                    shift);
  }
  return out;
}

double OverlappingAllanStream::ModifiedRatio(long long m) const {
  if (m <= exact_limit_) return kNaN;
  const long long n_pts = points();
  const long long q = m / stride_;
  // j = 0, d, 2d, ... with j + (q-1) d + 2m <= N - 1.
  const long long last_j = n_pts - 1 - 3 * m + stride_;
  if (last_j < 0) return kNaN;
  const long long count = last_j / stride_ + 1;
  const double* x = strided_.data();
  auto d2 = [&](long long i) { return x[i + 2 * q] - 2.0 * x[i + q] + x[i]; };
  double inner = 0.0;
  for (long long l = 0; l < q; ++l) inner += d2(l);
  long double total = 0.0L;
  for (long long j = 0; j < count; ++j) {
    const double s = static_cast<double>(stride_) * inner;
    total += static_cast<long double>(s) * s;
    if (j + 1 < count) inner += d2(j + q) - d2(j);
  }
  const long double mm = static_cast<long double>(m);
  const double mvar = static_cast<double>(total / (2.0L * mm * mm * mm * mm * static_cast<long double>(count)));
  const auto v = Variances();
  const double oavar = v[FactorIndex(m)];
  return mvar / oavar;
}

}  // namespace sn
