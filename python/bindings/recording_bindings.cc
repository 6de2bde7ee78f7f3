// Recordings in our layout (docs/formats.md, Recordings) to and from numpy
// arrays: sensornoise.read and sensornoise.write.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "lib/recording.h"
#include "lib/recording_writer.h"
#include "lib/sample_buffer.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_values.h"
#include "python/bindings/without_gil.h"

namespace sn::python {
namespace {

py::dict TimeToDict(const TimestampQuality& t) {
  py::dict d;
  d["present"] = t.present;
  d["path"] = t.path;
  d["nominal_period_s"] = t.nominal_period_s;
  d["mean_period_s"] = t.mean_period_s;
  d["jitter_rms_s"] = t.jitter_rms_s;
  d["max_step_s"] = t.max_step_s;
  d["gaps"] = t.gaps;
  d["first_gap"] = t.first_gap;
  d["duplicates"] = t.duplicates;
  d["out_of_order"] = t.out_of_order;
  return d;
}

// Every selected signal as an (N, k) float64 array, one axis at a time through
// the reader's block conversion (scale_factor and offset applied).
py::list Read(const std::string& path, const std::vector<std::string>& datasets, std::optional<double> rate,
              bool allow_gaps) {
  RecordingOptions options;
  options.datasets = datasets;
  options.rate_hz = rate;
  options.allow_gaps = allow_gaps;
  auto info = WithoutGil([&] { return InspectRecording(path, options); });
  const RecordingInfo recording = Unwrap(std::move(info), InputKind::kFile);
  py::list out;
  SampleBuffer buffer;
  for (const SignalInfo& s : recording.signals) {
    const auto k = static_cast<std::size_t>(s.axis_count());
    py::array_t<double> data({static_cast<py::ssize_t>(s.samples), static_cast<py::ssize_t>(k)});
    double* dst = data.mutable_data();
    for (std::size_t a = 0; a < k; ++a) {
      auto scan = WithoutGil([&] {
        auto read = ReadChannel(recording, s, static_cast<int>(a), buffer);
        if (read) {
          const double* src = buffer.data();
          for (std::size_t i = 0; i < buffer.size(); ++i) dst[i * k + a] = src[i];
        }
        return read;
      });
      Unwrap(std::move(scan), InputKind::kFile);
    }
    py::dict d;
    d["name"] = s.name;
    d["path"] = s.path;
    d["units"] = s.units;
    d["axes"] = s.axes;
    d["rate"] = s.sample_rate_hz;
    d["rate_source"] = s.rate_source;
    d["measured_rate"] = s.measured_rate_hz > 0.0 ? py::object(py::float_(s.measured_rate_hz)) : py::object(py::none());
    d["rate_note"] = s.rate_note;
    d["element_type"] = s.element_type;
    d["storage"] = s.storage;
    d["time"] = TimeToDict(s.time);
    d["data"] = data;
    out.append(d);
  }
  return out;
}

struct SignalToWrite {
  std::string dataset;  // "/gyro"
  SampleArray data;     // (N, k) or (N)
  std::string units;
  std::vector<std::string> axes;
};

void Write(const std::string& path, const std::vector<py::tuple>& signals, double rate, bool overwrite,
           const std::vector<py::tuple>& attributes) {
  std::vector<SignalToWrite> parsed;
  for (const py::tuple& t : signals) {
    SignalToWrite s{t[0].cast<std::string>(), SampleArray::ensure(t[1]), t[2].cast<std::string>(),
                    t[3].cast<std::vector<std::string>>()};
    if (!s.data) throw py::error_already_set();
    if (s.data.ndim() < 1 || s.data.ndim() > 2)
      Raise(Error{ErrorCode::kUsage, s.dataset + ": expected a 1-D or (N, k) array"});
    const py::ssize_t k = s.data.ndim() == 2 ? s.data.shape(1) : 1;
    if (static_cast<py::ssize_t>(s.axes.size()) != k)
      Raise(Error{ErrorCode::kUsage, s.dataset + ": " + std::to_string(s.axes.size()) + " axis names for " +
                                         std::to_string(k) + " columns"});
    parsed.push_back(std::move(s));
  }
  auto writer = Unwrap(RecordingWriter::Create(path, overwrite), InputKind::kFile);
  Check(writer.SetAttribute("/", "sample_rate_hz", rate), InputKind::kFile);
  for (const SignalToWrite& s : parsed) {
    const auto rows = static_cast<long long>(s.data.shape(0));
    const int id = Unwrap(writer.AddSignal(s.dataset, rows, s.axes, s.units, s.data.ndim() == 1), InputKind::kFile);
    Status ok = WithoutGil([&] {
      return writer.WriteRows(id, 0, std::span<const double>(s.data.data(), static_cast<std::size_t>(s.data.size())));
    });
    Check(ok, InputKind::kFile);
  }
  // After the signals: an attribute may sit on a group they created (/truth).
  for (const py::tuple& a : attributes) {
    const auto object = a[0].cast<std::string>();
    const auto name = a[1].cast<std::string>();
    if (py::isinstance<py::str>(a[2])) {
      Check(writer.SetAttribute(object, name, a[2].cast<std::string>()), InputKind::kFile);
    } else {
      Check(writer.SetAttribute(object, name, a[2].cast<double>()), InputKind::kFile);
    }
  }
  Check(writer.Commit(), InputKind::kFile);
}

}  // namespace

void RegisterRecordings(py::module_& m) {
  m.def("_read", &Read, py::arg("path"), py::arg("datasets"), py::arg("rate"), py::arg("allow_gaps"));
  m.def("_write", &Write, py::arg("path"), py::arg("signals"), py::arg("rate"), py::arg("overwrite"),
        py::arg("attributes"));
}

}  // namespace sn::python
