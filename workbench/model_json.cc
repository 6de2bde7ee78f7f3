#include "workbench/model_json.h"

#include <cmath>

namespace sn {
namespace {
// Never a NaN in a file: a missing standard error is simply absent.
void Put(nlohmann::json& block, const char* key, const Parameter& p) {
  block[key] = p.value;
  if (p.has_stderr()) block[std::string(key) + "_stderr"] = p.stderr_;
}
}  // namespace

nlohmann::json NoiseModelToJson(const NoiseModel& model) {
  nlohmann::json out = nlohmann::json::object();
  Put(out["bias"], "value", model.bias);
  if (model.quantization) Put(out["quantization"], "q", *model.quantization);
  if (model.white) Put(out["white"], "density", *model.white);
  if (model.bias_instability) Put(out["bias_instability"], "b", *model.bias_instability);
  if (!model.gauss_markov.empty()) {
    out["gauss_markov"] = nlohmann::json::array();
    for (const GaussMarkovTerm& gm : model.gauss_markov) {
      nlohmann::json g;
      Put(g, "sigma", gm.sigma);
      Put(g, "tau_c_s", gm.correlation_time_s);
      g["identifiable"] = gm.identifiable;
      out["gauss_markov"].push_back(g);
    }
  }
  if (model.random_walk) Put(out["random_walk"], "density", *model.random_walk);
  if (model.rate_ramp) Put(out["rate_ramp"], "r", *model.rate_ramp);
  if (!model.sinusoids.empty()) {
    out["sinusoid"] = nlohmann::json::array();
    for (const SinusoidTerm& s : model.sinusoids) {
      nlohmann::json t;
      Put(t, "amplitude", s.amplitude);
      t["frequency_hz"] = s.frequency_hz;
      out["sinusoid"].push_back(t);
    }
  }
  return out;
}

nlohmann::json ModelFileToJson(const ModelFile& file) {
  nlohmann::json out;
  if (file.sample_rate_hz) out["sample_rate_hz"] = *file.sample_rate_hz;
  out["channels"] = nlohmann::json::object();
  for (const ChannelModel& c : file.channels) {
    nlohmann::json ch = NoiseModelToJson(c.model);
    ch["units"] = c.units;
    out["channels"][c.name] = ch;
  }
  return out;
}

}  // namespace sn
