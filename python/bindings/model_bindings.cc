// Noise models between Python and the libraries. A model travels as its
// params.yaml text (docs/formats.md, params.yaml): the text the command line
// reads and writes, so a model gives the same numbers from either.
#include "python/bindings/model_bindings.h"

#include <pybind11/stl.h>

#include <cmath>
#include <utility>
#include <vector>

#include "lib/noise_model.h"
#include "lib/noise_terms.h"
#include "lib/noise_theory.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_values.h"
#include "workbench/model_file_json.h"
#include "workbench/params_writer.h"
#include "workbench/presets.h"
#include "workbench/record_plan.h"
#include "workbench/result/model_json.h"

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

const ChannelModel& PickChannel(const ModelFile& file, const std::string& channel, const std::string& source) {
  if (channel.empty() && file.channels.size() == 1) return file.channels[0];
  std::string names;
  for (const ChannelModel& c : file.channels) {
    if (c.name == channel) return c;
    names += (names.empty() ? "" : ", ") + c.name;
  }
  Raise(Error{ErrorCode::kUsage, source + ": " +
                                     (channel.empty() ? "the model has several channels; give channel= one of "
                                                      : "no channel '" + channel + "'; the model has ") +
                                     names});
}

namespace {

/// sensornoise.plan: the model's text (or empty, with datasheet figures), the
/// figures, the rate, and the options; the plan as `plan --json` writes it.
py::object PlanModel(const std::string& text, const std::string& source, std::optional<std::string> arw,
                     std::optional<std::string> bias_instability, std::optional<std::string> rrw,
                     std::optional<double> rate, std::optional<double> duration_s, const std::string& precision) {
  PlanRequest r;
  if (!text.empty()) {
    r.model = ParseModelText(text, source);
    r.model_source = source;
  }
  r.figures = DatasheetFigures{std::move(arw), std::move(bias_instability), std::move(rrw)};
  r.rate_hz = rate;
  r.options.duration_s = duration_s;
  if (!precision.empty()) r.options.targets = Unwrap(ParsePrecisionTargets(precision));
  return ToPython(PlanToJson(Unwrap(Plan(r))));
}

/// {"yaml": canonical text, "model": the model as JSON-like dict}
py::dict Describe(const ModelFile& file) {
  py::dict out;
  out["yaml"] = ModelFileToYaml(file);         // for people: 10 significant digits, as params.yaml
  out["json"] = ModelFileToJson(file).dump();  // for the libraries: every digit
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

/// The model's terms one by one (and "total"), each as a one-term model, so a
/// user can plot what each contributes.
std::vector<std::pair<std::string, NoiseModel>> Components(const NoiseModel& model) {
  std::vector<std::pair<std::string, NoiseModel>> out;
  NoiseModel one;
  // The terms in the table's order (lib/noise_terms.h), the Gauss-Markov terms at their place in it.
  for (std::size_t k = 0; k < kScalarNoiseTerms.size(); ++k) {
    if (k == kScalarTermsBeforeGaussMarkov)
      for (std::size_t i = 0; i < model.gauss_markov.size(); ++i) {
        one = {};
        one.gauss_markov = {model.gauss_markov[i]};
        out.emplace_back(std::string(kGaussMarkovBlockName) + "[" + std::to_string(i) + "]", one);
      }
    const ScalarNoiseTerm& t = kScalarNoiseTerms[k];
    if (model.*t.in_model) {
      one = {};
      one.*t.in_model = model.*t.in_model;
      out.emplace_back(std::string(t.name), one);
    }
  }
  for (std::size_t i = 0; i < model.sinusoids.size(); ++i) {
    one = {};
    one.sinusoids = {model.sinusoids[i]};
    out.emplace_back(std::string(kSinusoidBlockName) + "[" + std::to_string(i) + "]", one);
  }
  out.emplace_back("total", model);
  return out;
}

// Closed-form Allan deviation (lib/noise_theory.h ModelAllanVariance: sampled
// GM and random walk, the bias-instability plateau) at factors m of tau0.
py::dict ModelAdev(const std::string& text, const std::string& source, const std::string& channel,
                   const std::vector<long long>& m, double tau0_s) {
  const ModelFile file = ParseModelText(text, source);
  const NoiseModel& model = PickChannel(file, channel, source).model;
  py::dict out;
  for (const auto& [name, term] : Components(model)) {
    std::vector<double> dev(m.size());
    for (std::size_t i = 0; i < m.size(); ++i) dev[i] = std::sqrt(theory::ModelAllanVariance(term, m[i], tau0_s));
    out[py::str(name)] = ToArray(dev);
  }
  return out;
}

// Closed-form one-sided PSD [units^2/Hz] (lib/noise_theory.h ModelPsd).
py::dict ModelPsdCurves(const std::string& text, const std::string& source, const std::string& channel,
                        const std::vector<double>& freq_hz, double tau0_s) {
  const ModelFile file = ParseModelText(text, source);
  const NoiseModel& model = PickChannel(file, channel, source).model;
  py::dict out;
  for (const auto& [name, term] : Components(model)) {
    std::vector<double> g(freq_hz.size());
    for (std::size_t i = 0; i < freq_hz.size(); ++i) g[i] = theory::ModelPsd(term, freq_hz[i], tau0_s);
    out[py::str(name)] = ToArray(g);
  }
  return out;
}

}  // namespace

void RegisterModels(py::module_& m) {
  m.def(
      "_parse_model",
      [](const std::string& text, const std::string& source) { return Describe(ParseModelText(text, source)); },
      py::arg("text"), py::arg("source"));
  m.def(
      "_read_model", [](const std::string& path) { return Describe(Unwrap(ReadModelFile(path), InputKind::kFile)); },
      py::arg("path"));
  m.def(
      "_preset", [](const std::string& name) { return Describe(Unwrap(PresetModel(name))); }, py::arg("name"));
  m.def("_preset_names", [] { return std::string(PresetNames()); });
  m.def("_plan", &PlanModel, py::arg("text"), py::arg("source"), py::arg("arw"), py::arg("bias_instability"),
        py::arg("rrw"), py::arg("rate"), py::arg("duration_s"), py::arg("precision"));
  m.def("_model_adev", &ModelAdev, py::arg("model"), py::arg("source"), py::arg("channel"), py::arg("m"),
        py::arg("tau0"));
  m.def("_model_psd", &ModelPsdCurves, py::arg("model"), py::arg("source"), py::arg("channel"), py::arg("freq"),
        py::arg("tau0"));
}

}  // namespace sn::python
