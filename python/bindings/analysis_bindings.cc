// The analysers on arrays: the Allan family, the Welch PSD and the FFT line
// search (sensornoise.oadev, .welch, .fft_lines; docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "analyzers/allan_deviation.h"
#include "analyzers/spectral_lines.h"
#include "analyzers/welch_psd.h"
#include "analyzers/window.h"
#include "python/bindings/python_errors.h"
#include "python/bindings/python_values.h"
#include "python/bindings/without_gil.h"

namespace sn::python {
namespace {

py::dict Allan(const SampleArray& y, double rate, const std::string& statistic, const std::string& grid,
               const std::optional<std::vector<long long>>& factors, double confidence, bool phase, int threads,
               const std::string& edf, bool low_memory) {
  const std::span<const double> samples = Samples1D(y, "y");
  AllanOptions options;
  options.statistic = Unwrap(ParseAllanStatistic(statistic));
  if (factors) {
    options.averaging_factors = *factors;
  } else {
    options.grid = Unwrap(ParseTauGrid(grid, &options.taus_per_decade));
  }
  options.confidence = confidence;
  options.phase_input = phase;
  options.threads = Threads(threads);
  if (edf == "greenhall-riley") {
    options.edf_method = EdfMethod::kGreenhallRiley;
  } else if (edf != "sampled") {
    Raise(Error{ErrorCode::kUsage, "edf: '" + edf + "' is not one of sampled, greenhall-riley"});
  }
  // The caller keeps its array: by default OADEV of rate samples without a
  // phase buffer (memory ~3 % of the array instead of 100 %, the same curve
  // to rounding, ~1.5x the time).
  options.bounded_memory = low_memory && options.statistic == AllanStatistic::kOverlapping && !phase;
  Check(options.Validate());
  auto curve = WithoutGil([&] { return ComputeAllanCurve(samples, rate, options); });
  return CurveToDict(Unwrap(std::move(curve)));
}

WelchOptions MakeWelchOptions(double segment_s, long long segment_samples, const std::string& window, double overlap,
                              const std::string& detrend, int bins_per_decade, int threads) {
  WelchOptions o;
  o.segment_s = segment_s;
  o.segment_samples = segment_samples;
  o.window = Unwrap(ParseWindowKind(window));
  o.overlap = overlap;
  o.detrend = Unwrap(ParseDetrend(detrend));
  o.bins_per_decade = bins_per_decade;
  o.threads = Threads(threads);
  Check(o.Validate());
  return o;
}

py::dict Welch(const SampleArray& y, double rate, double segment_s, long long segment_samples,
               const std::string& window, double overlap, const std::string& detrend, int bins_per_decade,
               int threads) {
  const std::span<const double> samples = Samples1D(y, "y");
  const WelchOptions o =
      MakeWelchOptions(segment_s, segment_samples, window, overlap, detrend, bins_per_decade, threads);
  auto psd = WithoutGil([&] { return ComputeWelchPsd(samples, rate, o); });
  return PsdToDict(Unwrap(std::move(psd)));
}

LineDetectionOptions MakeDetection(double false_alarm, double min_freq, double max_freq, int max_lines) {
  LineDetectionOptions d;
  d.false_alarm_probability = false_alarm;
  d.min_freq_hz = min_freq;
  d.max_freq_hz = max_freq;
  d.max_lines = max_lines;
  Check(d.Validate());
  return d;
}

py::list LinesToList(const std::vector<SpectralLine>& lines) {
  py::list out;
  for (const SpectralLine& l : lines) {
    py::dict d;
    d["freq"] = l.freq_hz;
    d["amplitude"] = l.amplitude;
    d["snr_db"] = l.snr_db;
    out.append(d);
  }
  return out;
}

// The search `analyze` and `run` make: in the Welch spectrum of the analysis
// (its segments, window and overlap), so the lines equal theirs.
py::list LinesInPsd(const py::dict& psd_dict, double overlap, double false_alarm, double min_freq, double max_freq,
                    int max_lines) {
  const PsdEstimate psd = PsdFromDict(psd_dict);
  const LineDetectionOptions d = MakeDetection(false_alarm, min_freq, max_freq, max_lines);
  auto lines = WithoutGil([&] { return FindSpectralLinesInPsd(psd, overlap, d); });
  // Read in place, not moved out: GCC 12 reports a false -Wmaybe-uninitialized
  // on moving a vector out of std::expected here.
  if (!lines) Raise(lines.error());
  return LinesToList(*lines);
}

}  // namespace

void RegisterAnalysis(py::module_& m) {
  m.def("_allan", &Allan, py::arg("y"), py::arg("rate"), py::arg("statistic"), py::arg("grid"), py::arg("factors"),
        py::arg("confidence"), py::arg("phase"), py::arg("threads"), py::arg("edf"), py::arg("low_memory"));
  m.def("_welch", &Welch, py::arg("y"), py::arg("rate"), py::arg("segment_s"), py::arg("segment_samples"),
        py::arg("window"), py::arg("overlap"), py::arg("detrend"), py::arg("bins_per_decade"), py::arg("threads"));
  m.def("_lines_in_psd", &LinesInPsd, py::arg("psd"), py::arg("overlap"), py::arg("false_alarm"), py::arg("min_freq"),
        py::arg("max_freq"), py::arg("max_lines"));
}

}  // namespace sn::python
