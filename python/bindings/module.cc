// The compiled half of the Python package `sensornoise` (python/sensornoise):
// thin functions over the workbench's libraries. The public API, its defaults
// and docstrings are in sensornoise/__init__.py; docs/python.md describes it.
#include <glog/logging.h>
#include <pybind11/pybind11.h>

#include <string>

#include "lib/sample_rate.h"
#include "python/bindings/python_errors.h"
#include "workbench/tool_version.h"

namespace sn::python {
void RegisterAnalysis(pybind11::module_& m);
void RegisterRecordings(pybind11::module_& m);
void RegisterModels(pybind11::module_& m);
void RegisterFit(pybind11::module_& m);
void RegisterValidation(pybind11::module_& m);
void RegisterExport(pybind11::module_& m);
void RegisterSimulation(pybind11::module_& m);
void RegisterRun(pybind11::module_& m);
}  // namespace sn::python

PYBIND11_MODULE(_sensornoise, m) {
  m.doc() = "sensornoise's compiled core; use the package sensornoise.";
  // glog (through Ceres) would print warnings of numerical trouble (a line
  // search on a flat likelihood) that the returned values already report, as the
  // command line silences them (cli/process_setup.cc); only fatal ones may print.
  if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("sensornoise");
  FLAGS_minloglevel = google::GLOG_FATAL;
  sn::python::LoadExceptionClasses();
  sn::python::RegisterAnalysis(m);
  sn::python::RegisterRecordings(m);
  sn::python::RegisterModels(m);
  sn::python::RegisterFit(m);
  sn::python::RegisterValidation(m);
  sn::python::RegisterExport(m);
  sn::python::RegisterSimulation(m);
  sn::python::RegisterRun(m);
  // The rate range every recording is read under (lib/sample_rate.h): the
  // package checks each rate argument with it before any work.
  m.def("_check_rate",
        [](double rate, const std::string& what) { sn::python::Check(sn::CheckSampleRate(rate, what)); });
  m.attr("version") = sn::ToolVersion();
}
