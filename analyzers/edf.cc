#include "analyzers/edf.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lib/power_law_edf.h"

namespace sn {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kJMax = 100.0;  // [1] sec. 5: J_max

// [1] eq. (7): sw(t) for the power-law exponent alpha (of S_y).
double Sw(double t, int alpha) {
  const double a = std::abs(t);
  switch (alpha) {
    case 2:
      return -a;
    case 1:
      return t == 0.0 ? 0.0 : t * t * std::log(a);
    case 0:
      return a * a * a;
    case -1:
      return t == 0.0 ? 0.0 : t * t * t * t * std::log(a);
    case -2:
      return a * a * a * a * a;
    case -3:
      return t == 0.0 ? 0.0 : std::pow(t, 6) * std::log(a);
    case -4:
      return std::pow(a, 7);
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

// [1] eq. (8): sx(t) = F^2 [2 sw(t) - sw(t - 1/F) - sw(t + 1/F)], F = inf -> sw(t, alpha + 2).
double Sx(double t, double f, int alpha) {
  if (std::isinf(f)) return Sw(t, alpha + 2);
  const double h = 1.0 / f;
  if (alpha == 1 && std::abs(t) >= 2.0 * h) {
    // sw = t^2 ln|t|: with u = h/t the bracket equals -h^2 [log1p(-u^2)/u^2 +
    // 2 (log1p(u) - log1p(-u))/u + 2 ln|t| + log1p(-u^2)] exactly; evaluated so,
    // it has no cancellation for large F (-> 3 + 2 ln|t| = sw'').
    const double u = h / t;
    const double l2 = std::log1p(-u * u);
    return -(l2 / (u * u) + 2.0 * (std::log1p(u) - std::log1p(-u)) / u + 2.0 * std::log(std::abs(t)) + l2);
  }
  return f * f * (2.0 * Sw(t, alpha) - Sw(t - h, alpha) - Sw(t + h, alpha));
}

// [1] eq. (9): sz(t) = binomial d-th difference of sx at unit spacing.
double Sz(double t, double f, int alpha, int d) {
  switch (d) {
    case 1:
      return 2.0 * Sx(t, f, alpha) - Sx(t - 1.0, f, alpha) - Sx(t + 1.0, f, alpha);
    case 2:
      return 6.0 * Sx(t, f, alpha) - 4.0 * Sx(t - 1.0, f, alpha) - 4.0 * Sx(t + 1.0, f, alpha) + Sx(t - 2.0, f, alpha) +
             Sx(t + 2.0, f, alpha);
    case 3:
      return 20.0 * Sx(t, f, alpha) - 15.0 * Sx(t - 1.0, f, alpha) - 15.0 * Sx(t + 1.0, f, alpha) +
             6.0 * Sx(t - 2.0, f, alpha) + 6.0 * Sx(t + 2.0, f, alpha) - Sx(t - 3.0, f, alpha) - Sx(t + 3.0, f, alpha);
    default:
      return std::numeric_limits<double>::quiet_NaN();
  }
}

// [1] eq. (10): BasicSum(J, M, S, F) = sz(0)^2 + (1 - J/M) sz(J/S)^2 + 2 sum_{j=1}^{J-1} (1 - j/M) sz(j/S)^2.
double BasicSum(double j_count, double big_m, double s, double f, int alpha, int d) {
  const double z0 = Sz(0.0, f, alpha, d);
  const double zj = Sz(j_count / s, f, alpha, d);
  double sum = z0 * z0 + (1.0 - j_count / big_m) * zj * zj;
  const long long jmax = static_cast<long long>(j_count);
  for (long long j = 1; j < jmax; ++j) {
    const double z = Sz(static_cast<double>(j) / s, f, alpha, d);
    sum += 2.0 * (1.0 - static_cast<double>(j) / big_m) * z * z;
  }
  return sum;
}

// 1/edf from the basic sum with its normalisation [1] eq. (13).
double InverseEdfFromSum(double j_count, double big_m, double s, double f, int alpha, int d) {
  const double z0 = Sz(0.0, f, alpha, d);
  return BasicSum(j_count, big_m, s, f, alpha, d) / (z0 * z0 * big_m);
}

struct Pair {
  double a0;
  double a1;
};

// [1] Table 1 (modified variances, case 1.2), rows alpha = 2..-4, columns d = 1..3.
Pair Table1(int alpha, int d) {
  static constexpr Pair kTable[7][3] = {
      {{2.0 / 3.0, 1.0 / 3.0}, {7.0 / 9.0, 1.0 / 2.0}, {22.0 / 25.0, 2.0 / 3.0}},
      {{0.840, 0.345}, {0.997, 0.616}, {1.141, 0.843}},
      {{1.079, 0.368}, {1.033, 0.607}, {1.184, 0.848}},
      {{-1, -1}, {1.048, 0.534}, {1.180, 0.816}},
      {{-1, -1}, {1.302, 0.535}, {1.175, 0.777}},
      {{-1, -1}, {-1, -1}, {1.194, 0.703}},
      {{-1, -1}, {-1, -1}, {1.489, 0.702}},
  };
  return kTable[2 - alpha][d - 1];
}

// [1] Table 2 (unmodified variances, cases 2.2 and 3.2).
Pair Table2(int alpha, int d) {
  static constexpr Pair kTable[7][3] = {
      {{3.0 / 2.0, 1.0 / 2.0}, {35.0 / 18.0, 1.0}, {231.0 / 100.0, 3.0 / 2.0}},
      {{78.6, 25.2}, {790.0, 410.0}, {9950.0, 6520.0}},
      {{2.0 / 3.0, 1.0 / 6.0}, {2.0 / 3.0, 1.0 / 3.0}, {7.0 / 9.0, 1.0 / 2.0}},
      {{-1, -1}, {0.852, 0.375}, {0.997, 0.617}},
      {{-1, -1}, {1.079, 0.368}, {1.033, 0.607}},
      {{-1, -1}, {-1, -1}, {1.053, 0.553}},
      {{-1, -1}, {-1, -1}, {1.302, 0.535}},
  };
  return kTable[2 - alpha][d - 1];
}

// [1] Table 3 (flicker PM, unmodified: sz(0) ~ b0 + b1 ln m), by d = 1..3.
Pair Table3(int d) {
  static constexpr Pair kTable[3] = {{6.0, 4.0}, {15.23, 12.0}, {47.8, 40.0}};
  return kTable[d - 1];
}

double Binomial(int n, int k) {
  double r = 1.0;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

std::string Describe(int alpha, int d, long long m, long long n) {
  return "alpha = " + std::to_string(alpha) + ", d = " + std::to_string(d) + ", m = " + std::to_string(m) +
         ", N = " + std::to_string(n);
}

}  // namespace

Expected<double> GreenhallEdf(int alpha, int d, long long m, long long n_phase, bool overlapping, bool modified) {
  return GreenhallEdfWithStride(alpha, d, m, n_phase, overlapping ? 1 : m, modified);
}

Expected<double> GreenhallEdfWithStride(int alpha, int d, long long m, long long n_phase, long long stride,
                                        bool modified) {
  // Input errors throughout: m, N and alpha come from the record (its length,
  // the tau grid over it, the identified noise type), never from a flag directly.
  if (d < 1 || d > 3 || alpha < -4 || alpha > 2 || alpha + 2 * d <= 1 || m < 1) {
    return InputError("Greenhall EDF undefined for " + Describe(alpha, d, m, n_phase) +
                      " (required 1 <= d <= 3, -4 <= alpha <= 2, alpha + 2d > 1, m >= 1)");
  }
  if (stride < 1 || stride > m || m % stride != 0)
    return InputError("Greenhall EDF: stride " + std::to_string(stride) + " samples at " +
                      Describe(alpha, d, m, n_phase) + "; required a divisor of m");
  const double md = static_cast<double>(m);
  const double f = modified ? 1.0 : md;               // filter factor
  const double s = md / static_cast<double>(stride);  // stride factor S = m / stride [1, sec. 3]
  const double filter_length = md / f + md * d;       // L
  const double big_m = 1.0 + std::floor(s * (static_cast<double>(n_phase) - filter_length) / md);
  if (big_m < 1.0) {
    return InputError("Greenhall EDF: no estimator term for " + Describe(alpha, d, m, n_phase));
  }
  const double j_count = std::min(big_m, (d + 1) * s);
  const double r = big_m / s;
  double inv = 0.0;
  if (modified) {  // case 1: modified variances, all alpha
    if (j_count <= kJMax) {
      inv = InverseEdfFromSum(j_count, big_m, s, 1.0, alpha, d);
    } else if (r > d + 1) {
      const Pair p = Table1(alpha, d);
      inv = (p.a0 - p.a1 / r) / r;
    } else {
      const double m_prime = kJMax / r;
      inv = InverseEdfFromSum(kJMax, kJMax, m_prime, 1.0, alpha, d);
    }
  } else if (alpha <= 0) {  // case 2: unmodified, alpha <= 0
    if (j_count <= kJMax) {
      const double fp = md * (d + 1) <= kJMax ? md : kInf;  // variants 2.1a / 2.1b
      inv = InverseEdfFromSum(j_count, big_m, s, fp, alpha, d);
    } else if (r > d + 1) {
      const Pair p = Table2(alpha, d);
      inv = (p.a0 - p.a1 / r) / r;
    } else {
      const double m_prime = kJMax / r;
      inv = InverseEdfFromSum(kJMax, kJMax, m_prime, kInf, alpha, d);
    }
  } else if (alpha == 1) {  // case 3: unmodified flicker PM
    if (j_count <= kJMax) {
      inv = InverseEdfFromSum(j_count, big_m, s, md, 1, d);
    } else if (r > d + 1) {
      const Pair a = Table2(1, d);
      const Pair b = Table3(d);
      const double sz0 = b.a0 + b.a1 * std::log(md);
      inv = (a.a0 - a.a1 / r) / (sz0 * sz0 * r);
    } else {
      const double m_prime = kJMax / r;
      const Pair b = Table3(d);
      const double sz0 = b.a0 + b.a1 * std::log(md);
      inv = BasicSum(kJMax, kJMax, m_prime, m_prime, 1, d) / (sz0 * sz0 * kJMax);
    }
  } else {  // case 4: unmodified white PM, exact (see header)
    const double c2d = Binomial(2 * d, d);
    const long long lags = std::min<long long>(d, static_cast<long long>(std::ceil(r)) - 1);
    double sum = 1.0;
    for (int l = 1; l <= lags; ++l) {
      // autocorrelation at lag l of the filter with coefficients (-1)^k C(d, k)
      double acf = 0.0;
      for (int k = 0; k + l <= d; ++k) {
        acf += Binomial(d, k) * Binomial(d, k + l) * (((l % 2) == 0) ? 1.0 : -1.0);
      }
      const double rho = acf / c2d;
      sum += 2.0 * (1.0 - l / r) * rho * rho;
    }
    inv = sum / big_m;
  }
  if (!(inv > 0.0) || !std::isfinite(inv)) {
    return InputError("Greenhall EDF: non-positive result for " + Describe(alpha, d, m, n_phase));
  }
  return 1.0 / inv;
}

Expected<double> SimpleOverlappingAllanEdf(int alpha, long long m, long long n_phase) {
  // One definition of the table for every layer (lib/power_law_edf.h, n rate
  // samples); flicker PM, which the fitters do not use, is computed here.
  const long long n_rate = n_phase - 1;
  double edf = 0.0;
  switch (alpha) {
    case 2:
      edf = WhitePmEdf(n_rate, m);
      break;
    case 1: {
      const double n = static_cast<double>(n_phase);
      const double md = static_cast<double>(m);
      edf = std::exp(std::sqrt(std::log((n - 1.0) / (2.0 * md)) * std::log((2.0 * md + 1.0) * (n - 1.0) / 4.0)));
      break;
    }
    case 0:
      edf = WhiteFmEdf(n_rate, m);
      break;
    case -1:
      edf = FlickerFmEdf(n_rate, m);
      break;
    case -2:
      edf = RandomWalkFmEdf(n_rate, m);
      break;
    default:
      return InputError("simple OAVAR EDF: alpha = " + std::to_string(alpha) + "; required -2 <= alpha <= 2");
  }
  if (!(edf > 0.0) || !std::isfinite(edf)) {
    return InputError("simple OAVAR EDF: no positive value for " + Describe(alpha, 2, m, n_phase));
  }
  return edf;
}

Expected<double> TotalVarianceEdf(int alpha, long long m, long long n_phase) {
  double b = 0.0;
  double c = 0.0;
  switch (alpha) {
    case 0:
      b = 1.50;
      c = 0.0;
      break;
    case -1:
      b = 1.17;
      c = 0.22;
      break;
    case -2:
      b = 0.93;
      c = 0.36;
      break;
    default:
      return SimpleOverlappingAllanEdf(alpha, m, n_phase);
  }
  const double edf = b * static_cast<double>(n_phase) / static_cast<double>(m) - c;
  if (!(edf > 0.0)) {
    return InputError("TOTVAR EDF: no positive value for " + Describe(alpha, 2, m, n_phase));
  }
  return edf;
}

Expected<double> SampledRandomWalkOverlappingAllanEdf(long long m, long long n_rate) {
  if (m < 1) return InputError("RW EDF: m = " + std::to_string(m) + "; required >= 1");
  const long long big_m = n_rate + 1 - 2 * m;
  if (big_m < 1) {
    return InputError("RW EDF: M = n + 1 - 2m = " + std::to_string(big_m) + "; required >= 1");
  }
  const long double mm = static_cast<long double>(m);
  auto g = [&](long long j) -> long double {
    if (j < 1 || j >= 2 * m) return 0.0L;
    return j < m ? j / mm : (2 * m - j) / mm;
  };
  const long double bm = static_cast<long double>(big_m);
  long double c0 = 0.0L;
  long double var_sum = 0.0L;
  for (long long h = 0; h < std::min<long long>(big_m, 2 * m - 1); ++h) {
    long double c = 0.0L;
    for (long long j = 1; j + h < 2 * m; ++j) c += g(j) * g(j + h);
    if (h == 0) {
      c0 = c;
      var_sum += bm * c * c;
    } else {
      var_sum += 2.0L * (bm - h) * c * c;
    }
  }
  const long double av = 0.5L * c0;
  return static_cast<double>(2.0L * av * av / (var_sum / (2.0L * bm * bm)));
}

Expected<double> StatisticEdf(AllanStatistic statistic, int alpha, long long m, long long n_phase, EdfMethod method) {
  const int d = DifferenceOrder(statistic);
  const int alpha_min = d == 3 ? -4 : -2;
  alpha = std::clamp(alpha, alpha_min, 2);
  if (method == EdfMethod::kSampled && statistic == AllanStatistic::kOverlapping) {
    // Beyond m = 256 the sampled and Greenhall's continuous models agree to
    // < 1e-3 (edf_test), and Greenhall's closed forms are O(1) instead of O(m).
    constexpr long long kExactMaxM = 256;
    if (alpha == 0 && m <= kExactMaxM) {
      const double white[1] = {1.0};
      return ExactOverlappingAllanEdf(white, m, n_phase - 1);
    }
    if (alpha == -2 && m <= kExactMaxM) return SampledRandomWalkOverlappingAllanEdf(m, n_phase - 1);
  }
  switch (statistic) {
    case AllanStatistic::kOverlapping:
      return GreenhallEdf(alpha, 2, m, n_phase, true, false);
    case AllanStatistic::kNonOverlapping:
      return GreenhallEdf(alpha, 2, m, n_phase, false, false);
    case AllanStatistic::kModified:
      return GreenhallEdf(alpha, 2, m, n_phase, true, true);
    case AllanStatistic::kOverlappingHadamard:
      return GreenhallEdf(alpha, 3, m, n_phase, true, false);
    case AllanStatistic::kTotal:
      return TotalVarianceEdf(alpha, m, n_phase);
  }
  return InputError("unknown statistic");
}

Expected<double> ExactOverlappingAllanEdf(std::span<const double> autocovariance, long long m, long long n_rate) {
  if (autocovariance.empty()) return InputError("exact EDF: empty autocovariance");
  if (m < 1) return InputError("exact EDF: m = " + std::to_string(m) + "; required >= 1");
  const long long big_m = n_rate + 1 - 2 * m;
  if (big_m < 1) {
    return InputError("exact EDF: M = n + 1 - 2m = " + std::to_string(big_m) + "; required >= 1");
  }
  const long long span = static_cast<long long>(autocovariance.size());  // gamma(k), 0 <= k < span
  // Prefix sums over k >= 0: q0[k] = sum_{i<k} gamma(i), q1[k] = sum_{i<k} i gamma(i).
  std::vector<long double> q0(static_cast<std::size_t>(span) + 1, 0.0L);
  std::vector<long double> q1(static_cast<std::size_t>(span) + 1, 0.0L);
  for (long long k = 0; k < span; ++k) {
    q0[k + 1] = q0[k] + autocovariance[k];
    q1[k + 1] = q1[k] + static_cast<long double>(k) * autocovariance[k];
  }
  // sum_{j=lo}^{hi} gamma(|j|) (a + b j), split into j < 0 (k = -j) and j >= 0.
  auto range = [&](long long lo, long long hi, long double a, long double b) -> long double {
    long double total = 0.0L;
    if (lo > hi) return total;
    if (lo < 0) {  // k in [max(1, -hi), -lo], weight a - b k
      const long long k_lo = std::max<long long>(1, -hi);
      const long long k_hi = std::min<long long>(span - 1, -lo);
      if (k_lo <= k_hi) total += a * (q0[k_hi + 1] - q0[k_lo]) - b * (q1[k_hi + 1] - q1[k_lo]);
    }
    const long long j_lo = std::max<long long>(0, lo);
    const long long j_hi = std::min<long long>(span - 1, hi);
    if (j_lo <= j_hi) total += a * (q0[j_hi + 1] - q0[j_lo]) + b * (q1[j_hi + 1] - q1[j_lo]);
    return total;
  };
  const long double mm = static_cast<long double>(m);
  const long double inv_m2 = 1.0L / (mm * mm);
  // c(h) = sum_j gamma(j) r(h - j), r piecewise linear in d = h - j.
  auto c_at = [&](long long h) -> long double {
    const long double hd = static_cast<long double>(h);
    long double sum = 0.0L;
    // d in [0, m]: j in [h - m, h], r = (2m - 3h + 3j)/m^2
    sum += range(h - m, h, 2.0L * mm - 3.0L * hd, 3.0L);
    // d in (m, 2m): j in [h - 2m + 1, h - m - 1], r = -(2m - h + j)/m^2
    sum += range(h - 2 * m + 1, h - m - 1, -(2.0L * mm - hd), -1.0L);
    // d in [-m, -1]: j in [h + 1, h + m], r = (2m + 3h - 3j)/m^2
    sum += range(h + 1, h + m, 2.0L * mm + 3.0L * hd, -3.0L);
    // d in (-2m, -m): j in [h + m + 1, h + 2m - 1], r = -(2m + h - j)/m^2
    sum += range(h + m + 1, h + 2 * m - 1, -(2.0L * mm + hd), 1.0L);
    return sum * inv_m2;
  };
  const long long lags = std::min<long long>(big_m, span + 2 * m);
  const long double c0 = c_at(0);
  const long double bm = static_cast<long double>(big_m);
  long double var_sum = bm * c0 * c0;
  for (long long h = 1; h < lags; ++h) {
    const long double c = c_at(h);
    var_sum += 2.0L * (bm - h) * c * c;
  }
  const long double av = 0.5L * c0;
  if (!(av > 0.0L)) return NumericalError("exact EDF: Allan variance <= 0 from the autocovariance");
  const long double var_av = var_sum / (2.0L * bm * bm);
  return static_cast<double>(2.0L * av * av / var_av);
}

Expected<double> OverlappingAllanEdf(int alpha, long long m, long long n_rate, EdfMethod method) {
  return StatisticEdf(AllanStatistic::kOverlapping, alpha, m, n_rate + 1, method);
}

}  // namespace sn
