// Long calls run with the GIL released, so other Python threads go on
// meanwhile; the callable must not touch Python objects. Ctrl-C stops them
// (lib/interrupt.h): at most every 50 ms the calling thread takes the GIL
// back for a moment so that Python runs its signal handlers; a handler that
// raises (KeyboardInterrupt, by default) stops the call, which unwinds, and
// that exception is raised in Python. An allocation that fails is a
// MemoryError with a message that says what to do.
#pragma once

#include <pybind11/pybind11.h>

#include <new>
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
  } catch (const std::bad_alloc&) {
    // One line that says what to do, not pybind11's bare "std::bad_alloc".
    PyErr_SetString(PyExc_MemoryError,
                    "out of memory: the call needs more memory than this process may use (give fewer samples, "
                    "taus or threads)");
    throw pybind11::error_already_set();
  }
}

}  // namespace sn::python
