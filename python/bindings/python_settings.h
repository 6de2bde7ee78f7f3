// The keyword arguments of the Python functions as the workbench's settings
// (workbench/analysis_settings.h): the same checks and messages as the
// command line's flags.
#pragma once

#include <pybind11/pybind11.h>

#include "workbench/analysis_settings.h"

namespace sn::python {

/// Keys: taus, stats, confidence, psd_segment_s, psd_window, psd_overlap,
/// detrend, lines, phase, robust ("auto" | "on" | "off"), skip_start_s,
/// exclude (list of "T0:T1"). A UsageError for any other key.
AnalysisSettings ToAnalysisSettings(const pybind11::dict& settings);

/// Keys: model, max_gm, bootstrap, seed, refine, threads.
FitSettings ToFitSettings(const pybind11::dict& settings);

}  // namespace sn::python
