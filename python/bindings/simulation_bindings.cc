// sensornoise.simulate: a model's seeded stream (workbench/model_simulation.h)
// into arrays, or into a recording exactly as `sensornoise simulate` writes it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

#include "lib/parallel.h"
#include "python/bindings/model_bindings.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_values.h"
#include "python/bindings/without_gil.h"
#include "workbench/model_file_json.h"
#include "workbench/model_simulation.h"
#include "workbench/result/model_json.h"

namespace sn::python {
namespace {

int Jobs(int threads) { return threads > 0 ? threads : DefaultJobs(); }

py::dict Simulate(const std::string& model_yaml, const std::string& source, double duration_s,
                  std::optional<double> rate, std::uint64_t seed, bool with_truth, int threads) {
  ModelSimulation simulation =
      Unwrap(ModelSimulation::Create(ParseModelText(model_yaml, source), duration_s, rate, seed, source));
  const auto n = static_cast<std::size_t>(simulation.samples());
  const std::size_t channels = simulation.model().channels.size();
  // One (N, k) array per signal, and its truth; channel c is column `column[c]` of array `array_of[c]`.
  std::vector<py::array_t<double>> data, truth;
  std::vector<double*> data_ptr(channels), truth_ptr(channels);
  std::vector<std::size_t> column(channels), width(channels);
  for (const SimulatedSignal& s : simulation.signals()) {
    const std::size_t k = s.axes.size();
    data.emplace_back(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k)});
    if (with_truth)
      truth.emplace_back(std::vector<py::ssize_t>{static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k)});
    for (std::size_t a = 0; a < k; ++a) {
      const std::size_t c = s.channels[a];
      data_ptr[c] = data.back().mutable_data();
      truth_ptr[c] = with_truth ? truth.back().mutable_data() : nullptr;
      column[c] = a;
      width[c] = k;
    }
  }
  WithoutGil([&] {
    constexpr std::size_t kChunk = std::size_t{1} << 18;
    std::vector<std::vector<double>> chunk(channels, std::vector<double>(kChunk)),
        chunk_truth(with_truth ? channels : 0, std::vector<double>(kChunk));
    std::vector<std::span<double>> spans(channels), truth_spans(with_truth ? channels : 0);
    for (std::size_t start = 0; start < n; start += kChunk) {
      const std::size_t count = std::min(kChunk, n - start);
      for (std::size_t c = 0; c < channels; ++c) {
        spans[c] = std::span<double>(chunk[c].data(), count);
        if (with_truth) truth_spans[c] = std::span<double>(chunk_truth[c].data(), count);
      }
      simulation.Generate(spans, truth_spans, Jobs(threads));
      for (std::size_t c = 0; c < channels; ++c)
        for (std::size_t i = 0; i < count; ++i) {
          data_ptr[c][(start + i) * width[c] + column[c]] = chunk[c][i];
          if (with_truth) truth_ptr[c][(start + i) * width[c] + column[c]] = chunk_truth[c][i];
        }
    }
  });
  py::list signals;
  for (std::size_t g = 0; g < simulation.signals().size(); ++g) {
    const SimulatedSignal& s = simulation.signals()[g];
    py::dict d;
    d["name"] = s.name;
    d["units"] = s.units;
    d["axes"] = s.axes;
    d["data"] = data[g];
    d["truth"] = with_truth ? py::object(truth[g]) : py::object(py::none());
    py::list constant;
    for (std::size_t c : s.channels) constant.append(simulation.model().channels[c].model.bias.value);
    d["constant_bias"] = constant;
    signals.append(d);
  }
  py::dict out;
  out["signals"] = signals;
  out["rate"] = simulation.sample_rate_hz();
  out["samples"] = simulation.samples();
  out["seed"] = seed;
  out["yaml"] = ModelFileToYaml(simulation.model());
  out["model_json"] = ModelFileToJson(simulation.model()).dump();
  return out;
}

void SimulateToFile(const std::string& model_yaml, const std::string& source, double duration_s,
                    std::optional<double> rate, std::uint64_t seed, const std::string& path, bool overwrite,
                    bool with_truth, int threads) {
  ModelSimulation simulation =
      Unwrap(ModelSimulation::Create(ParseModelText(model_yaml, source), duration_s, rate, seed, source));
  // The model's file (its source, when it was loaded from one) is never the
  // output, even with overwrite: the command line's "an output is never an input".
  Status ok = WithoutGil(
      [&] { return WriteSimulatedRecording(simulation, path, overwrite, source, !with_truth, Jobs(threads)); });
  Check(ok, InputKind::kFile);
}

}  // namespace

void RegisterSimulation(py::module_& m) {
  m.def("_simulate", &Simulate, py::arg("model"), py::arg("source"), py::arg("duration"), py::arg("rate"),
        py::arg("seed"), py::arg("truth"), py::arg("threads"));
  m.def("_simulate_to_file", &SimulateToFile, py::arg("model"), py::arg("source"), py::arg("duration"), py::arg("rate"),
        py::arg("seed"), py::arg("path"), py::arg("overwrite"), py::arg("truth"), py::arg("threads"));
}

}  // namespace sn::python
