#include "lib/model_spec.h"

#include "lib/message_text.h"
#include "lib/noise_terms.h"

namespace sn {

int ModelSpec::ParameterCount() const {
  int count = 2 * gauss_markov_count + sinusoid_count;
  for (const ScalarNoiseTerm& t : kScalarNoiseTerms) count += int{this->*t.in_spec};
  return count;
}

std::string ModelSpec::ToString() const {
  std::string out;
  auto add = [&out](std::string_view term) {
    if (!out.empty()) out += '+';
    out += term;
  };
  for (std::size_t k = 0; k < kScalarNoiseTerms.size(); ++k) {
    if (k == kScalarTermsBeforeGaussMarkov)
      for (int i = 0; i < gauss_markov_count; ++i) add(kGaussMarkovTermName);
    if (this->*kScalarNoiseTerms[k].in_spec) add(kScalarNoiseTerms[k].name);
  }
  for (int i = 0; i < sinusoid_count; ++i) add(kSinusoidTermName);
  return out;
}

ModelSpec ModelSpec::Of(const NoiseModel& model) {
  ModelSpec spec;
  for (const ScalarNoiseTerm& t : kScalarNoiseTerms) spec.*t.in_spec = (model.*t.in_model).has_value();
  spec.gauss_markov_count = static_cast<int>(model.gauss_markov.size());
  spec.sinusoid_count = static_cast<int>(model.sinusoids.size());
  return spec;
}

std::string ModelSpecTermNames() {
  std::string out;
  for (std::size_t k = 0; k < kScalarNoiseTerms.size(); ++k) {
    if (k == kScalarTermsBeforeGaussMarkov) out += std::string(kGaussMarkovTermName) + ", ";
    out += std::string(kScalarNoiseTerms[k].name) + (k + 1 < kScalarNoiseTerms.size() ? ", " : "");
  }
  return out;
}

Expected<ModelSpec> ParseModelSpec(std::string_view text, SpecSource source) {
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
    if (const ScalarNoiseTerm* scalar = FindScalarNoiseTerm(term)) {
      status = once(spec.*scalar->in_spec);
    } else if (term == kGaussMarkovTermName || term == "gauss_markov") {
      ++spec.gauss_markov_count;
    } else if (term == kSinusoidTermName && source == SpecSource::kFitted) {
      ++spec.sinusoid_count;
    } else {
      return UsageError("model spec " + Quote(text) + ": unknown term " + Quote(term) +
                        "; known: " + ModelSpecTermNames());
    }
    if (!status) return std::unexpected(status.error());
    start = end + 1;
  }
  if (spec.ParameterCount() == 0) return UsageError("model spec " + Quote(text) + " names no term");
  return spec;
}

}  // namespace sn
