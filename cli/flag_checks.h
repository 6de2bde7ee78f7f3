// Checks of numeric flags. CLI11's PositiveNumber and NonNegativeNumber let
// nan through (every comparison with nan is false) and accept inf, and their
// message prints the bound with std::to_string (309 digits for DBL_MAX); these
// refuse both and print the bound as written. A failed check is a CLI11
// validation error: exit 2.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <string>

#include "lib/message_text.h"

namespace sn::cli {

enum class FlagBound { kPositive, kNonNegative, kAny };

/// A finite double within the bound.
inline CLI::Validator FiniteNumber(FlagBound bound) {
  const char* name = bound == FlagBound::kPositive      ? "POSITIVE"
                     : bound == FlagBound::kNonNegative ? "NONNEGATIVE"
                                                        : "NUMBER";
  return CLI::Validator(
      [bound](std::string& input) -> std::string {
        double v = 0.0;
        if (!CLI::detail::lexical_cast(input, v)) return Quote(input) + " is not a number";
        if (!std::isfinite(v)) return Quote(input) + " is not a finite number";
        if (bound == FlagBound::kPositive && !(v > 0.0)) return Quote(input) + " must be > 0";
        if (bound == FlagBound::kNonNegative && !(v >= 0.0)) return Quote(input) + " must be >= 0";
        return {};
      },
      name);
}

/// An integer >= 0 (for counts: --jobs, --bootstrap).
inline CLI::Validator NonNegativeInteger() {
  return CLI::Validator(
      [](std::string& input) -> std::string {
        long long v = 0;
        if (!CLI::detail::lexical_cast(input, v)) return Quote(input) + " is not an integer";
        if (v < 0) return Quote(input) + " must be >= 0";
        return {};
      },
      "NONNEGATIVE");
}

}  // namespace sn::cli
