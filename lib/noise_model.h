// The noise-model vocabulary shared by the simulator, the fitters, the Kalman
// estimator and the writers (docs/formats.md, params.yaml). Values are in the signal's
// own units and seconds; only the report converts to conventional units.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace sn {

/// A fitted or given value with its standard error and its Cramér-Rao bound
/// for the record it was fitted from (fitters/cramer_rao.h), each NaN when the
/// source gives none.
struct Parameter {
  double value = 0.0;
  double stderr_ = std::numeric_limits<double>::quiet_NaN();
  double crb = std::numeric_limits<double>::quiet_NaN();  ///< bound on the standard deviation, the value's units
  [[nodiscard]] bool has_stderr() const { return std::isfinite(stderr_); }
  [[nodiscard]] bool has_crb() const { return std::isfinite(crb); }
};

/// First-order Gauss-Markov term (docs/theory.md, Conventions):
/// db/dt = -b/T + sqrt(2 sigma^2 / T) w(t); sigma^2 is the *stationary* variance.
struct GaussMarkovTerm {
  Parameter sigma;               ///< stationary std [units]
  Parameter correlation_time_s;  ///< T [s]
  /// false when the record cannot separate sigma from T (T beyond ~L/3: random-walk
  /// like; or T of a few samples: white-like). Only the equivalent is then meaningful.
  bool identifiable = true;
  /// Driving intensity q = 2 sigma^2 / T [units^2/s]; also the random-walk
  /// equivalent K^2 for tau << T (docs/theory.md, Conventions).
  [[nodiscard]] double DrivingPsd() const { return 2.0 * sigma.value * sigma.value / correlation_time_s.value; }
};

/// Sinusoidal term (IEEE Std 952-1997, Annex C): y = A sin(2 pi f0 t + phase),
/// a tone from the platform or the electronics. A is fitted; f0 is taken from
/// the FFT line search (the Allan curve cannot resolve it better) and held.
struct SinusoidTerm {
  Parameter amplitude;        ///< A = Omega_0 [units]
  double frequency_hz = 0.0;  ///< f0 [Hz]
};

/// One channel's composite model; a term is present only if it is part of the model.
struct NoiseModel {
  std::optional<Parameter> quantization;      ///< Q [units*s]; AV = 3 Q^2 / tau^2
  std::optional<Parameter> white;             ///< N [units/sqrt(Hz)]; AV = N^2 / tau
  std::optional<Parameter> bias_instability;  ///< B [units]; AV floor (2 ln2/pi) B^2
  std::vector<GaussMarkovTerm> gauss_markov;  ///< any number of GM terms
  std::optional<Parameter> random_walk;       ///< K [units/sqrt(s)]; AV = K^2 tau / 3
  std::optional<Parameter> rate_ramp;         ///< R [units/s]; AV = R^2 tau^2 / 2
  std::vector<SinusoidTerm> sinusoids;        ///< tones; AV = A^2 sin^4(pi f0 tau) / (m sin(pi f0 tau0))^2
  Parameter bias;                             ///< constant (turn-on) bias [units]; not a noise term

  [[nodiscard]] bool HasAnyNoiseTerm() const {
    return quantization || white || bias_instability || !gauss_markov.empty() || random_walk || rate_ramp ||
           !sinusoids.empty();
  }
};

/// A model the selection nearly chose: a clean runner-up close to the best
/// criterion, kept so that what is exported can be made to cover it too.
struct AlternativeModel {
  std::string spec;              ///< canonical spec text ("white+gm")
  double delta_criterion = 0.0;  ///< its selection criterion minus the best candidate's (>= 0)
  NoiseModel model;
};

/// A GM term with a correlation time below this many sample periods is a
/// front-end term: it colours the white noise over the first lags (anti-alias
/// filtering, decimation, internal averaging) and is white at every tau well
/// above it (docs/theory.md, "Front end").
inline constexpr double kFrontEndSamples = 5.0;

[[nodiscard]] inline bool IsFrontEnd(const GaussMarkovTerm& gm, double tau0_s) {
  return gm.correlation_time_s.value < kFrontEndSamples * tau0_s;
}

/// White-noise equivalent N_eq^2 [units^2/Hz] of a GM sampled at tau0: the
/// zero-frequency level of the AR(1) sequence of stationary variance sigma^2,
/// phi = exp(-tau0/T): tau0 sigma^2 (1 + phi) / (1 - phi) (-> 2 sigma^2 T for T >> tau0).
[[nodiscard]] inline double WhiteEquivalentSquared(const GaussMarkovTerm& gm, double tau0_s) {
  const double a = tau0_s / gm.correlation_time_s.value;
  const double s2 = gm.sigma.value * gm.sigma.value;
  // (1 + phi)/(1 - phi) = coth(a/2) = -(2 + expm1(-a)) / expm1(-a).
  return tau0_s * s2 * (-(2.0 + std::expm1(-a)) / std::expm1(-a));
}

/// The effective white level N_eff = sqrt(N^2 + sum of the front-end terms'
/// N_eq^2): the -1/2 line the ADEV follows at taus well above the front end,
/// and the angle (velocity) random walk every user-facing figure reports.
/// 0 when the model has neither.
[[nodiscard]] inline double EffectiveWhiteDensity(const NoiseModel& model, double tau0_s) {
  double n2 = model.white ? model.white->value * model.white->value : 0.0;
  for (const GaussMarkovTerm& gm : model.gauss_markov)
    if (IsFrontEnd(gm, tau0_s)) n2 += WhiteEquivalentSquared(gm, tau0_s);
  return std::sqrt(n2);
}

[[nodiscard]] inline bool HasFrontEnd(const NoiseModel& model, double tau0_s) {
  for (const GaussMarkovTerm& gm : model.gauss_markov)
    if (IsFrontEnd(gm, tau0_s)) return true;
  return false;
}

/// Non-zero white, front-end or quantization noise: what the bias filter's R is
/// made of. A term present with a zero value does not count: a filter with
/// R = 0 is singular (its innovation variance can reach 0).
[[nodiscard]] inline bool HasMeasurementNoise(const NoiseModel& model, double tau0_s) {
  return EffectiveWhiteDensity(model, tau0_s) > 0.0 || (model.quantization && model.quantization->value > 0.0);
}

}  // namespace sn
