#include "fitters/model_edf.h"

#include <algorithm>
#include <cmath>

#include "lib/noise_theory.h"

namespace sn {

double WhitePmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  return (N + 1.0) * (N - 2.0 * md) / (2.0 * (N - md));
}

double WhiteFmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  return (3.0 * (N - 1.0) / (2.0 * md) - 2.0 * (N - 2.0) / N) * 4.0 * md * md / (4.0 * md * md + 5.0);
}

double FlickerFmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  if (m == 1) return 2.0 * (N - 2.0) * (N - 2.0) / (2.3 * N - 4.9);
  return 5.0 * N * N / (4.0 * md * (N + 3.0 * md));
}

double RandomWalkFmEdf(long long n, long long m) {
  const double N = static_cast<double>(n + 1), md = static_cast<double>(m);
  return (N - 2.0) / md * ((N - 1.0) * (N - 1.0) - 3.0 * md * (N - 1.0) + 4.0 * md * md) / ((N - 3.0) * (N - 3.0));
}

double ModelAllanSlope(const NoiseModel& model, long long m, double tau0_s) {
  const long long lo = std::max(1LL, m / 2);
  const long long hi = 2 * m;
  const double av_lo = theory::ModelAllanVariance(model, lo, tau0_s);
  const double av_hi = theory::ModelAllanVariance(model, hi, tau0_s);
  double mu = 0.0;
  if (av_lo > 0.0 && av_hi > 0.0)
    mu = 0.5 * std::log(av_hi / av_lo) / std::log(static_cast<double>(hi) / static_cast<double>(lo));
  if (!std::isfinite(mu)) mu = 0.0;
  return std::clamp(mu, -1.0, 0.5);
}

double ModelAllanEdf(const NoiseModel& model, long long m, double tau0_s, long long n) {
  const double mu = ModelAllanSlope(model, m, tau0_s);
  const double anchors_mu[] = {-1.0, -0.5, 0.0, 0.5};
  const double anchors_edf[] = {WhitePmEdf(n, m), WhiteFmEdf(n, m), FlickerFmEdf(n, m), RandomWalkFmEdf(n, m)};
  int seg = 0;
  while (seg < 2 && mu > anchors_mu[seg + 1]) ++seg;
  const double t = (mu - anchors_mu[seg]) / (anchors_mu[seg + 1] - anchors_mu[seg]);
  const double e0 = std::max(anchors_edf[seg], 1.0), e1 = std::max(anchors_edf[seg + 1], 1.0);
  const double edf = std::exp((1.0 - t) * std::log(e0) + t * std::log(e1));
  return std::isfinite(edf) ? std::max(edf, 1.0) : 1.0;
}

std::vector<double> AllanCorrelationMatrix(std::span<const long long> m, std::span<const double> slopes) {
  constexpr double kPower = 1.5;
  const double anchors_mu[] = {-1.0, -0.5, 0.0, 0.5};
  const double anchors_c[] = {1.9, 0.67, 0.39, 0.14};
  auto c_of = [&](double mu) {
    mu = std::clamp(mu, -1.0, 0.5);
    int seg = 0;
    while (seg < 2 && mu > anchors_mu[seg + 1]) ++seg;
    const double t = (mu - anchors_mu[seg]) / (anchors_mu[seg + 1] - anchors_mu[seg]);
    return (1.0 - t) * anchors_c[seg] + t * anchors_c[seg + 1];
  };
  const std::size_t J = m.size();
  std::vector<double> s(J, 0.0);
  for (std::size_t j = 1; j < J; ++j) {
    const double d = std::log2(static_cast<double>(m[j]) / static_cast<double>(m[j - 1]));
    s[j] = s[j - 1] + std::pow(c_of(0.5 * (slopes[j] + slopes[j - 1])), 1.0 / kPower) * d;
  }
  std::vector<double> r(J * J);
  for (std::size_t i = 0; i < J; ++i)
    for (std::size_t j = 0; j < J; ++j) r[i * J + j] = std::exp(-std::pow(std::abs(s[i] - s[j]), kPower));
  return r;
}

}  // namespace sn
