// sensornoise.export: a model as a navigation filter's or simulator's noise
// parameters (exports/filter_export.h), the text `sensornoise export` writes.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "exports/filter_export.h"
#include "python/bindings/model_bindings.h"
#include "python/bindings/python_errors.h"
#include "workbench/tool_version.h"

namespace sn::python {
namespace {

namespace py = pybind11;

py::tuple Export(const std::string& model_yaml, const std::string& source, const std::string& format_name,
                 std::optional<double> rate, std::optional<double> filter_rate, const std::string& axis_policy,
                 const std::string& rostopic, const std::string& rotors_fork, const std::string& link_name,
                 const std::optional<std::string>& robot_namespace, const std::string& inflate,
                 const std::string& horizon) {
  const ExportFormat format = Unwrap(ParseExportFormat(format_name));
  auto policy = ParseAxisPolicy(axis_policy);
  if (!policy) Raise(Error{ErrorCode::kUsage, "axis_policy: " + policy.error().message});
  const RotorsFork fork = Unwrap(ParseRotorsFork(rotors_fork));
  const ModelFile file = ParseModelText(model_yaml, source);
  ExportOptions options;
  options.sample_rate_hz = rate.value_or(file.sample_rate_hz.value_or(0.0));
  if (!(options.sample_rate_hz > 0.0))
    Raise(Error{ErrorCode::kInput, source + ": no recording.sample_rate_hz; give rate="});
  options.filter_rate_hz = filter_rate;
  options.axis_policy = *policy;
  options.rostopic = rostopic;
  options.rotors_fork = fork;
  options.link_name = link_name;
  options.robot_namespace = robot_namespace;
  options.source = source;
  options.tool_version = ToolVersion();
  Check(ParseInflation(inflate, options));
  Check(ParseHorizon(horizon, options.inflation));
  Check(options.Validate());
  const std::vector<ExportChannel> channels = ExportChannelsOf(file, options.model_check_failures);
  auto doc = RenderFilterExport(format, channels, options);
  if (!doc) Raise(doc.error().WithContext(source));
  return py::make_tuple(doc->text, doc->warnings);
}

}  // namespace

void RegisterExport(py::module_& m) {
  m.def("_export", &Export, py::arg("model"), py::arg("source"), py::arg("format"), py::arg("rate"),
        py::arg("filter_rate"), py::arg("axis_policy"), py::arg("rostopic"), py::arg("rotors_fork"),
        py::arg("link_name"), py::arg("robot_namespace"), py::arg("inflate"), py::arg("horizon"));
  m.def("_export_formats", [] {
    std::vector<std::string> names;
    for (ExportFormat f : kExportFormats) names.emplace_back(ExportFormatName(f));
    return names;
  });
}

}  // namespace sn::python
