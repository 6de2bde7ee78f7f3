// Closed-form Allan variance and one-sided PSD of every IEEE-952 noise term,
// as templates usable with double and with ceres::Jet (the fitters
// differentiate through them). Header-only, no Ceres dependency: the Jet
// overloads of exp/expm1/sqrt are found by argument-dependent lookup.
//
// Conventions (docs/theory.md, Conventions): parameters in SI (signal units and
// seconds); tau = m * tau0; the PSD is ONE-sided, G(f) [units^2/Hz], with
// AV(tau) = 2 * integral_0^inf G(f) sin^4(pi f tau) / (pi f tau)^2 df.
// White noise of coefficient N (AV = N^2/tau) has G = 2 N^2.
//
// "Sampled" forms are exact for the discrete-time sequences the simulator
// produces (rate samples at tau0), "continuous" ones are the IEEE-952
// textbook forms; they differ at small m (GM and random walk: factor
// 1 + 1/(2 m^2), i.e. 1.5 at m = 1). The fitters use the sampled forms.
//
// References
//  [1] IEEE Std 952-1997, Annex C (Allan variance of the noise terms, C.1-C.5).
//  [2] W. J. Riley, Handbook of Frequency Stability Analysis, NIST SP 1065 (2008).
//  [3] N. El-Sheimy, H. Hou, X. Niu, IEEE TIM 57(1), 2008, eq. (22) (GM AV).
//  [4] docs/theory.md, Conventions (project design note; numeric checks).
#pragma once

#include <cmath>
#include <complex>
#include <numbers>

#include "lib/noise_model.h"

namespace sn::theory {

// ---------------------------------------------------------------------------
// Special function
// ---------------------------------------------------------------------------

/// Cosine integral Ci(x) = gamma + ln x + integral_0^x (cos t - 1)/t dt, x > 0.
/// Power series for x <= 2, the continued fraction of E1(ix) (Lentz) above
/// (Numerical Recipes 3rd ed., section 6.8.2). Relative accuracy ~1e-14.
/// Returns -inf at x = 0 and NaN for x < 0.
inline double CosineIntegral(double x) {
  constexpr double kEuler = 0.57721566490153286061;
  if (x < 0.0) return std::nan("");
  if (x == 0.0) return -INFINITY;
  if (x <= 2.0) {
    // Ci(x) = gamma + ln x + sum_{k>=1} (-x^2)^k / (2k (2k)!)
    double sum = 0.0;
    double term = 1.0;  // (-x^2)^k / (2k)!
    for (int k = 1; k < 60; ++k) {
      term *= -x * x / ((2.0 * k - 1.0) * (2.0 * k));
      const double add = term / (2.0 * k);
      sum += add;
      if (std::abs(add) < 1e-17 * std::abs(sum)) break;
    }
    return kEuler + std::log(x) + sum;
  }
  // E1(ix) = exp(-ix) * 1/(1+ix- 1/(3+ix- 4/(5+ix- ...))); Ci(x) = -Re E1(ix).
  using C = std::complex<double>;
  const double tiny = 1e-300;
  C b(1.0, x);
  C c(1.0 / tiny, 0.0);
  C d = 1.0 / b;
  C h = d;
  for (int i = 1; i < 200; ++i) {
    const double a = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const C del = c * d;
    h *= del;
    if (std::abs(del.real() - 1.0) + std::abs(del.imag()) < 1e-16) break;
  }
  h *= C(std::cos(x), -std::sin(x));
  return -h.real();
}

// ---------------------------------------------------------------------------
// Allan variance of each term [units^2]
// ---------------------------------------------------------------------------

/// Angle (velocity) quantization Q [units*s]: AV = 3 Q^2 / tau^2 [1, C.1].
/// Exact for every m when the rate is the first difference of a white angle
/// error of variance Q^2 (the simulator's model), since the Allan difference is
/// then (x_{k+2m} - 2 x_{k+m} + x_k) / tau.
template <typename T>
T QuantizationAllanVariance(const T& q, double tau_s) {
  return 3.0 * q * q / (tau_s * tau_s);
}

/// White rate noise N [units/sqrt(Hz)] (ARW/VRW): AV = N^2 / tau [1, C.2];
/// exact for sampled white noise of per-sample variance N^2 / tau0.
template <typename T>
T WhiteAllanVariance(const T& n, double tau_s) {
  return n * n / tau_s;
}

/// Bias instability plateau (flicker FM, alpha = -1): AV = (2 ln2 / pi) B^2,
/// B [units]; the limit of the exact form below for tau >> 1/f0 [1, C.3].
/// ADEV = 0.6643 B, hence the read-off B = ADEV_min / 0.664.
template <typename T>
T BiasInstabilityPlateauAllanVariance(const T& b) {
  return (2.0 * std::numbers::ln2 / std::numbers::pi) * b * b;
}

/// The tau-dependent factor of the exact IEEE-952 flicker form, for a two-sided
/// PSD S2 = B^2 / (2 pi f) on 0 < f <= f0 (zero above) [1, eq. C.19]:
///   AV / B^2 = (2/pi) [ln2 - sin^3 x / (2 x^2) (sin x + 4 x cos x) + Ci(2x) - Ci(4x)],
/// x = pi f0 tau. Tends to (2 ln2 / pi) for x -> inf; matches the PSD integral
/// to 1.5e-9 (docs/theory.md, Conventions).
inline double BiasInstabilityShape(double tau_s, double cutoff_hz) {
  const double x = std::numbers::pi * cutoff_hz * tau_s;
  const double s = std::sin(x);
  const double c = std::cos(x);
  return (2.0 / std::numbers::pi) * (std::numbers::ln2 - s * s * s / (2.0 * x * x) * (s + 4.0 * x * c) +
                                     CosineIntegral(2.0 * x) - CosineIntegral(4.0 * x));
}

/// Exact IEEE-952 bias instability AV with the high-frequency cutoff f0 [Hz]:
/// B^2 * BiasInstabilityShape(tau, f0). Linear in B^2, so Jets pass through.
template <typename T>
T BiasInstabilityAllanVariance(const T& b, double tau_s, double cutoff_hz) {
  return b * b * BiasInstabilityShape(tau_s, cutoff_hz);
}

/// Rate random walk K [units/sqrt(s)], sampled (discrete random walk with
/// per-step variance K^2 tau0): AV = K^2 tau0 (2 m^2 + 1) / (6 m)
/// (docs/theory.md, Conventions; -> K^2 tau / 3, the continuous form [1, C.4]).
template <typename T>
T RandomWalkAllanVariance(const T& k, long long m, double tau0_s) {
  const double md = static_cast<double>(m);
  return k * k * (tau0_s * (2.0 * md * md + 1.0) / (6.0 * md));
}

/// Continuous-time rate random walk: AV = K^2 tau / 3 [1, C.4].
template <typename T>
T RandomWalkContinuousAllanVariance(const T& k, double tau_s) {
  return k * k * (tau_s / 3.0);
}

/// Rate ramp R [units/s]: AV = R^2 tau^2 / 2 [1, C.5]; exact for a sampled ramp.
template <typename T>
T RateRampAllanVariance(const T& r, double tau_s) {
  return r * r * (tau_s * tau_s / 2.0);
}

/// Sinusoid of amplitude A [units] and frequency f0, sampled at tau0 with a
/// random phase: the m-sample means are a sinusoid of amplitude
/// A sin(pi f0 m tau0) / (m sin(pi f0 tau0)), their first difference at lag m
/// multiplies that by 2 sin(pi f0 m tau0), and AV is half its mean square:
///   AV(m) = A^2 sin^4(pi f0 m tau0) / (m sin(pi f0 tau0))^2,
/// which tends to IEEE Std 952 C.6, A^2 (sin^2(pi f0 tau) / (pi f0 tau))^2, as tau0 -> 0.
template <typename T>
T SinusoidAllanVariance(const T& a, double f0_hz, long long m, double tau0_s) {
  constexpr double kPi = 3.14159265358979323846;
  const double md = static_cast<double>(m);
  const double s = std::sin(kPi * f0_hz * md * tau0_s);
  const double d = md * std::sin(kPi * f0_hz * tau0_s);
  return a * a * (s * s * s * s / (d * d));
}

/// Exact AV of the SAMPLED first-order Gauss-Markov (AR(1)) sequence of
/// stationary std sigma [units] and correlation time T [s], averaged over m
/// samples of tau0 (docs/theory.md, Conventions):
///   AV(m) = sigma^2 [m (1 - phi^2) - 3 phi + 4 phi^{m+1} - phi^{2m+1}] / [m^2 (1 - phi)^2],
/// phi = exp(-a), a = tau0 / T, evaluated as
///   num = -m expm1(-2a) - 3 expm1(-a) + 4 expm1(-(m+1)a) - expm1(-(2m+1)a),
///   den = m^2 expm1(-a)^2.
/// The first- and second-order terms of num cancel exactly; when (2m+1) a is
/// small the expm1 form still loses digits, so there the Taylor series
/// num = sum_{j>=3} (-a)^j / j! [-m 2^j - 3 + 4 (m+1)^j - (2m+1)^j] is used
/// (leading term a^3 (4 m^3 + 2 m) / 6, i.e. the random walk with K^2 = 2 sigma^2/T).
/// Differs from the continuous form by 1 + 1/(2 m^2) for T >> tau.
template <typename T>
T GaussMarkovAllanVariance(const T& sigma, const T& correlation_time_s, long long m, double tau0_s) {
  using std::expm1;
  const double md = static_cast<double>(m);
  const T a = tau0_s / correlation_time_s;
  const T var = sigma * sigma;
  const double span = 2.0 * md + 1.0;
  if (span * a < 1e-2) {
    // Series in a, j = 3..9: truncation error ~((2m+1)a)^7 / 10! relative to the a^3 term.
    T num = a * 0.0;
    T a_pow = a * a * a;  // a^j with sign handled below
    double factorial = 6.0;
    double two_j = 8.0, mp1_j = (md + 1.0) * (md + 1.0) * (md + 1.0), span_j = span * span * span;
    for (int j = 3; j <= 9; ++j) {
      const double bracket = -md * two_j - 3.0 + 4.0 * mp1_j - span_j;
      const double sign = (j % 2 == 0) ? 1.0 : -1.0;
      num += a_pow * (sign * bracket / factorial);
      a_pow *= a;
      factorial *= (j + 1.0);
      two_j *= 2.0;
      mp1_j *= (md + 1.0);
      span_j *= span;
    }
    const T em1 = expm1(-a);
    return var * num / (md * md * em1 * em1);
  }
  const T num = -md * expm1(-2.0 * a) - 3.0 * expm1(-a) + 4.0 * expm1(-(md + 1.0) * a) - expm1(-span * a);
  const T em1 = expm1(-a);
  return var * num / (md * md * em1 * em1);
}

/// Continuous-time GM AV (El-Sheimy 2008 [3], written with sigma):
///   AV(tau) = (2 sigma^2 T / tau) [1 - (T / (2 tau)) (3 - 4 e^{-tau/T} + e^{-2 tau/T})].
/// Peak ADEV 0.6174 sigma at tau = 1.8926 T. Use only for tau >> tau0.
/// For u = tau/T < 1e-2 the bracket cancels; there the series
/// AV = 2 sigma^2 sum_{j>=3} (-1)^{j+1} (2^j - 4) u^{j-2} / (2 j!) = 2 sigma^2 (u/3 - u^2/4 + ...)
/// is used.
template <typename T>
T GaussMarkovContinuousAllanVariance(const T& sigma, const T& correlation_time_s, double tau_s) {
  using std::exp;
  const T u = tau_s / correlation_time_s;
  if (u < 1e-2) {
    T sum = u * 0.0;
    T u_pow = u;  // u^{j-2}
    double factorial = 6.0, two_j = 8.0;
    for (int j = 3; j <= 10; ++j) {
      const double sign = (j % 2 == 1) ? 1.0 : -1.0;
      sum += u_pow * (sign * (two_j - 4.0) / (2.0 * factorial));
      u_pow *= u;
      factorial *= (j + 1.0);
      two_j *= 2.0;
    }
    return 2.0 * sigma * sigma * sum;
  }
  return 2.0 * sigma * sigma / u * (1.0 - (3.0 - 4.0 * exp(-u) + exp(-2.0 * u)) / (2.0 * u));
}

// ---------------------------------------------------------------------------
// One-sided PSD of each term, G(f) [units^2/Hz]
// ---------------------------------------------------------------------------

/// Quantization, continuous approximation: G = 2 (2 pi f)^2 Q^2 tau0 [1, C.1].
template <typename T>
T QuantizationPsd(const T& q, double f_hz, double tau0_s) {
  const double w = 2.0 * std::numbers::pi * f_hz;
  return 2.0 * w * w * tau0_s * q * q;
}

/// Quantization, exact for the differenced white angle sequence, 0 < f <= fs/2:
/// G = 8 Q^2 sin^2(pi f tau0) / tau0.
template <typename T>
T QuantizationSampledPsd(const T& q, double f_hz, double tau0_s) {
  const double s = std::sin(std::numbers::pi * f_hz * tau0_s);
  return q * q * (8.0 * s * s / tau0_s);
}

/// White: G = 2 N^2 (one-sided; the two-sided level is N^2).
template <typename T>
T WhitePsd(const T& n) {
  return 2.0 * n * n;
}

/// Bias instability: G = B^2 / (pi f) for f <= f0, 0 above [1, C.3].
template <typename T>
T BiasInstabilityPsd(const T& b, double f_hz, double cutoff_hz = INFINITY) {
  if (f_hz > cutoff_hz) return b * 0.0;
  return b * b / (std::numbers::pi * f_hz);
}

/// Random walk, continuous: G = K^2 / (2 pi^2 f^2) [1, C.4].
template <typename T>
T RandomWalkPsd(const T& k, double f_hz) {
  return k * k / (2.0 * std::numbers::pi * std::numbers::pi * f_hz * f_hz);
}

/// Random walk, exact for the sampled walk (per-step variance K^2 tau0), 0 < f <= fs/2:
/// G = K^2 tau0^2 / (2 sin^2(pi f tau0)).
template <typename T>
T RandomWalkSampledPsd(const T& k, double f_hz, double tau0_s) {
  const double s = std::sin(std::numbers::pi * f_hz * tau0_s);
  return k * k * (tau0_s * tau0_s / (2.0 * s * s));
}

/// Rate ramp, the formal IEEE expression G = 2 R^2 / (2 pi f)^3 [1, C.5]. A ramp is
/// deterministic: its AV integral diverges at f -> 0 and Welch removes it with the
/// mean/detrend, so the PSD fit does not use this term.
template <typename T>
T RateRampPsd(const T& r, double f_hz) {
  const double w = 2.0 * std::numbers::pi * f_hz;
  return 2.0 * r * r / (w * w * w);
}

/// First-order GM, continuous: G = 4 sigma^2 T / (1 + (2 pi f T)^2).
template <typename T>
T GaussMarkovPsd(const T& sigma, const T& correlation_time_s, double f_hz) {
  const T wt = 2.0 * std::numbers::pi * f_hz * correlation_time_s;
  return 4.0 * sigma * sigma * correlation_time_s / (1.0 + wt * wt);
}

/// First-order GM, exact for the sampled AR(1) sequence (aliasing included),
/// 0 < f <= fs/2: G = 2 tau0 sigma^2 (1 - phi^2) / |1 - phi e^{-i w}|^2,
/// w = 2 pi f tau0, |1 - phi e^{-iw}|^2 = (1 - phi)^2 + 4 phi sin^2(w/2).
/// Evaluated with expm1 so that phi -> 1 keeps its digits.
template <typename T>
T GaussMarkovSampledPsd(const T& sigma, const T& correlation_time_s, double f_hz, double tau0_s) {
  using std::exp;
  using std::expm1;
  const T a = tau0_s / correlation_time_s;
  const T one_minus_phi = -expm1(-a);
  const T one_minus_phi2 = -expm1(-2.0 * a);
  const T phi = exp(-a);
  const double s = std::sin(std::numbers::pi * f_hz * tau0_s);
  return 2.0 * tau0_s * sigma * sigma * one_minus_phi2 / (one_minus_phi * one_minus_phi + 4.0 * phi * (s * s));
}

// ---------------------------------------------------------------------------
// Whole model
// ---------------------------------------------------------------------------

/// Allan variance [units^2] of a composite NoiseModel at averaging factor m
/// (tau = m tau0): the sum of the terms' AVs (independent processes add),
/// sampled forms for GM and random walk, the plateau for bias instability
/// (the contract's "flat floor", docs/formats.md, params.yaml). The constant bias does
/// not enter. Parameters are taken from `.value`.
inline double ModelAllanVariance(const NoiseModel& model, long long m, double tau0_s) {
  const double tau = static_cast<double>(m) * tau0_s;
  double av = 0.0;
  if (model.quantization) av += QuantizationAllanVariance(model.quantization->value, tau);
  if (model.white) av += WhiteAllanVariance(model.white->value, tau);
  if (model.bias_instability) av += BiasInstabilityPlateauAllanVariance(model.bias_instability->value);
  for (const GaussMarkovTerm& gm : model.gauss_markov)
    av += GaussMarkovAllanVariance(gm.sigma.value, gm.correlation_time_s.value, m, tau0_s);
  if (model.random_walk) av += RandomWalkAllanVariance(model.random_walk->value, m, tau0_s);
  if (model.rate_ramp) av += RateRampAllanVariance(model.rate_ramp->value, tau);
  for (const SinusoidTerm& s : model.sinusoids)
    av += SinusoidAllanVariance(s.amplitude.value, s.frequency_hz, m, tau0_s);
  return av;
}

/// One-sided PSD [units^2/Hz] of a composite model at 0 < f <= fs/2 with the
/// sampled forms (what a Welch estimate of the simulated sequence converges to,
/// apart from window leakage); bias instability as B^2/(pi f); the rate ramp
/// is left out (deterministic, removed by detrending).
inline double ModelPsd(const NoiseModel& model, double f_hz, double tau0_s) {
  double g = 0.0;
  if (model.quantization) g += QuantizationSampledPsd(model.quantization->value, f_hz, tau0_s);
  if (model.white) g += WhitePsd(model.white->value);
  if (model.bias_instability) g += BiasInstabilityPsd(model.bias_instability->value, f_hz);
  for (const GaussMarkovTerm& gm : model.gauss_markov)
    g += GaussMarkovSampledPsd(gm.sigma.value, gm.correlation_time_s.value, f_hz, tau0_s);
  if (model.random_walk) g += RandomWalkSampledPsd(model.random_walk->value, f_hz, tau0_s);
  return g;
}

}  // namespace sn::theory
