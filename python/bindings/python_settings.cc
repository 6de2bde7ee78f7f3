#include "python/bindings/python_settings.h"

#include <pybind11/stl.h>

#include "python/bindings/python_errors.h"

namespace sn::python {

namespace py = pybind11;

AnalysisSettings ToAnalysisSettings(const py::dict& d) {
  AnalysisSettings s;
  for (const auto& [key_handle, value] : d) {
    const auto key = py::str(key_handle).cast<std::string>();
    if (key == "taus")
      s.taus = py::str(value).cast<std::string>();
    else if (key == "stats")
      s.stats = value.cast<std::string>();
    else if (key == "confidence")
      s.confidence = value.cast<double>();
    else if (key == "psd_segment_s")
      s.psd_segment_s = value.cast<double>();
    else if (key == "psd_window")
      s.psd_window = value.cast<std::string>();
    else if (key == "psd_overlap")
      s.psd_overlap = value.cast<double>();
    else if (key == "detrend")
      s.detrend = value.cast<std::string>();
    else if (key == "lines")
      s.no_lines = !value.cast<bool>();
    else if (key == "phase")
      s.phase = value.cast<bool>();
    else if (key == "robust") {
      const auto mode = value.cast<std::string>();
      if (mode != "auto" && mode != "on" && mode != "off")
        Raise(Error{ErrorCode::kUsage, "robust: '" + mode + "' is not one of auto, on, off"});
      s.robust = mode == "on";
      s.no_robust = mode == "off";
    } else if (key == "skip_start_s")
      s.skip_start_s = value.cast<double>();
    else if (key == "exclude")
      s.exclude = value.cast<std::vector<std::string>>();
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
      s.model = value.cast<std::string>();
    else if (key == "max_gm")
      s.max_gm = value.cast<int>();
    else if (key == "bootstrap")
      s.bootstrap = value.cast<int>();
    else if (key == "seed")
      s.seed = value.cast<std::uint64_t>();
    else if (key == "refine")
      s.refine = value.cast<bool>();
    else if (key == "selection")
      s.selection = value.cast<std::string>();
    else if (key == "threads")
      s.bootstrap_threads = value.cast<int>();
    else
      Raise(Error{ErrorCode::kUsage, "unknown fit setting '" + key + "'"});
  }
  return s;
}

}  // namespace sn::python
