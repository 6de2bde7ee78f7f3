#include "cli/params_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>

namespace sn::cli {
namespace {

Expected<double> Number(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsScalar()) return InputError(where + ": missing number");
  try {
    const double v = node.as<double>();
    if (!std::isfinite(v)) return InputError(where + ": not a finite number");
    return v;
  } catch (const YAML::Exception&) {
    return InputError(where + ": '" + node.Scalar() + "' is not a number");
  }
}

Expected<Parameter> Param(const YAML::Node& block, const char* key, const std::string& where) {
  if (!block.IsMap()) return InputError(where + ": expected a mapping with key '" + key + "'");
  auto value = Number(block[key], where + "." + key);
  if (!value) return std::unexpected(value.error());
  Parameter p;
  p.value = *value;
  const std::string stderr_key = std::string(key) + "_stderr";
  if (block[stderr_key]) {
    auto se = Number(block[stderr_key], where + "." + stderr_key);
    if (!se) return std::unexpected(se.error());
    p.stderr_ = *se;
  }
  return p;
}

}  // namespace

Expected<ModelFile> ParseModelYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return InputError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + e.msg);
  }
  if (!root.IsMap()) return InputError(source + ": expected a mapping with a 'channels' key");
  ModelFile file;
  try {
    if (root["recording"] && root["recording"]["sample_rate_hz"]) {
      auto rate = Number(root["recording"]["sample_rate_hz"], source + ": recording.sample_rate_hz");
      if (!rate) return std::unexpected(rate.error());
      file.sample_rate_hz = *rate;
    } else if (root["sample_rate_hz"]) {
      auto rate = Number(root["sample_rate_hz"], source + ": sample_rate_hz");
      if (!rate) return std::unexpected(rate.error());
      file.sample_rate_hz = *rate;
    }
    if (root["recording"] && root["recording"]["path"]) file.recording_path = root["recording"]["path"].as<std::string>();
    if (root["recording"] && root["recording"]["samples"]) file.samples = root["recording"]["samples"].as<long long>();
    const YAML::Node channels = root["channels"];
    if (!channels || !channels.IsMap() || channels.size() == 0)
      return InputError(source + ": no 'channels' mapping (expected channels: {gyro/x: {...}, ...})");
    for (const auto& entry : channels) {
      ChannelModel cm;
      cm.name = entry.first.as<std::string>();
      const std::string where = source + ": channels." + cm.name;
      if (cm.name.find('/') == std::string::npos || cm.name.front() == '/' || cm.name.back() == '/')
        return InputError(where + ": channel names are <signal>/<axis>, e.g. gyro/x");
      const YAML::Node c = entry.second;
      if (!c.IsMap()) return InputError(where + ": expected a mapping of terms");
      cm.units = c["units"] ? c["units"].as<std::string>() : "";
      NoiseModel& m = cm.model;
      for (const auto& term : c) {
        const std::string key = term.first.as<std::string>();
        const YAML::Node v = term.second;
        Expected<Parameter> p = Parameter{};
        if (key == "units" || key == "kalman" || key == "classical" || key == "fit" || key == "notes") continue;
        if (key == "white") {
          p = Param(v, "density", where + ".white");
          if (p) m.white = *p;
        } else if (key == "quantization") {
          p = Param(v, "q", where + ".quantization");
          if (p) m.quantization = *p;
        } else if (key == "bias_instability") {
          p = Param(v, "b", where + ".bias_instability");
          if (p) m.bias_instability = *p;
        } else if (key == "random_walk") {
          p = Param(v, "density", where + ".random_walk");
          if (p) m.random_walk = *p;
        } else if (key == "rate_ramp") {
          p = Param(v, "r", where + ".rate_ramp");
          if (p) m.rate_ramp = *p;
        } else if (key == "bias") {
          p = Param(v, "value", where + ".bias");
          if (p) m.bias = *p;
        } else if (key == "gauss_markov") {
          if (!v.IsSequence()) return InputError(where + ".gauss_markov: expected a list of {sigma, tau_c_s}");
          int index = 0;
          for (const auto& g : v) {
            const std::string gw = where + ".gauss_markov[" + std::to_string(index++) + "]";
            GaussMarkovTerm term_value;
            auto sigma = Param(g, "sigma", gw);
            if (!sigma) return std::unexpected(sigma.error());
            auto tau = Param(g, "tau_c_s", gw);
            if (!tau) return std::unexpected(tau.error());
            term_value.sigma = *sigma;
            term_value.correlation_time_s = *tau;
            if (g["identifiable"]) term_value.identifiable = g["identifiable"].as<bool>();
            m.gauss_markov.push_back(term_value);
          }
        } else if (key == "sinusoid") {
          if (!v.IsSequence()) return InputError(where + ".sinusoid: expected a list of {amplitude, frequency_hz}");
          int index = 0;
          for (const auto& g : v) {
            const std::string gw = where + ".sinusoid[" + std::to_string(index++) + "]";
            auto amplitude = Param(g, "amplitude", gw);
            if (!amplitude) return std::unexpected(amplitude.error());
            auto frequency = Param(g, "frequency_hz", gw);
            if (!frequency) return std::unexpected(frequency.error());
            if (!(frequency->value > 0.0) || !std::isfinite(frequency->value))
              return InputError(gw + ".frequency_hz: required finite and > 0");
            m.sinusoids.push_back(SinusoidTerm{*amplitude, frequency->value});
          }
        } else {
          return InputError(where + ": unknown term '" + key +
                            "'; known: units, bias, quantization, white, bias_instability, gauss_markov, "
                            "random_walk, rate_ramp, sinusoid, kalman");
        }
        if (!p) return std::unexpected(p.error());
      }
      file.channels.push_back(std::move(cm));
    }
  } catch (const YAML::Exception& e) {
    return InputError(source + ": " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  return file;
}

Expected<ModelFile> ReadModelFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InputError(path + ": cannot open the model file");
  std::stringstream text;
  text << in.rdbuf();
  return ParseModelYaml(text.str(), path);
}

}  // namespace sn::cli
