// The fitted parameter vector of a model spec, and the model's Allan variance
// and PSD as templates of it (shared by every cost functor of the fitters).
//
// All parameters are fitted as natural logarithms (positivity, and because the
// amplitudes span decades): log Q, log N, log B, (log sigma_i, log T_i) per GM,
// log K, log R, in this order (the ModelSpec order of docs/formats.md, Model spec).
#pragma once

#include <string>
#include <vector>

#include "lib/model_spec.h"
#include "lib/noise_model.h"
#include "lib/noise_theory.h"

namespace sn {

struct ParameterLayout {
  ModelSpec spec;
  int quantization = -1;  ///< index of log Q, or -1
  int white = -1;
  int bias_instability = -1;
  std::vector<int> gm_sigma;  ///< index of log sigma_i
  std::vector<int> gm_time;   ///< index of log T_i
  int random_walk = -1;
  int rate_ramp = -1;
  std::vector<int> sinusoid_amplitude;   ///< index of log A_i
  std::vector<double> sinusoid_freq_hz;  ///< f0_i, held (not fitted); set by WithFrequencies
  int size = 0;

  /// Indices for a spec, in the order documented above.
  [[nodiscard]] static ParameterLayout For(const ModelSpec& spec);
  /// For(ModelSpec::Of(model)) with the model's sinusoid frequencies held.
  [[nodiscard]] static ParameterLayout ForModel(const NoiseModel& model);
  /// Log-parameters of the layout's terms taken from a model (terms must be present, values > 0).
  [[nodiscard]] std::vector<double> FromModel(const NoiseModel& model) const;
  /// The model of the log-parameters (values only; standard errors NaN).
  [[nodiscard]] NoiseModel ToModel(const double* log_params) const;
  /// Human-readable name of a parameter: "white.density", "gauss_markov[1].tau_c_s", ...
  [[nodiscard]] std::string Name(int index) const;
  /// The index of the parameter Name() calls `name`, or -1.
  [[nodiscard]] int Index(const std::string& name) const;
  /// The model's Parameter at `index` (the model must have the layout's terms), or null.
  [[nodiscard]] Parameter* At(NoiseModel& model, int index) const;
  [[nodiscard]] const Parameter* At(const NoiseModel& model, int index) const;
};

/// AV [units^2] of the layout's model at averaging factor m (docs/theory.md,
/// "The fit": sampled forms; bias instability as its flat plateau).
template <typename T>
T LayoutAllanVariance(const ParameterLayout& layout, const T* log_p, long long m, double tau0_s) {
  using std::exp;
  const double tau = static_cast<double>(m) * tau0_s;
  T av = log_p[0] * 0.0;
  if (layout.quantization >= 0) av += theory::QuantizationAllanVariance(exp(log_p[layout.quantization]), tau);
  if (layout.white >= 0) av += theory::WhiteAllanVariance(exp(log_p[layout.white]), tau);
  if (layout.bias_instability >= 0)
    av += theory::BiasInstabilityPlateauAllanVariance(exp(log_p[layout.bias_instability]));
  for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i)
    av += theory::GaussMarkovAllanVariance(exp(log_p[layout.gm_sigma[i]]), exp(log_p[layout.gm_time[i]]), m, tau0_s);
  if (layout.random_walk >= 0) av += theory::RandomWalkAllanVariance(exp(log_p[layout.random_walk]), m, tau0_s);
  if (layout.rate_ramp >= 0) av += theory::RateRampAllanVariance(exp(log_p[layout.rate_ramp]), tau);
  for (std::size_t i = 0; i < layout.sinusoid_amplitude.size(); ++i)
    av +=
        theory::SinusoidAllanVariance(exp(log_p[layout.sinusoid_amplitude[i]]), layout.sinusoid_freq_hz[i], m, tau0_s);
  return av;
}

/// One-sided PSD [units^2/Hz] of the layout's model at 0 < f <= fs/2, sampled
/// forms (docs/theory.md, Conventions). The rate ramp has no stationary PSD and
/// contributes nothing (Welch removes the mean; the PSD fit leaves it out).
template <typename T>
T LayoutPsd(const ParameterLayout& layout, const T* log_p, double f_hz, double tau0_s) {
  using std::exp;
  T g = log_p[0] * 0.0;
  if (layout.quantization >= 0) g += theory::QuantizationSampledPsd(exp(log_p[layout.quantization]), f_hz, tau0_s);
  if (layout.white >= 0) g += theory::WhitePsd(exp(log_p[layout.white]));
  if (layout.bias_instability >= 0) g += theory::BiasInstabilityPsd(exp(log_p[layout.bias_instability]), f_hz);
  for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i)
    g += theory::GaussMarkovSampledPsd(exp(log_p[layout.gm_sigma[i]]), exp(log_p[layout.gm_time[i]]), f_hz, tau0_s);
  if (layout.random_walk >= 0) g += theory::RandomWalkSampledPsd(exp(log_p[layout.random_walk]), f_hz, tau0_s);
  return g;
}

}  // namespace sn
