#include "python/bindings/python_settings.h"

#include <pybind11/stl.h>

#include "python/bindings/python_errors.h"

namespace sn::python {

namespace py = pybind11;

namespace {

// A setting's value as T, or a UsageError naming the setting: never pybind11's
// "Unable to cast Python instance" text.
template <typename T>
T As(const py::handle& value, const std::string& key, const char* expected) {
  try {
    return value.cast<T>();
  } catch (const py::cast_error&) {
    Raise(Error{ErrorCode::kUsage,
                key + ": expected " + expected + ", got " + py::repr(value).cast<std::string>().substr(0, 60)});
  }
}

}  // namespace

AnalysisSettings ToAnalysisSettings(const py::dict& d) {
  AnalysisSettings s;
  for (const auto& [key_handle, value] : d) {
    const auto key = py::str(key_handle).cast<std::string>();
    if (key == "taus")
      s.taus = py::str(value).cast<std::string>();
    else if (key == "stats")
      s.stats = As<std::string>(value, key, "text");
    else if (key == "confidence")
      s.confidence = As<double>(value, key, "a number");
    else if (key == "psd_segment_s")
      s.psd_segment_s = As<double>(value, key, "a number");
    else if (key == "psd_window")
      s.psd_window = As<std::string>(value, key, "text");
    else if (key == "psd_overlap")
      s.psd_overlap = As<double>(value, key, "a number");
    else if (key == "detrend")
      s.detrend = As<std::string>(value, key, "text");
    else if (key == "lines")
      s.no_lines = !As<bool>(value, key, "True or False");
    else if (key == "phase")
      s.phase = As<bool>(value, key, "True or False");
    else if (key == "robust") {
      const auto mode = As<std::string>(value, key, "text");
      if (mode != "auto" && mode != "on" && mode != "off")
        Raise(Error{ErrorCode::kUsage, "robust: '" + mode + "' is not one of auto, on, off"});
      s.robust = mode == "on";
      s.no_robust = mode == "off";
    } else if (key == "skip_start_s")
      s.skip_start_s = As<double>(value, key, "a number");
    else if (key == "exclude")
      s.exclude = As<std::vector<std::string>>(value, key, "a list of text");
    else
      Raise(Error{ErrorCode::kUsage, "unknown analysis setting '" + key + "'"});
  }
  return s;
}

FitSettings ToFitSettings(const py::dict& d) {
  FitSettings s;
  for (const auto& [key_handle, value] : d) {
    const auto key = py::str(key_handle).cast<std::string>();
    if (key == "model")
      s.model = As<std::string>(value, key, "text");
    else if (key == "max_gm")
      s.max_gm = As<int>(value, key, "an integer");
    else if (key == "bootstrap")
      s.bootstrap = As<int>(value, key, "an integer");
    else if (key == "seed")
      s.seed = As<std::uint64_t>(value, key, "an integer >= 0");
    else if (key == "refine")
      s.refine = As<bool>(value, key, "True or False");
    else if (key == "selection")
      s.selection = As<std::string>(value, key, "text");
    else if (key == "threads")
      s.bootstrap_threads = As<int>(value, key, "an integer");
    else
      Raise(Error{ErrorCode::kUsage, "unknown fit setting '" + key + "'"});
  }
  return s;
}

}  // namespace sn::python
