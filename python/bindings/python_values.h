// Values between the libraries and Python: numpy arrays in (float64, C order:
// no copy when the caller's array already is one) and out, and JSON documents
// as Python dicts and lists.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "lib/allan_curve.h"
#include "lib/psd_estimate.h"

namespace sn::python {

namespace py = pybind11;

/// What every function taking samples accepts: numpy converts other dtypes and
/// strided views to a C-ordered float64 copy; a C-ordered float64 array is used
/// in place.
using SampleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The samples of a 1-D array; a UsageError naming `what` for any other shape,
/// an InputError for fewer than `min_size` values or a NaN or Inf sample
/// (with the count and the first index).
std::span<const double> Samples1D(const SampleArray& array, const char* what, std::size_t min_size = 1);

/// The `threads=` of a call: 0 means all cores (as the command line's --jobs).
int Threads(int threads);

py::array_t<double> ToArray(const std::vector<double>& values);
py::array_t<long long> ToArray(const std::vector<long long>& values);
py::array_t<int> ToArray(const std::vector<int>& values);

/// nlohmann::json as Python: objects -> dict, arrays -> list, null -> None.
py::object ToPython(const nlohmann::json& value);
/// A JSON-like Python value (dict, list, str, bool, int, float, None) as nlohmann::json.
nlohmann::json FromPython(const py::handle& value);

/// An Allan-family curve as a dict of arrays (taus, dev, low, high, edf, alpha,
/// m, n) and scalars (statistic, confidence, samples, tau0).
py::dict CurveToDict(const AllanCurve& curve);
/// The inverse, for a curve a user passes back in (fit of a curve); a
/// ValueError for missing keys or arrays of different lengths.
AllanCurve CurveFromDict(const py::dict& curve);

py::dict PsdToDict(const PsdEstimate& psd);
PsdEstimate PsdFromDict(const py::dict& psd);

}  // namespace sn::python
