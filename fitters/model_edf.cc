#include "fitters/model_edf.h"

#include <algorithm>
#include <cmath>

#include "lib/noise_theory.h"

namespace sn {

double ModelAllanSlope(const NoiseModel& model, long long m, double tau0_s) {
  // Share-weighted nominal slopes: each term's ADEV slope (quantization -1,
  // white -1/2, flicker 0, random walk +1/2, ramp +1; a GM's local slope from its
  // continuous form over tau/sqrt2 .. tau sqrt2) weighted by its share of the AV
  // at m. Exact for pure power laws at every m (a finite difference of the sampled
  // forms is not: the sampled random walk has slope 0.29 between m = 1 and 2).
  const double tau = static_cast<double>(m) * tau0_s;
  double total = 0.0, weighted = 0.0;
  auto add = [&](double av, double mu) {
    if (av > 0.0 && std::isfinite(av)) total += av, weighted += av * mu;
  };
  if (model.quantization) add(theory::QuantizationAllanVariance(model.quantization->value, tau), -1.0);
  if (model.white) add(theory::WhiteAllanVariance(model.white->value, tau), -0.5);
  if (model.bias_instability) add(theory::BiasInstabilityPlateauAllanVariance(model.bias_instability->value), 0.0);
  for (const GaussMarkovTerm& gm : model.gauss_markov) {
    const double s = gm.sigma.value, t = gm.correlation_time_s.value;
    const double lo = theory::GaussMarkovContinuousAllanVariance(s, t, tau / std::sqrt(2.0));
    const double hi = theory::GaussMarkovContinuousAllanVariance(s, t, tau * std::sqrt(2.0));
    const double mu = (lo > 0.0 && hi > 0.0) ? 0.5 * std::log(hi / lo) / std::log(2.0) : 0.0;
    add(theory::GaussMarkovAllanVariance(s, t, m, tau0_s), std::isfinite(mu) ? mu : 0.0);
  }
  if (model.random_walk) add(theory::RandomWalkAllanVariance(model.random_walk->value, m, tau0_s), 0.5);
  if (model.rate_ramp) add(theory::RateRampAllanVariance(model.rate_ramp->value, tau), 1.0);
  // A tone: ADEV rises as tau below its peak (pi f0 tau = 1.166) and falls as
  // 1/tau beyond it (the envelope of IEEE Std 952 C.6).
  for (const SinusoidTerm& s : model.sinusoids)
    add(theory::SinusoidAllanVariance(s.amplitude.value, s.frequency_hz, m, tau0_s),
        3.14159265358979323846 * s.frequency_hz * tau < 1.166 ? 0.5 : -1.0);
  if (!(total > 0.0)) return 0.0;
  return std::clamp(weighted / total, -1.0, 0.5);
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
