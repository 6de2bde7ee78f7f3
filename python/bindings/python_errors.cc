#include "python/bindings/python_errors.h"

#include "lib/message_text.h"

namespace sn::python {
namespace {

namespace py = pybind11;

struct ExceptionClasses {
  py::handle usage, input, recording, numerical, verdict, spec;
};

ExceptionClasses& Classes() {
  static ExceptionClasses classes;
  return classes;
}

}  // namespace

void LoadExceptionClasses() {
  py::module_ errors = py::module_::import("sensornoise._errors");
  // Held for the life of the interpreter: the module is never unloaded.
  ExceptionClasses& c = Classes();
  c.usage = py::object(errors.attr("UsageError")).release();
  c.input = py::object(errors.attr("InputError")).release();
  c.recording = py::object(errors.attr("RecordingError")).release();
  c.numerical = py::object(errors.attr("NumericalError")).release();
  c.verdict = py::object(errors.attr("VerdictFailure")).release();
  c.spec = py::object(errors.attr("SpecFailure")).release();
}

void Raise(const Error& error, InputKind kind) {
  const ExceptionClasses& c = Classes();
  py::handle type = c.input;
  switch (error.code) {
    case ErrorCode::kUsage:
      type = c.usage;
      break;
    case ErrorCode::kInput:
      type = kind == InputKind::kFile ? c.recording : c.input;
      break;
    case ErrorCode::kNumerical:
      type = c.numerical;
      break;
    case ErrorCode::kVerdictFail:
      type = c.verdict;
      break;
    case ErrorCode::kSpecFail:
      type = c.spec;
      break;
  }
  PyErr_SetString(type.ptr(), OneLine(error.message).c_str());
  throw py::error_already_set();
}

}  // namespace sn::python
