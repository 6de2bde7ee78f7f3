// One datasheet limit checked against a channel's figure (workbench/spec_screening.h
// makes the checks; results.json stores them, docs/results.md, "Spec").
#pragma once

#include <optional>
#include <string>

namespace sn {

enum class SpecVerdict { kPass, kFail, kInconclusive };
const char* SpecVerdictName(SpecVerdict v);

struct SpecCheck {
  std::string channel;
  std::string key;
  std::string unit;  ///< the limit's unit; value/low/high are in it
  double limit = 0.0;
  std::optional<double> value;   ///< the estimate (absent for a bound)
  double low = 0.0, high = 0.0;  ///< the interval [unit]
  std::string basis;             ///< "fit", "Allan read-off", "Allan upper bound"
  SpecVerdict verdict = SpecVerdict::kInconclusive;
};

}  // namespace sn
