#include "analyzers/allan_kernels.h"

#include "analyzers/blocked_phase.h"

#include "lib/interrupt.h"
#include "lib/parallel.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace sn {
namespace {

// Terms per double partial sum: short enough that the double sum loses nothing
// (16384 terms: relative error < 2e-12 even in the worst case, ~1e-16 typical),
// long enough that the long double addition after it costs nothing; also the
// block of the fused multi-tau walk (128 KiB of x: stays in L2 across the taus).
constexpr long long kBlock = 16384;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The two hot loops are compiled for AVX2 as well as the baseline and picked at
// load time (GCC function multi-versioning): ~10-15 % on the octave OADEV.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define SN_HOT_LOOP __attribute__((target_clones("avx2", "default")))
#else
#define SN_HOT_LOOP
#endif

// Sum over i in [begin, end) of (x[i+2m] - 2 x[i+m] + x[i])^2. With the data in
// cache the sum is bound by the latency of its additions, so it keeps four
// independent 4-wide accumulators (GCC vector extensions: one AVX2 register
// each, or two SSE2 registers in the baseline clone), 16 terms per step.
using Double4 = double __attribute__((vector_size(32)));
// Unaligned, aliasing view of four consecutive doubles (GCC: may_alias makes the
// access through this type legal on a double array).
using Double4Unaligned = double __attribute__((vector_size(32), aligned(8), may_alias));
#define SN_LOAD4(p) (*reinterpret_cast<const Double4Unaligned*>(p))
// Sum over i in [0, len) of (x2[i] - 2 x1[i] + x0[i])^2: the three phase
// streams of one factor, from one array (x + b, x + b + m, x + b + 2m) or from
// three windows of a phase that is not held whole (BlockedPhase).
SN_HOT_LOOP double SecondDifferenceSquares3(const double* x, const double* x1, const double* x2, long long len) {
  const long long begin = 0;
  const long long end = len;
  const Double4 two = {2.0, 2.0, 2.0, 2.0};
  Double4 a0 = {0.0, 0.0, 0.0, 0.0};
  Double4 a1 = a0;
  Double4 a2 = a0;
  Double4 a3 = a0;
  long long i = begin;
  for (; i + 16 <= end; i += 16) {
    const Double4 d0 = SN_LOAD4(x2 + i) - two * SN_LOAD4(x1 + i) + SN_LOAD4(x + i);
    const Double4 d1 = SN_LOAD4(x2 + i + 4) - two * SN_LOAD4(x1 + i + 4) + SN_LOAD4(x + i + 4);
    const Double4 d2 = SN_LOAD4(x2 + i + 8) - two * SN_LOAD4(x1 + i + 8) + SN_LOAD4(x + i + 8);
    const Double4 d3 = SN_LOAD4(x2 + i + 12) - two * SN_LOAD4(x1 + i + 12) + SN_LOAD4(x + i + 12);
    a0 += d0 * d0;
    a1 += d1 * d1;
    a2 += d2 * d2;
    a3 += d3 * d3;
  }
  const Double4 a = (a0 + a1) + (a2 + a3);
  double s = (a[0] + a[1]) + (a[2] + a[3]);
  for (; i < end; ++i) {
    const double d = x2[i] - 2.0 * x1[i] + x[i];
    s += d * d;
  }
  return s;
}
double SecondDifferenceSquares(const double* x, long long begin, long long end, long long m) {
  return SecondDifferenceSquares3(x + begin, x + begin + m, x + begin + 2 * m, end - begin);
}

// The same sums for four factors at once: out[g] += sum over [begin, end) for
// m[g], g = 0..3. x[i] is loaded once for the four (9 loads per 4 terms instead
// of 12); two accumulators per factor hide the addition latency. ~25 % faster
// than four single calls on the octave and the 10-per-decade grids.
SN_HOT_LOOP void SecondDifferenceSquares4(const double* x, long long begin, long long end, const long long* m,
                                          double* out) {
  const double* p[4] = {x + m[0], x + m[1], x + m[2], x + m[3]};
  const double* q[4] = {x + 2 * m[0], x + 2 * m[1], x + 2 * m[2], x + 2 * m[3]};
  const Double4 two = {2.0, 2.0, 2.0, 2.0};
  const Double4 zero = {0.0, 0.0, 0.0, 0.0};
  Double4 a0 = zero, a1 = zero, a2 = zero, a3 = zero;
  Double4 c0 = zero, c1 = zero, c2 = zero, c3 = zero;
  long long i = begin;
  for (; i + 8 <= end; i += 8) {
    const Double4 x0 = SN_LOAD4(x + i);
    const Double4 x4 = SN_LOAD4(x + i + 4);
    Double4 d = SN_LOAD4(q[0] + i) - two * SN_LOAD4(p[0] + i) + x0;
    a0 += d * d;
    d = SN_LOAD4(q[0] + i + 4) - two * SN_LOAD4(p[0] + i + 4) + x4;
    c0 += d * d;
    d = SN_LOAD4(q[1] + i) - two * SN_LOAD4(p[1] + i) + x0;
    a1 += d * d;
    d = SN_LOAD4(q[1] + i + 4) - two * SN_LOAD4(p[1] + i + 4) + x4;
    c1 += d * d;
    d = SN_LOAD4(q[2] + i) - two * SN_LOAD4(p[2] + i) + x0;
    a2 += d * d;
    d = SN_LOAD4(q[2] + i + 4) - two * SN_LOAD4(p[2] + i + 4) + x4;
    c2 += d * d;
    d = SN_LOAD4(q[3] + i) - two * SN_LOAD4(p[3] + i) + x0;
    a3 += d * d;
    d = SN_LOAD4(q[3] + i + 4) - two * SN_LOAD4(p[3] + i + 4) + x4;
    c3 += d * d;
  }
  const Double4 r[4] = {a0 + c0, a1 + c1, a2 + c2, a3 + c3};
  for (int g = 0; g < 4; ++g) out[g] += (r[g][0] + r[g][1]) + (r[g][2] + r[g][3]);
  for (; i < end; ++i) {
    for (int g = 0; g < 4; ++g) {
      const double dd = q[g][i] - 2.0 * p[g][i] + x[i];
      out[g] += dd * dd;
    }
  }
}
#undef SN_LOAD4

// Sum over i in [begin, end) of (x[i+3m] - 3 x[i+2m] + 3 x[i+m] - x[i])^2.
SN_HOT_LOOP double ThirdDifferenceSquares(const double* x, long long begin, long long end, long long m) {
  double s = 0.0;
#pragma omp simd reduction(+ : s)
  for (long long i = begin; i < end; ++i) {
    const double d = x[i + 3 * m] - 3.0 * x[i + 2 * m] + 3.0 * x[i + m] - x[i];
    s += d * d;
  }
  return s;
}

// The factors in ascending order, and where each came from (m[k] = ms[order_of[k]]).
std::vector<long long> Ascending(std::span<const long long> ms, std::vector<std::size_t>& order_of) {
  order_of.resize(ms.size());
  for (std::size_t k = 0; k < ms.size(); ++k) order_of[k] = k;
  std::sort(order_of.begin(), order_of.end(), [&](std::size_t a, std::size_t b) { return ms[a] < ms[b]; });
  std::vector<long long> m(ms.size());
  for (std::size_t k = 0; k < ms.size(); ++k) m[k] = ms[order_of[k]];
  return m;
}

// OADEV / OHDEV: one walk over the record in blocks; inside a block every m
// reads x[b..b+kBlock) (hot in L1/L2) and its shifted copies.
void OverlappingFamily(int order, const double* x, long long n_pts, std::span<const long long> ms,
                       std::span<double> out, int threads) {
  const std::size_t k_taus = ms.size();
  // Ascending m, so that in each group of four the last has the fewest terms.
  std::vector<std::size_t> order_of;
  const std::vector<long long> m = Ascending(ms, order_of);
  std::vector<long double> total(k_taus, 0.0L);
  std::vector<long long> count(k_taus, 0);
  long long longest = 0;
  for (std::size_t k = 0; k < k_taus; ++k) {
    count[k] = n_pts - order * m[k];
    longest = std::max(longest, count[k]);
  }
  const std::size_t grouped = order == 2 ? k_taus / 4 * 4 : 0;
  // Each block's sums go to their own slot and are added in block order
  // afterwards: the result does not depend on the number of threads.
  const long long blocks = (std::max(longest, 0LL) + kBlock - 1) / kBlock;
  std::vector<long double> partial(static_cast<std::size_t>(blocks) * k_taus, 0.0L);
  auto walk = [&](long long first_block, long long last_block) {
    for (long long blk = first_block; blk < last_block; ++blk) {
      long double* slot = partial.data() + static_cast<std::size_t>(blk) * k_taus;
      const long long b = blk * kBlock;
      const long long block_end = b + kBlock;
      std::size_t k = 0;
      for (; k < grouped; k += 4) {
        // A block of every tau: seconds when the taus are many.
        ThrowIfInterrupted();
        const long long common = std::min(count[k + 3], block_end);  // all four have these terms
        if (b < common) {
          double sums[4] = {0.0, 0.0, 0.0, 0.0};
          SecondDifferenceSquares4(x, b, common, &m[k], sums);
          for (int g = 0; g < 4; ++g) slot[k + g] += sums[g];
        }
        for (std::size_t g = k; g < k + 4; ++g) {  // the terms only the smaller m have
          const long long from = std::max(b, count[k + 3]);
          const long long to = std::min(count[g], block_end);
          if (from < to) slot[g] += SecondDifferenceSquares(x, from, to, m[g]);
        }
      }
      for (; k < k_taus; ++k) {
        ThrowIfInterrupted();
        if (b >= count[k]) continue;
        const long long e = std::min(count[k], block_end);
        slot[k] += order == 2 ? SecondDifferenceSquares(x, b, e, m[k]) : ThirdDifferenceSquares(x, b, e, m[k]);
      }
    }
  };
  ParallelRanges(static_cast<std::size_t>(blocks), threads, [&](std::size_t, std::size_t first, std::size_t last) {
    walk(static_cast<long long>(first), static_cast<long long>(last));
  });
  for (long long blk = 0; blk < blocks; ++blk)
    for (std::size_t k = 0; k < k_taus; ++k) total[k] += partial[static_cast<std::size_t>(blk) * k_taus + k];
  // [1] eq. (11): AVAR = sum / (2 m^2 tau0^2 (N - 2m)); eq. (19): HVAR = sum / (6 m^2 tau0^2 (N - 3m)).
  const long double norm = order == 2 ? 2.0L : 6.0L;
  for (std::size_t k = 0; k < k_taus; ++k) {
    const long double mm = static_cast<long double>(m[k]);
    out[order_of[k]] = count[k] >= 1 ? static_cast<double>(total[k] / (norm * mm * mm * count[k])) : kNaN;
  }
}

// [1] eq. (7): non-overlapping, stride m, floor((N-1)/m) - 1 terms.
double NonOverlapping(const double* x, long long n_pts, long long m) {
  const long long count = (n_pts - 1) / m - 1;
  if (count < 1) return kNaN;
  long double total = 0.0L;
  for (long long b = 0; b < count; b += kBlock) {
    const long long e = std::min(count, b + kBlock);
    double s = 0.0;
    for (long long j = b; j < e; ++j) {
      const long long i = j * m;
      const double d = x[i + 2 * m] - 2.0 * x[i + m] + x[i];
      s += d * d;
    }
    total += s;
  }
  const long double mm = static_cast<long double>(m);
  return static_cast<double>(total / (2.0L * mm * mm * count));
}

// out[t] = x[j+3m] - 3x[j+2m] + 3x[j+m] - x[j] for j = begin + t, t < end - begin.
SN_HOT_LOOP void ThirdDifferences(const double* x, long long begin, long long end, long long m, double* out) {
  const double* x1 = x + m;
  const double* x2 = x + 2 * m;
  const double* x3 = x + 3 * m;
#pragma omp simd
  for (long long j = begin; j < end; ++j) out[j - begin] = x3[j] - 3.0 * x2[j] + 3.0 * x1[j] - x[j];
}

// Sum of v[0..n) with four independent 4-wide accumulators (not latency bound).
using Double4UnalignedSum = double __attribute__((vector_size(32), aligned(8), may_alias));
SN_HOT_LOOP double Sum(const double* v, long long n) {
  Double4 a0 = {0.0, 0.0, 0.0, 0.0};
  Double4 a1 = a0;
  Double4 a2 = a0;
  Double4 a3 = a0;
  long long i = 0;
  for (; i + 16 <= n; i += 16) {
    a0 += *reinterpret_cast<const Double4UnalignedSum*>(v + i);
    a1 += *reinterpret_cast<const Double4UnalignedSum*>(v + i + 4);
    a2 += *reinterpret_cast<const Double4UnalignedSum*>(v + i + 8);
    a3 += *reinterpret_cast<const Double4UnalignedSum*>(v + i + 12);
  }
  const Double4 a = (a0 + a1) + (a2 + a3);
  double s = (a[0] + a[1]) + (a[2] + a[3]);
  for (; i < n; ++i) s += v[i];
  return s;
}

// [1] eq. (14): MVAR = sum_j s_j^2 / (2 m^4 tau0^2 (N - 3m + 1)), with the inner
// sums s_j = sum_{i=j}^{j+m-1} (x[i+2m] - 2x[i+m] + x[i]). They slide by the third
// difference: s_{j+1} = s_j + e_j, e_j = x[j+3m] - 3x[j+2m] + 3x[j+m] - x[j].
// Per block of kBlock values of j, e goes (SIMD) into a block buffer reused
// across blocks, the block is split into kParts parts whose start values come
// from SIMD part sums, and the parts' running sums advance as kParts
// independent chains (one running sum would be bound by the addition latency).
// The running sum is a double rounded once per step, unbiased, so after k steps
// its error is ~eps |s| sqrt(k): 3e-12 relative at 10^9 steps
// (allan_precision_test checks MDEV against a long double evaluation).
double Modified(const double* x, long long n_pts, long long m) {
  const long long count = n_pts - 3 * m + 1;
  if (count < 1) return kNaN;
  constexpr int kParts = 8;
  constexpr long long kPart = kBlock / kParts;
  static_assert(kBlock % kParts == 0);
  std::vector<double> e(static_cast<std::size_t>(kBlock), 0.0);
  long double first = 0.0L;
  for (long long i = 0; i < m; ++i) first += x[i + 2 * m] - 2.0 * x[i + m] + x[i];
  double inner = static_cast<double>(first);  // s_b at the start of each block
  long double total = 0.0L;
  for (long long b = 0; b < count; b += kBlock) {
    const long long len = std::min(kBlock, count - b);
    // e_j for j = b .. b+len-1, except for the last s (j = count - 1), which has no
    // successor (its e would read past the record); e[len-1] then stays stale and unused.
    const long long steps = (b + len == count) ? len - 1 : len;
    ThirdDifferences(x, b, b + steps, m, e.data());
    double block = 0.0;
    if (len == kBlock) {
      double start[kParts];
      double acc[kParts];
      start[0] = inner;
      for (int p = 0; p + 1 < kParts; ++p) start[p + 1] = start[p] + Sum(e.data() + p * kPart, kPart);
      for (int p = 0; p < kParts; ++p) acc[p] = 0.0;
      for (long long t = 0; t < kPart; ++t) {
        for (int p = 0; p < kParts; ++p) {
          acc[p] += start[p] * start[p];
          start[p] += e[p * kPart + t];
        }
      }
      for (int p = 0; p < kParts; ++p) block += acc[p];
      inner = start[kParts - 1];  // s_{b + kBlock}
    } else {
      for (long long t = 0; t < len; ++t) {
        block += inner * inner;
        if (t < steps) inner += e[t];
      }
    }
    total += block;
  }
  const long double mm = static_cast<long double>(m);
  return static_cast<double>(total / (2.0L * mm * mm * mm * mm * count));
}

// [1] eq. (25) with sec. 5.2.11: TOTVAR = sum_{i=2}^{N-1} (x*_{i-m} - 2x_i + x*_{i+m})^2
// / (2 m^2 tau0^2 (N - 2)), x* the record extended by reflection about both ends:
// x*_{1-j} = 2x_1 - x_{1+j}, x*_{N+j} = 2x_N - x_{N-j} (1-based).
double Total(const double* x, long long n_pts, long long m) {
  if (n_pts < 3 || m > n_pts - 1) return kNaN;
  const long long last = n_pts - 1;  // 0-based index of x_N
  auto ext = [x, last](long long k) {
    if (k < 0) return 2.0 * x[0] - x[-k];
    if (k > last) return 2.0 * x[last] - x[2 * last - k];
    return x[k];
  };
  // 0-based i runs over 1..N-2; the plain region has i-m >= 0 and i+m <= N-1.
  const long long lo = std::max<long long>(1, m);
  const long long hi = std::min<long long>(n_pts - 2, last - m);  // inclusive
  long double total = 0.0L;
  auto edge = [&](long long from, long long to) {  // inclusive range, reflected
    double s = 0.0;
    for (long long i = from; i <= to; ++i) {
      const double dd = ext(i - m) - 2.0 * x[i] + ext(i + m);
      s += dd * dd;
    }
    total += s;
  };
  if (lo <= hi) {
    edge(1, lo - 1);
    for (long long b = lo; b <= hi; b += kBlock) {
      const long long e = std::min(hi + 1, b + kBlock);
      // x[i+m] - 2x[i] + x[i-m] == the second difference starting at i - m.
      total += SecondDifferenceSquares(x, b - m, e - m, m);
    }
    edge(hi + 1, n_pts - 2);
  } else {
    edge(1, n_pts - 2);
  }
  const long double mm = static_cast<long double>(m);
  return static_cast<double>(total / (2.0L * mm * mm * (n_pts - 2)));
}

// OADEV from a phase that is not held whole: the same walk in blocks of
// kBlock terms, each block's three streams rebuilt as windows (the shared
// window x[b .. b + kBlock + 2m) for m <= kBlock / 2, and x[b+m ..), x[b+2m ..)
// for larger m, kept for the block so that 2m of one octave factor serves as m
// of the next). The same per-block double sums added in block order in long
// double: independent of the thread count.
void OverlappingBlocked(const BlockedPhase& phase, std::span<const long long> ms, std::span<double> out, int threads) {
  const long long n_pts = phase.points();
  const std::size_t k_taus = ms.size();
  std::vector<std::size_t> order_of;
  const std::vector<long long> m = Ascending(ms, order_of);
  std::vector<long long> count(k_taus);
  long long longest = 0;
  long long small_max = 0;
  for (std::size_t k = 0; k < k_taus; ++k) {
    count[k] = n_pts - 2 * m[k];
    longest = std::max(longest, count[k]);
    if (2 * m[k] <= kBlock) small_max = m[k];
  }
  const long long blocks = (std::max(longest, 0LL) + kBlock - 1) / kBlock;
  std::vector<long double> partial(static_cast<std::size_t>(blocks) * k_taus, 0.0L);
  ParallelRanges(static_cast<std::size_t>(blocks), threads, [&](std::size_t, std::size_t first, std::size_t last) {
    std::vector<double> base;
    struct Window {
      long long offset = -1;
      std::vector<double> x;
    };
    std::vector<Window> windows;
    for (auto blk = static_cast<long long>(first); blk < static_cast<long long>(last); ++blk) {
      long double* slot = partial.data() + static_cast<std::size_t>(blk) * k_taus;
      const long long b = blk * kBlock;
      base.resize(static_cast<std::size_t>(std::min(n_pts - b, kBlock + 2 * small_max)));
      phase.Values(b, base);
      for (Window& w : windows) w.offset = -1;
      const auto window = [&](long long offset) -> const double* {
        for (Window& w : windows)
          if (w.offset == offset) return w.x.data();
        Window* slot_w = nullptr;
        for (Window& w : windows)
          if (w.offset < 0) slot_w = &w;
        if (slot_w == nullptr) slot_w = &windows.emplace_back();
        slot_w->offset = offset;
        slot_w->x.resize(static_cast<std::size_t>(std::min(kBlock, n_pts - b - offset)));
        phase.Values(b + offset, slot_w->x);
        return slot_w->x.data();
      };
      for (std::size_t k = 0; k < k_taus; ++k) {
        // A block of every tau: seconds when the taus are many.
        ThrowIfInterrupted();
        if (b >= count[k]) continue;
        const long long len = std::min(count[k], b + kBlock) - b;
        if (2 * m[k] <= kBlock) {
          slot[k] += SecondDifferenceSquares3(base.data(), base.data() + m[k], base.data() + 2 * m[k], len);
        } else {
          const double* x1 = window(m[k]);
          const double* x2 = window(2 * m[k]);
          slot[k] += SecondDifferenceSquares3(base.data(), x1, x2, len);
        }
      }
    }
  });
  std::vector<long double> total(k_taus, 0.0L);
  for (long long blk = 0; blk < blocks; ++blk)
    for (std::size_t k = 0; k < k_taus; ++k) total[k] += partial[static_cast<std::size_t>(blk) * k_taus + k];
  for (std::size_t k = 0; k < k_taus; ++k) {
    const long double mm = static_cast<long double>(m[k]);
    out[order_of[k]] = count[k] >= 1 ? static_cast<double>(total[k] / (2.0L * mm * mm * count[k])) : kNaN;
  }
}

// MVAR at one factor from a phase not held whole: the running sum s_j of m
// second differences (as Modified), advanced by the third differences
// e_j = x[j+3m] - 3x[j+2m] + 3x[j+m] - x[j] taken from four windows per block.
double ModifiedBlocked(const BlockedPhase& phase, long long m) {
  const long long n_pts = phase.points();
  const long long count = n_pts - 3 * m + 1;
  if (count < 1) return kNaN;
  std::vector<double> w0, w1, w2, w3;
  long double first = 0.0L;  // s_0 = sum_{i<m} (x[i+2m] - 2 x[i+m] + x[i])
  for (long long b = 0; b < m; b += kBlock) {
    const long long len = std::min(kBlock, m - b);
    w0.resize(static_cast<std::size_t>(len));
    w1.resize(static_cast<std::size_t>(len));
    w2.resize(static_cast<std::size_t>(len));
    phase.Values(b, w0);
    phase.Values(b + m, w1);
    phase.Values(b + 2 * m, w2);
    double s = 0.0;
    for (long long i = 0; i < len; ++i) s += w2[i] - 2.0 * w1[i] + w0[i];
    first += s;
  }
  long double inner = first;
  long double total = 0.0L;
  for (long long b = 0; b < count; b += kBlock) {
    ThrowIfInterrupted();
    const long long len = std::min(kBlock, count - b);
    // The last s (j = count - 1) has no successor: its e would read past the record.
    const long long steps = (b + len == count) ? len - 1 : len;
    for (auto* w : {&w0, &w1, &w2, &w3}) w->resize(static_cast<std::size_t>(std::max(steps, 0LL)));
    if (steps > 0) {
      phase.Values(b, w0);
      phase.Values(b + m, w1);
      phase.Values(b + 2 * m, w2);
      phase.Values(b + 3 * m, w3);
    }
    for (long long t = 0; t < len; ++t) {
      total += inner * inner;
      if (t < steps) inner += w3[t] - 3.0 * w2[t] + 3.0 * w1[t] - w0[t];
    }
  }
  const long double mm = static_cast<long double>(m);
  return static_cast<double>(total / (2.0L * mm * mm * mm * mm * count));
}

}  // namespace

double AccurateMean(std::span<const double> samples) {
  const long long n = static_cast<long long>(samples.size());
  if (n == 0) return 0.0;
  const double* y = samples.data();
  long double total = 0.0L;
  for (long long b = 0; b < n; b += kBlock) {
    const long long e = std::min(n, b + kBlock);
    // Four interleaved partial sums: one would wait on each addition's latency.
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    long long i = b;
    for (; i + 4 <= e; i += 4) {
      s0 += y[i];
      s1 += y[i + 1];
      s2 += y[i + 2];
      s3 += y[i + 3];
    }
    for (; i < e; ++i) s0 += y[i];
    total += (s0 + s1) + (s2 + s3);
  }
  return static_cast<double>(total / n);
}

double BuildPhaseFromRate(std::span<const double> rate, std::span<double> phase) {
  const double mean = AccurateMean(rate);
  const std::size_t n = rate.size();
  const double* y = rate.data();
  double* x = phase.data();
  double carried = n > 0 ? y[0] : 0.0;  // before x[0] is written over it (in place)
  x[0] = 0.0;
  // Blocks of kPhaseBlock samples: within a block the prefix sums of y - mean
  // run in double, four independent segments at a time (no long dependency
  // chain: ~4x faster than one long double sum per sample); the block's start
  // is carried in long double and added as a double-double (hi + (lo + p)),
  // so a phase value is still rounded once from its long double start plus a
  // local sum of |p| ~ sqrt(kPhaseBlock) sigma: the extra error, ~sqrt(1024)
  // eps sigma, is far below the rounding of x itself (eps sqrt(n) sigma).
  // y - mean is exact to eps |y - mean| (a correctly rounded difference).
  // In place (phase.data() == rate.data()): a block's samples are read before
  // its phase values are written, and the first sample of the next block,
  // which the last of them overwrites, is kept aside.
  constexpr std::size_t kPhaseBlock = 1024;
  constexpr std::size_t kSegment = kPhaseBlock / 4;
  double v[kPhaseBlock];
  long double acc = 0.0L;
  for (std::size_t b = 0; b < n; b += kPhaseBlock) {
    const std::size_t len = std::min(kPhaseBlock, n - b);
    v[0] = carried - mean;
    for (std::size_t j = 1; j < len; ++j) v[j] = y[b + j] - mean;
    if (b + len < n) carried = y[b + len];
    if (len == kPhaseBlock) {
      double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
      for (std::size_t j = 0; j < kSegment; ++j) {
        s0 += v[j];
        v[j] = s0;
        s1 += v[kSegment + j];
        v[kSegment + j] = s1;
        s2 += v[2 * kSegment + j];
        v[2 * kSegment + j] = s2;
        s3 += v[3 * kSegment + j];
        v[3 * kSegment + j] = s3;
      }
      const double o1 = s0, o2 = s0 + s1, o3 = (s0 + s1) + s2;
      for (std::size_t j = 0; j < kSegment; ++j) {
        v[kSegment + j] += o1;
        v[2 * kSegment + j] += o2;
        v[3 * kSegment + j] += o3;
      }
    } else {
      double s = 0.0;
      for (std::size_t j = 0; j < len; ++j) v[j] = (s += v[j]);
    }
    const double hi = static_cast<double>(acc);
    const double lo = static_cast<double>(acc - static_cast<long double>(hi));
    for (std::size_t j = 0; j < len; ++j) x[b + 1 + j] = hi + (lo + v[j]);
    acc += static_cast<long double>(v[len - 1]);
  }
  return mean;
}

void OverlappingAllanVariances(const BlockedPhase& phase, std::span<const long long> m, std::span<double> variance,
                               int threads) {
  OverlappingBlocked(phase, m, variance, threads);
}

double ModifiedAllanVariance(const BlockedPhase& phase, long long m) { return ModifiedBlocked(phase, m); }

void AllanVariances(AllanStatistic statistic, std::span<const double> x, std::span<const long long> m,
                    std::span<double> variance, int threads) {
  const long long n_pts = static_cast<long long>(x.size());
  // Factors without a single term are answered NaN and left out of the walk.
  std::vector<long long> valid;
  std::vector<std::size_t> where;
  for (std::size_t k = 0; k < m.size(); ++k) {
    variance[k] = kNaN;
    if (m[k] >= 1 && TermCount(statistic, n_pts, m[k]) >= 1) {
      valid.push_back(m[k]);
      where.push_back(k);
    }
  }
  if (valid.empty()) return;
  std::vector<double> out(valid.size(), kNaN);
  switch (statistic) {
    case AllanStatistic::kOverlapping:
      OverlappingFamily(2, x.data(), n_pts, valid, out, threads);
      break;
    case AllanStatistic::kOverlappingHadamard:
      OverlappingFamily(3, x.data(), n_pts, valid, out, threads);
      break;
    case AllanStatistic::kNonOverlapping:
      for (std::size_t k = 0; k < valid.size(); ++k) {
        ThrowIfInterrupted();
        out[k] = NonOverlapping(x.data(), n_pts, valid[k]);
      }
      break;
    case AllanStatistic::kModified:
      for (std::size_t k = 0; k < valid.size(); ++k) {
        ThrowIfInterrupted();
        out[k] = Modified(x.data(), n_pts, valid[k]);
      }
      break;
    case AllanStatistic::kTotal:
      for (std::size_t k = 0; k < valid.size(); ++k) {
        ThrowIfInterrupted();
        out[k] = Total(x.data(), n_pts, valid[k]);
      }
      break;
  }
  for (std::size_t k = 0; k < valid.size(); ++k) variance[where[k]] = out[k];
}

}  // namespace sn
