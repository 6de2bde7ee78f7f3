#include "workbench/result/model_json.h"

#include <cmath>
#include <string>

#include "lib/noise_terms.h"

namespace sn {
namespace {
// Never a NaN in a file: a missing standard error is simply absent.
void Put(nlohmann::json& block, std::string_view key, const Parameter& p) {
  block[std::string(key)] = p.value;
  if (p.has_stderr()) block[std::string(key) + "_stderr"] = p.stderr_;
  if (p.has_crb()) block[std::string(key) + "_crb"] = p.crb;
}
}  // namespace

nlohmann::json NoiseModelToJson(const NoiseModel& model) {
  nlohmann::json out = nlohmann::json::object();
  Put(out["bias"], "value", model.bias);
  // A JSON object's keys are written sorted: the table's order does not show here.
  for (const ScalarNoiseTerm& t : kScalarNoiseTerms)
    if (const std::optional<Parameter>& p = model.*t.in_model) Put(out[std::string(t.name)], t.parameter, *p);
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
  if (!model.sinusoids.empty()) {
    out[std::string(kSinusoidBlockName)] = nlohmann::json::array();
    for (const SinusoidTerm& s : model.sinusoids) {
      nlohmann::json t;
      Put(t, "amplitude", s.amplitude);
      t["frequency_hz"] = s.frequency_hz;
      out[std::string(kSinusoidBlockName)].push_back(t);
    }
  }
  return out;
}

}  // namespace sn
