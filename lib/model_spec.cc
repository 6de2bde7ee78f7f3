#include "lib/model_spec.h"
#include "lib/message_text.h"

namespace sn {

int ModelSpec::ParameterCount() const {
  return int{quantization} + int{white} + int{bias_instability} + 2 * gauss_markov_count + int{random_walk} +
         int{rate_ramp} + sinusoid_count;
}

std::string ModelSpec::ToString() const {
  std::string out;
  auto add = [&out](const char* term) {
    if (!out.empty()) out += '+';
    out += term;
  };
  if (quantization) add("quantization");
  if (white) add("white");
  if (bias_instability) add("bias_instability");
  for (int i = 0; i < gauss_markov_count; ++i) add("gm");
  if (random_walk) add("random_walk");
  if (rate_ramp) add("rate_ramp");
  for (int i = 0; i < sinusoid_count; ++i) add("sinusoid");
  return out;
}

ModelSpec ModelSpec::Of(const NoiseModel& model) {
  ModelSpec spec;
  spec.quantization = model.quantization.has_value();
  spec.white = model.white.has_value();
  spec.bias_instability = model.bias_instability.has_value();
  spec.gauss_markov_count = static_cast<int>(model.gauss_markov.size());
  spec.random_walk = model.random_walk.has_value();
  spec.rate_ramp = model.rate_ramp.has_value();
  spec.sinusoid_count = static_cast<int>(model.sinusoids.size());
  return spec;
}

Expected<ModelSpec> ParseModelSpec(std::string_view text) {
  ModelSpec spec;
  if (text.empty()) return UsageError("model spec is empty; expected terms joined by '+'");
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find('+', start), text.size());
    const std::string_view term = text.substr(start, end - start);
    auto once = [&](bool& flag) -> Status {
      if (flag) return UsageError("model spec " + Quote(text) + " names " + Quote(term) + " twice");
      flag = true;
      return {};
    };
    Status status;
    if (term == "quantization")
      status = once(spec.quantization);
    else if (term == "white")
      status = once(spec.white);
    else if (term == "bias_instability")
      status = once(spec.bias_instability);
    else if (term == "gm" || term == "gauss_markov")
      ++spec.gauss_markov_count;
    else if (term == "random_walk")
      status = once(spec.random_walk);
    else if (term == "rate_ramp")
      status = once(spec.rate_ramp);
    else
      return UsageError("model spec " + Quote(text) + ": unknown term " + Quote(term) +
                        "; known: quantization, white, bias_instability, gm, random_walk, rate_ramp");
    if (!status) return std::unexpected(status.error());
    start = end + 1;
  }
  if (spec.ParameterCount() == 0) return UsageError("model spec " + Quote(text) + " names no term");
  return spec;
}

}  // namespace sn
