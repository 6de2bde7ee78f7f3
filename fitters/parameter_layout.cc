#include "fitters/parameter_layout.h"

#include <cmath>

namespace sn {

ParameterLayout ParameterLayout::For(const ModelSpec& spec) {
  ParameterLayout layout;
  layout.spec = spec;
  int next = 0;
  if (spec.quantization) layout.quantization = next++;
  if (spec.white) layout.white = next++;
  if (spec.bias_instability) layout.bias_instability = next++;
  for (int i = 0; i < spec.gauss_markov_count; ++i) {
    layout.gm_sigma.push_back(next++);
    layout.gm_time.push_back(next++);
  }
  if (spec.random_walk) layout.random_walk = next++;
  if (spec.rate_ramp) layout.rate_ramp = next++;
  for (int i = 0; i < spec.sinusoid_count; ++i) layout.sinusoid_amplitude.push_back(next++);
  layout.sinusoid_freq_hz.assign(static_cast<std::size_t>(spec.sinusoid_count), 0.0);
  layout.size = next;
  return layout;
}

ParameterLayout ParameterLayout::ForModel(const NoiseModel& model) {
  ParameterLayout layout = For(ModelSpec::Of(model));
  for (std::size_t i = 0; i < model.sinusoids.size(); ++i) layout.sinusoid_freq_hz[i] = model.sinusoids[i].frequency_hz;
  return layout;
}

std::vector<double> ParameterLayout::FromModel(const NoiseModel& model) const {
  std::vector<double> p(static_cast<std::size_t>(size), 0.0);
  if (quantization >= 0) p[quantization] = std::log(model.quantization->value);
  if (white >= 0) p[white] = std::log(model.white->value);
  if (bias_instability >= 0) p[bias_instability] = std::log(model.bias_instability->value);
  for (std::size_t i = 0; i < gm_sigma.size(); ++i) {
    p[gm_sigma[i]] = std::log(model.gauss_markov[i].sigma.value);
    p[gm_time[i]] = std::log(model.gauss_markov[i].correlation_time_s.value);
  }
  if (random_walk >= 0) p[random_walk] = std::log(model.random_walk->value);
  if (rate_ramp >= 0) p[rate_ramp] = std::log(model.rate_ramp->value);
  for (std::size_t i = 0; i < sinusoid_amplitude.size(); ++i)
    p[sinusoid_amplitude[i]] = std::log(model.sinusoids[i].amplitude.value);
  return p;
}

NoiseModel ParameterLayout::ToModel(const double* log_params) const {
  NoiseModel model;
  auto value = [&](int index) { return Parameter{std::exp(log_params[index])}; };
  if (quantization >= 0) model.quantization = value(quantization);
  if (white >= 0) model.white = value(white);
  if (bias_instability >= 0) model.bias_instability = value(bias_instability);
  for (std::size_t i = 0; i < gm_sigma.size(); ++i)
    model.gauss_markov.push_back(GaussMarkovTerm{value(gm_sigma[i]), value(gm_time[i]), true});
  if (random_walk >= 0) model.random_walk = value(random_walk);
  if (rate_ramp >= 0) model.rate_ramp = value(rate_ramp);
  for (std::size_t i = 0; i < sinusoid_amplitude.size(); ++i)
    model.sinusoids.push_back(SinusoidTerm{value(sinusoid_amplitude[i]), sinusoid_freq_hz[i]});
  return model;
}

int ParameterLayout::Index(const std::string& name) const {
  for (int i = 0; i < size; ++i)
    if (Name(i) == name) return i;
  return -1;
}

const Parameter* ParameterLayout::At(const NoiseModel& model, int index) const {
  auto scalar = [&](const std::optional<Parameter>& p) { return p ? &*p : nullptr; };
  if (index == quantization) return scalar(model.quantization);
  if (index == white) return scalar(model.white);
  if (index == bias_instability) return scalar(model.bias_instability);
  if (index == random_walk) return scalar(model.random_walk);
  if (index == rate_ramp) return scalar(model.rate_ramp);
  for (std::size_t g = 0; g < gm_sigma.size() && g < model.gauss_markov.size(); ++g) {
    if (index == gm_sigma[g]) return &model.gauss_markov[g].sigma;
    if (index == gm_time[g]) return &model.gauss_markov[g].correlation_time_s;
  }
  for (std::size_t t = 0; t < sinusoid_amplitude.size() && t < model.sinusoids.size(); ++t)
    if (index == sinusoid_amplitude[t]) return &model.sinusoids[t].amplitude;
  return nullptr;
}

Parameter* ParameterLayout::At(NoiseModel& model, int index) const {
  return const_cast<Parameter*>(At(static_cast<const NoiseModel&>(model), index));
}

std::string ParameterLayout::Name(int index) const {
  if (index == quantization) return "quantization.q";
  if (index == white) return "white.density";
  if (index == bias_instability) return "bias_instability.b";
  if (index == random_walk) return "random_walk.density";
  if (index == rate_ramp) return "rate_ramp.r";
  for (std::size_t i = 0; i < sinusoid_amplitude.size(); ++i)
    if (index == sinusoid_amplitude[i]) return "sinusoid[" + std::to_string(i) + "].amplitude";
  for (std::size_t i = 0; i < gm_sigma.size(); ++i) {
    if (index == gm_sigma[i]) return "gauss_markov[" + std::to_string(i) + "].sigma";
    if (index == gm_time[i]) return "gauss_markov[" + std::to_string(i) + "].tau_c_s";
  }
  return "parameter[" + std::to_string(index) + "]";
}

}  // namespace sn
