// Noise models between Python and the libraries. A model travels as its
// params.yaml text (docs/formats.md, params.yaml): the text the command line
// reads and writes, so a model gives the same numbers from either.
#include "python/bindings/model_bindings.h"

#include <pybind11/stl.h>

#include "lib/noise_model.h"
#include "lib/workbench/model_json.h"
#include "lib/workbench/params_writer.h"
#include "lib/workbench/presets.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_values.h"

namespace sn::python {

std::string ModelFileToYaml(const ModelFile& file) {
  ParamsDocument doc;
  doc.recording_path = file.recording_path;
  doc.sample_rate_hz = file.sample_rate_hz.value_or(0.0);
  doc.samples = file.samples;
  for (const ChannelModel& c : file.channels) doc.channels.push_back({c, nlohmann::json::object()});
  return Unwrap(ParamsToYaml(doc));
}

ModelFile ParseModelText(const std::string& text, const std::string& source) {
  return Unwrap(ParseModelYaml(text, source));
}

namespace {

/// {"yaml": canonical text, "model": the model as JSON-like dict}
py::dict Describe(const ModelFile& file) {
  py::dict out;
  out["yaml"] = ModelFileToYaml(file);
  out["model"] = ToPython(ModelFileToJson(file));
  // The ARW a user reads: the white level at taus well above a fast front end
  // (lib/noise_model.h EffectiveWhiteDensity); without a rate, the white term alone.
  py::dict effective;
  for (const ChannelModel& c : file.channels)
    effective[py::str(c.name)] = file.sample_rate_hz ? EffectiveWhiteDensity(c.model, 1.0 / *file.sample_rate_hz)
                                                     : (c.model.white ? c.model.white->value : 0.0);
  out["effective_white"] = effective;
  return out;
}

}  // namespace

void RegisterModels(py::module_& m) {
  m.def("_parse_model", [](const std::string& text, const std::string& source) {
    return Describe(ParseModelText(text, source));
  }, py::arg("text"), py::arg("source"));
  m.def("_read_model", [](const std::string& path) {
    return Describe(Unwrap(ReadModelFile(path), InputKind::kFile));
  }, py::arg("path"));
  m.def("_preset", [](const std::string& name) { return Describe(Unwrap(PresetModel(name))); }, py::arg("name"));
  m.def("_preset_names", [] { return std::string(PresetNames()); });
}

}  // namespace sn::python
