// sensornoise.validate: the Kalman bias estimator configured from a model, run
// over samples, and its verdict, as `sensornoise validate` computes it
// (workbench/validation_step.h).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "lib/noise_model.h"
#include "python/bindings/model_bindings.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_values.h"
#include "python/bindings/without_gil.h"
#include "workbench/validation_json.h"
#include "workbench/validation_step.h"

namespace sn::python {
namespace {

py::dict Validate(const SampleArray& y, double rate, const std::string& model_yaml, const std::string& source,
                  const std::string& channel, bool smoother, const std::optional<SampleArray>& truth, double truth_bias,
                  int threads, bool keep_series) {
  const std::span<const double> samples = Samples1D(y, "y");
  const ModelFile file = ParseModelText(model_yaml, source);
  const ChannelModel& cm = PickChannel(file, channel, source);
  py::dict out;
  if (!HasMeasurementNoise(cm.model, 1.0 / rate)) {
    nlohmann::json v = {{"verdict", "not validated"},
                        {"reasons",
                         {"the model has no non-zero white, front-end or quantization noise, so no "
                          "measurement noise for the filter (R = 0 is singular)"}}};
    out["json"] = ToPython(v);
    return out;
  }
  std::span<const double> truth_span;
  if (truth) {
    truth_span = Samples1D(*truth, "truth");
    if (truth_span.size() != samples.size())
      Raise(Error{ErrorCode::kUsage,
                  "truth has " + std::to_string(truth_span.size()) + " values, y " + std::to_string(samples.size())});
  }
  ChannelValidationOptions options = StandardValidationOptions(Threads(threads), smoother, truth_bias);
  options.keep_corrected = keep_series;
  options.keep_smoothed_bias = keep_series && smoother;
  auto v = WithoutGil([&] {
    return ValidateChannel(samples, rate, cm.model, StandardValidationAllan(Threads(threads)), options, truth_span);
  });
  const ChannelValidation validation = Unwrap(std::move(v));
  out["json"] = ToPython(ValidationToJson(validation));
  out["after"] = CurveToDict(validation.corrected_adev);
  out["innovations"] = CurveToDict(validation.innovation_adev);
  out["corrected"] = keep_series ? py::object(ToArray(validation.corrected)) : py::object(py::none());
  out["smoothed_bias"] =
      keep_series && smoother ? py::object(ToArray(validation.smoothed_bias)) : py::object(py::none());
  out["channel"] = cm.name;
  return out;
}

}  // namespace

void RegisterValidation(py::module_& m) {
  m.def("_validate", &Validate, py::arg("y"), py::arg("rate"), py::arg("model"), py::arg("source"), py::arg("channel"),
        py::arg("smoother"), py::arg("truth"), py::arg("truth_bias"), py::arg("threads"), py::arg("keep_series"));
}

}  // namespace sn::python
