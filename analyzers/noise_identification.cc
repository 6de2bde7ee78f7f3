#include "analyzers/noise_identification.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "analyzers/allan_kernels.h"

namespace sn {
namespace {

// Least-squares removal of a polynomial trend of degree 1 or 2 (t centred and
// scaled to [-1, 1] so that the normal equations are well conditioned).
void RemoveTrend(std::span<double> z, int degree) {
  const std::size_t n = z.size();
  if (n < static_cast<std::size_t>(degree) + 1) return;
  const long double half = 0.5L * static_cast<long double>(n - 1);
  const long double scale = half > 0 ? 1.0L / half : 1.0L;
  // Accumulate sums of t^k (k <= 4) and t^k z (k <= 2).
  long double st[5] = {0, 0, 0, 0, 0};
  long double sz[3] = {0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const long double t = (static_cast<long double>(i) - half) * scale;
    long double p = 1.0L;
    for (int k = 0; k <= 2 * degree; ++k) {
      st[k] += p;
      if (k <= degree) sz[k] += p * z[i];
      p *= t;
    }
  }
  long double coef[3] = {0, 0, 0};
  if (degree == 1) {
    // t is centred: st[1] = 0 exactly in theory; solve the 2x2 system anyway.
    const long double det = st[0] * st[2] - st[1] * st[1];
    coef[0] = (sz[0] * st[2] - st[1] * sz[1]) / det;
    coef[1] = (st[0] * sz[1] - st[1] * sz[0]) / det;
  } else {
    // 3x3 normal equations A c = b, A_ij = st[i+j]; Cramer's rule in long double.
    long double a[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a[i][j] = st[i + j];
    auto det3 = [](long double m[3][3]) {
      return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
             m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const long double det = det3(a);
    for (int c = 0; c < 3; ++c) {
      long double b[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) b[i][j] = (j == c) ? sz[i] : a[i][j];
      coef[c] = det3(b) / det;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    const long double t = (static_cast<long double>(i) - half) * scale;
    const long double fit = coef[0] + t * (coef[1] + t * coef[2]);
    z[i] = static_cast<double>(z[i] - fit);
  }
}

// R(n) = MVAR/AVAR theory [2, Table 10]: white PM 1/m; flicker PM with the
// measurement bandwidth f_h = 1/(2 tau0).
double RnTheoryWhitePm(long long m) { return 1.0 / static_cast<double>(m); }
double RnTheoryFlickerPm(long long m) {
  const double pi2 = std::numbers::pi * std::numbers::pi;
  const double avar = (1.038 + 3.0 * std::log(std::numbers::pi * static_cast<double>(m))) / (4.0 * pi2);
  const double mvar = 3.0 * std::log(256.0 / 27.0) / (8.0 * pi2);
  return mvar / avar;
}

}  // namespace

double Lag1Autocorrelation(std::span<const double> series) {
  const std::size_t n = series.size();
  if (n < 2) return 0.0;
  long double mean = 0.0L;
  for (double v : series) mean += v;
  mean /= static_cast<long double>(n);
  long double num = 0.0L;
  long double den = 0.0L;
  for (std::size_t i = 0; i < n; ++i) {
    const long double a = series[i] - mean;
    den += a * a;
    if (i + 1 < n) num += a * (series[i + 1] - mean);
  }
  return den > 0.0L ? static_cast<double>(num / den) : 0.0;
}

Expected<NoiseIdentification> IdentifyNoiseLag1(std::span<double> series, bool is_phase, int max_phase_differences) {
  if (static_cast<long long>(series.size()) < kMinLag1Points) {
    return InputError("lag-1 noise identification needs >= " + std::to_string(kMinLag1Points) + " points, got " +
                      std::to_string(series.size()));
  }
  RemoveTrend(series, is_phase ? 2 : 1);
  // Phase data are differenced up to dmax times, frequency data one time less
  // (they are already the first difference of the phase).
  const int d_max = is_phase ? max_phase_differences : max_phase_differences - 1;
  std::span<double> z = series;
  for (int d = 0;; ++d) {
    const double r1 = Lag1Autocorrelation(z);
    const double delta = r1 / (1.0 + r1);
    if (delta < 0.25 || d >= d_max || z.size() < 3) {
      NoiseIdentification id;
      const double offset = is_phase ? 2.0 : 0.0;
      id.alpha_estimate = -2.0 * (delta + d) + offset;
      id.alpha = static_cast<int>(-std::round(2.0 * delta) - 2.0 * d + offset);
      id.differences = d;
      id.method = NoiseIdMethod::kLag1Autocorrelation;
      const int alpha_min = max_phase_differences >= 3 ? -4 : -2;
      id.alpha = std::clamp(id.alpha, alpha_min, 2);
      return id;
    }
    for (std::size_t i = 0; i + 1 < z.size(); ++i) z[i] = z[i + 1] - z[i];
    z = z.first(z.size() - 1);
  }
}

double B1Theory(double n, int mu) {
  if (mu == 0) return n * std::log(n) / (2.0 * (n - 1.0) * std::numbers::ln2);
  return n * (1.0 - std::pow(n, mu)) / (2.0 * (n - 1.0) * (1.0 - std::pow(2.0, mu)));
}

int B1Mu(int alpha) { return alpha >= 1 ? -2 : -1 - alpha; }

namespace {

Status CheckFactor(long long n_pts, long long m) {
  if (m < 1 || n_pts < 2 * m + 1)
    return InputError("noise identification: m = " + std::to_string(m) + " needs more than " + std::to_string(2 * m) +
                      " phase points, got " + std::to_string(n_pts));
  return {};
}

}  // namespace

long long AveragesForIdentification(long long n_pts, long long m) {
  const long long averages = (n_pts - 1) / m;
  return averages >= kMinLag1Points ? std::min(averages, kMaxLag1Points) : averages;
}

Expected<NoiseIdentification> IdentifyNoiseAtFactor(std::span<const double> x, long long m, bool phase_input,
                                                    AllanStatistic statistic, std::vector<double>& scratch) {
  const long long n_pts = static_cast<long long>(x.size());
  if (auto ok = CheckFactor(n_pts, m); !ok) return std::unexpected(ok.error());
  // The lag-1 method runs on the m-sample frequency averages for both input
  // kinds (for phase data: the differences of the m-decimated phase). On the
  // reference sets this reproduces Stable32's Alpha column wherever the method
  // applies, including Cs 5071A at m = 10^4 where the decimated-phase variant
  // (quadratic detrend of 56 points) reads white PM instead of white FM.
  (void)phase_input;
  const long long used = AveragesForIdentification(n_pts, m);
  std::vector<double> sums(static_cast<std::size_t>(used));
  for (long long k = 0; k < used; ++k) sums[k] = x[(k + 1) * m] - x[k * m];
  const auto modified_ratio = [&]() -> double {
    const long long ms[1] = {m};
    double mvar[1];
    double oavar[1];
    AllanVariances(AllanStatistic::kModified, x, ms, mvar);
    AllanVariances(AllanStatistic::kOverlapping, x, ms, oavar);
    return mvar[0] / oavar[0];
  };
  return IdentifyNoiseFromSums(std::move(sums), n_pts, m, statistic, modified_ratio, scratch);
}

Expected<NoiseIdentification> IdentifyNoiseFromSums(std::vector<double> sums, long long n_pts, long long m,
                                                    AllanStatistic statistic,
                                                    const std::function<double()>& modified_ratio,
                                                    std::vector<double>& scratch) {
  if (auto ok = CheckFactor(n_pts, m); !ok) return std::unexpected(ok.error());
  const int dmax = DifferenceOrder(statistic);
  const long long averages = (n_pts - 1) / m;
  if (averages >= kMinLag1Points) {
    scratch = std::move(sums);
    return IdentifyNoiseLag1(std::span<double>(scratch.data(), scratch.size()), false, dmax);
  }
  // B1 ratio on the m-sample averages: standard variance / Allan variance.
  scratch = std::move(sums);
  long double mean = 0.0L;
  for (double v : scratch) mean += v;
  mean /= static_cast<long double>(averages);
  long double var = 0.0L;
  long double avar = 0.0L;
  for (long long k = 0; k < averages; ++k) {
    var += (scratch[k] - mean) * (scratch[k] - mean);
    if (k + 1 < averages) {
      const long double dlt = static_cast<long double>(scratch[k + 1]) - scratch[k];
      avar += dlt * dlt;
    }
  }
  NoiseIdentification id;
  id.method = NoiseIdMethod::kB1Ratio;
  const int alpha_min = dmax >= 3 ? -4 : -2;
  if (averages < 2 || !(avar > 0.0L)) {
    id.alpha = 0;
    return id;
  }
  var /= static_cast<long double>(averages - 1);
  avar /= 2.0L * static_cast<long double>(averages - 1);
  const double b1 = static_cast<double>(var / avar);
  const double n_avg = static_cast<double>(averages);
  // Walk mu upwards from -2 while B1 exceeds the geometric-mean boundary to the next mu.
  int mu = -2;
  const int mu_max = B1Mu(alpha_min);
  while (mu < mu_max) {
    const double lo = B1Theory(n_avg, mu);
    const double hi = B1Theory(n_avg, mu + 1);
    const double boundary = (lo > 0.0 && hi > 0.0) ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
    if (b1 < boundary) break;
    ++mu;
  }
  if (mu > -2) {
    id.alpha = std::clamp(-1 - mu, alpha_min, 2);  // mu -1 -> 0, 0 -> -1, 1 -> -2, ...
    id.alpha_estimate = id.alpha;
    return id;
  }
  // mu = -2: white or flicker PM, told apart by R(n) = MVAR / AVAR.
  id.alpha = 2;
  if (TermCount(AllanStatistic::kModified, n_pts, m) >= 1) {
    const double rn = modified_ratio();
    const double boundary = std::sqrt(RnTheoryWhitePm(m) * RnTheoryFlickerPm(m));
    id.alpha = rn > boundary ? 1 : 2;
  }
  id.alpha_estimate = id.alpha;
  return id;
}

}  // namespace sn
