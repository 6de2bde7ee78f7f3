// A model SPEC names the terms to fit, joined by '+' (docs/formats.md, Model spec):
// quantization, white, bias_instability, gm (repeatable), random_walk, rate_ramp,
// sinusoid (repeatable; added by the fit from the FFT lines, not selectable by hand).
#pragma once

#include <string>
#include <string_view>

#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

struct ModelSpec {
  bool quantization = false;
  bool white = false;
  bool bias_instability = false;
  int gauss_markov_count = 0;
  bool random_walk = false;
  bool rate_ramp = false;
  int sinusoid_count = 0;  ///< tones (frequencies held from the FFT lines)

  /// Number of free noise parameters (GM terms have two each).
  [[nodiscard]] int ParameterCount() const;
  /// Canonical text, terms in the order above: "white+gm+gm".
  [[nodiscard]] std::string ToString() const;
  /// The terms present in a model.
  [[nodiscard]] static ModelSpec Of(const NoiseModel& model);
  bool operator==(const ModelSpec&) const = default;
};

/// "quantization, white, bias_instability, gm, random_walk, rate_ramp": the terms a
/// user may name in a spec, in their order (lib/noise_terms.h).
std::string ModelSpecTermNames();

/// Who wrote the spec text: a user (--model) names no tone; a fitted spec read
/// back from a file (ModelSpec::ToString of a fit) carries the fit's "sinusoid" terms.
enum class SpecSource { kUser, kFitted };

/// Parses "white+gm+random_walk"; a usage error names the unknown term.
Expected<ModelSpec> ParseModelSpec(std::string_view text, SpecSource source = SpecSource::kUser);

}  // namespace sn
