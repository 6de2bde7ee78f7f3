// The one table of the noise-model terms. Each single-parameter term of IEEE
// Std 952-1997 (quantization Q, white N, bias instability B, random walk K,
// rate ramp R) is declared here once: its name in a model spec and as a block
// of params.yaml / results.json, the key of its value, its symbol, its units,
// and where it lives in NoiseModel and ModelSpec. The spec parser, the file
// codecs, the Python module and the report loop over this table. The repeatable
// terms (Gauss-Markov, sinusoid) have more than one parameter and are handled
// by name beside it; in every listing the Gauss-Markov terms come after the
// first kScalarTermsBeforeGaussMarkov entries (the order of docs/formats.md,
// Model spec). Values and units: docs/formats.md, params.yaml.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

#include "lib/model_spec.h"
#include "lib/noise_model.h"

namespace sn {

struct ScalarNoiseTerm {
  std::string_view name;       ///< spec term and file block: "white"
  std::string_view parameter;  ///< the value's key in the block: "density" (its error: "density_stderr")
  std::string_view symbol;     ///< IEEE-952 symbol: "N"
  std::string_view label;      ///< what it is, for people: "white noise"
  /// The value's units, the signal's units followed by this: "/sqrt(Hz)" (N in rad/s/sqrt(Hz)).
  std::string_view unit_suffix;
  bool may_be_negative;  ///< the rate ramp is a signed slope; every other value is a level >= 0
  std::optional<Parameter> NoiseModel::*in_model;
  bool ModelSpec::*in_spec;
};

inline constexpr std::array<ScalarNoiseTerm, 5> kScalarNoiseTerms{{
    {"quantization", "q", "Q", "quantization noise", "*s", false, &NoiseModel::quantization, &ModelSpec::quantization},
    {"white", "density", "N", "white noise", "/sqrt(Hz)", false, &NoiseModel::white, &ModelSpec::white},
    {"bias_instability", "b", "B", "bias instability", "", false, &NoiseModel::bias_instability,
     &ModelSpec::bias_instability},
    {"random_walk", "density", "K", "random walk", "/sqrt(s)", false, &NoiseModel::random_walk,
     &ModelSpec::random_walk},
    {"rate_ramp", "r", "R", "rate ramp", "/s", true, &NoiseModel::rate_ramp, &ModelSpec::rate_ramp},
}};

/// The Gauss-Markov terms follow this many entries of kScalarNoiseTerms.
inline constexpr std::size_t kScalarTermsBeforeGaussMarkov = 3;

/// The repeatable terms: their names in a spec, and their blocks in the files.
inline constexpr std::string_view kGaussMarkovTermName = "gm";
inline constexpr std::string_view kGaussMarkovBlockName = "gauss_markov";
inline constexpr std::string_view kSinusoidTermName = "sinusoid";
inline constexpr std::string_view kSinusoidBlockName = "sinusoid";

/// The entry named `name`, or null.
[[nodiscard]] inline const ScalarNoiseTerm* FindScalarNoiseTerm(std::string_view name) {
  for (const ScalarNoiseTerm& t : kScalarNoiseTerms)
    if (t.name == name) return &t;
  return nullptr;
}

}  // namespace sn
