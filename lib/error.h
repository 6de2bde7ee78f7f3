// Errors are values: every library function that can fail returns Expected<T>.
// The CLI maps ErrorCode to the contract's exit codes (docs/commands.md, Exit codes);
// libraries never print or exit.
#pragma once

#include <expected>
#include <string>
#include <utility>

namespace sn {

/// The contract's exit codes (docs/commands.md, Exit codes), one per failure class.
enum class ErrorCode : int {
  kUsage = 2,        ///< bad flag, missing argument, bad number
  kInput = 3,        ///< unreadable file, missing dataset, NaN/Inf, gaps, too short
  kNumerical = 4,    ///< a fit that did not converge
  kVerdictFail = 5,  ///< validate --strict whose verdict is fail
  kSpecFail = 6      ///< --spec: a figure of a channel (a unit) fails its datasheet limit
};

struct Error {
  ErrorCode code = ErrorCode::kInput;
  std::string message;  ///< one line; names the file, the dataset and what is wrong

  /// Prefix context, so messages grow as they travel up: "gyro: " + "rank 3 ...".
  [[nodiscard]] Error WithContext(const std::string& context) const { return Error{code, context + ": " + message}; }
};

template <typename T>
using Expected = std::expected<T, Error>;

/// Success value for functions that return nothing.
using Status = Expected<void>;

inline std::unexpected<Error> InputError(std::string message) {
  return std::unexpected(Error{ErrorCode::kInput, std::move(message)});
}
inline std::unexpected<Error> UsageError(std::string message) {
  return std::unexpected(Error{ErrorCode::kUsage, std::move(message)});
}
inline std::unexpected<Error> NumericalError(std::string message) {
  return std::unexpected(Error{ErrorCode::kNumerical, std::move(message)});
}

}  // namespace sn
