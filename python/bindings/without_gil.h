// Long calls run with the GIL released, so other Python threads go on
// meanwhile; the callable must not touch Python objects. Ctrl-C stops them
// (lib/interrupt.h): at most every 50 ms the calling thread takes the GIL
// back for a moment so that Python runs its signal handlers; a handler that
// raises (KeyboardInterrupt, by default) stops the call, which unwinds, and
// that exception is raised in Python.
#pragma once

#include <pybind11/pybind11.h>

#include <utility>

#include "lib/interrupt.h"

namespace sn::python {

template <typename Work>
auto WithoutGil(Work&& work) {
  const InterruptScope scope([] {
    const pybind11::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  });
  try {
    const pybind11::gil_scoped_release release;
    return std::forward<Work>(work)();
  } catch (const Interruption&) {
    throw pybind11::error_already_set();  // the exception the handler raised
  }
}

}  // namespace sn::python
