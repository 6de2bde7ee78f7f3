// Errors of the libraries as Python exceptions (docs/python.md, Errors): the
// classes live in sensornoise/_errors.py; the message is the one line the
// command line prints.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

#include "lib/error.h"

namespace sn::python {

/// Where the failing input came from: a file (an input error is then an
/// OSError as well) or values the caller passed.
enum class InputKind { kValues, kFile };

/// Looks the exception classes up once, when the module is imported.
void LoadExceptionClasses();

/// Raises the Python exception for `error`: UsageError (ValueError) for kUsage,
/// InputError (ValueError) or RecordingError (InputError and OSError) for
/// kInput, NumericalError (RuntimeError) for kNumerical, VerdictFailure for
/// kVerdictFail, SpecFailure for kSpecFail.
[[noreturn]] void Raise(const Error& error, InputKind kind = InputKind::kValues);

template <typename T>
T Unwrap(Expected<T> result, InputKind kind = InputKind::kValues) {
  if (!result) Raise(result.error(), kind);
  return std::move(*result);
}

inline void Check(const Status& status, InputKind kind = InputKind::kValues) {
  if (!status) Raise(status.error(), kind);
}

}  // namespace sn::python
