// sensornoise.fit: one channel through the analysers and the fitter, exactly
// as `sensornoise fit` does it (workbench/channel_fit.h), from samples or
// from an Allan curve alone.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>

#include "lib/noise_model.h"
#include "lib/sample_buffer.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_settings.h"
#include "python/bindings/python_values.h"
#include "python/bindings/without_gil.h"
#include "workbench/channel_analysis.h"
#include "workbench/channel_fit.h"
#include "workbench/params_writer.h"
#include "workbench/result/fit_json.h"
#include "workbench/result/results_json.h"

namespace sn::python {
namespace {

py::dict FitToDict(const ChannelAnalysis& a, const FitResult& fit) {
  ParamsDocument doc;
  doc.sample_rate_hz = a.sample_rate_hz;
  doc.samples = a.samples;
  ParamsChannel pc;
  pc.model = {
      a.name, a.units, FittedNoiseModel(fit, a.mean), "",
      CloseAlternatives(fit, fit.spec.ToString(), 1.0 / a.sample_rate_hz,
                        FitOptions{}.identifiable_max_fraction * static_cast<double>(a.samples) / a.sample_rate_hz)};
  const nlohmann::json j = FitResultToJson(fit, a.mean, a.units);
  pc.extra["fit"] = j["fit"];
  pc.extra["classical"] = j["classical"];
  doc.channels.push_back(pc);
  py::dict out;
  out["json"] = ToPython(j);
  out["yaml"] = Unwrap(ParamsToYaml(doc));
  out["usable"] = fit.usable;
  out["spec"] = fit.spec.ToString();
  out["effective_white"] = EffectiveWhiteDensity(fit.model, 1.0 / a.sample_rate_hz);
  py::list curves;
  for (const AllanCurve& c : a.allan) curves.append(CurveToDict(c));
  out["allan"] = curves;
  out["psd"] = a.psd.freq_hz.empty() ? py::object(py::none()) : py::object(PsdToDict(a.psd));
  out["analysis"] = ToPython(ChannelAnalysisToJson(a));
  return out;
}

py::dict FitSamples(const SampleArray& y, double rate, const std::string& name, const std::string& units,
                    const py::dict& analysis_settings, const py::dict& fit_settings, int threads) {
  const std::span<const double> samples = Samples1D(y, "y");
  const AnalysisOptions analysis_options = Unwrap(ToAnalysisSettings(analysis_settings).ToOptions());
  const FitSettings fit_settings_parsed = ToFitSettings(fit_settings);
  const FitOptions fit_options = Unwrap(fit_settings_parsed.ToOptions());
  auto fitted = WithoutGil([&]() -> Expected<std::pair<ChannelAnalysis, FitResult>> {
    // The analysis screens and may clean the samples in place: it works on a copy.
    SampleBuffer buffer;
    buffer.Resize(samples.size());
    std::copy(samples.begin(), samples.end(), buffer.data());
    SampleBuffer workspace;
    auto analysis = AnalyzeChannel(buffer, rate, analysis_options, workspace, Threads(threads));
    if (!analysis) return std::unexpected(analysis.error());
    analysis->name = name;
    analysis->units = units;
    auto fit = FitChannel(*analysis, FitSamples::InMemory(buffer.span()), fit_options);
    if (!fit) return std::unexpected(fit.error());
    return std::pair{std::move(*analysis), std::move(*fit)};
  });
  const auto result = Unwrap(std::move(fitted));
  return FitToDict(result.first, result.second);
}

// From a curve alone (and a PSD when given): no samples, so no likelihood
// refinement, as `sensornoise fit analysis.json`.
py::dict FitCurve(const py::dict& curve, const py::object& psd, const std::string& name, const std::string& units,
                  double mean, const py::dict& fit_settings) {
  ChannelAnalysis a;
  a.allan.push_back(CurveFromDict(curve));
  a.name = name;
  a.units = units;
  a.sample_rate_hz = 1.0 / a.allan[0].sample_period_s;
  a.samples = a.allan[0].samples;
  a.mean = mean;
  if (!psd.is_none()) a.psd = PsdFromDict(psd.cast<py::dict>());
  const FitSettings settings = ToFitSettings(fit_settings);
  const FitOptions options = Unwrap(settings.ToOptions());
  auto fit = WithoutGil([&] { return FitChannel(a, FitSamples::FromAnalysisFile(), options); });
  return FitToDict(a, Unwrap(std::move(fit)));
}

}  // namespace

void RegisterFit(py::module_& m) {
  m.def("_fit_samples", &FitSamples, py::arg("y"), py::arg("rate"), py::arg("name"), py::arg("units"),
        py::arg("analysis"), py::arg("fit"), py::arg("threads"));
  m.def("_fit_curve", &FitCurve, py::arg("curve"), py::arg("psd"), py::arg("name"), py::arg("units"), py::arg("mean"),
        py::arg("fit"));
}

}  // namespace sn::python
