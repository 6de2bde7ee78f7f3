// Long calls run with the GIL released, so other Python threads go on
// meanwhile; the callable must not touch Python objects.
#pragma once

#include <pybind11/pybind11.h>

#include <utility>

namespace sn::python {

template <typename Work>
auto WithoutGil(Work&& work) {
  pybind11::gil_scoped_release release;
  return std::forward<Work>(work)();
}

}  // namespace sn::python
