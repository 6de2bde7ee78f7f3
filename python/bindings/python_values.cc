#include "python/bindings/python_values.h"

#include <cmath>
#include <stdexcept>

#include "lib/parallel.h"
#include "python/bindings/python_errors.h"

namespace sn::python {
namespace {

template <typename T>
py::array_t<T> Copy(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  return out;
}

template <typename T>
std::vector<T> VectorFrom(const py::dict& d, const char* key) {
  if (!d.contains(key)) Raise(Error{ErrorCode::kUsage, std::string("the curve has no '") + key + "'"});
  auto array = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(d[key]);
  if (!array || array.ndim() != 1)
    Raise(Error{ErrorCode::kUsage, std::string("the curve's '") + key + "' is not a 1-D array of numbers"});
  return std::vector<T>(array.data(), array.data() + array.size());
}

}  // namespace

std::span<const double> Samples1D(const SampleArray& array, const char* what, std::size_t min_size) {
  if (array.ndim() != 1)
    Raise(Error{ErrorCode::kUsage,
                std::string(what) + " must be a 1-D array (got " + std::to_string(array.ndim()) + " dimensions)"});
  if (static_cast<std::size_t>(array.size()) < min_size)
    Raise(Error{ErrorCode::kInput, std::string(what) + " has " + std::to_string(array.size()) + " values; at least " +
                                       std::to_string(min_size) + " are needed"});
  const std::span<const double> values(array.data(), static_cast<std::size_t>(array.size()));
  // The analysers refuse non-finite samples too, but cannot say where they are.
  long long nan = 0, inf = 0, first = -1;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (!std::isfinite(values[i])) {
      (std::isnan(values[i]) ? nan : inf) += 1;
      if (first < 0) first = static_cast<long long>(i);
    }
  if (first >= 0)
    Raise(Error{ErrorCode::kInput, std::string(what) + ": " + std::to_string(nan) + " NaN and " + std::to_string(inf) +
                                       " Inf samples, first at index " + std::to_string(first)});
  return values;
}

int Threads(int threads) { return threads > 0 ? threads : DefaultJobs(); }

py::array_t<double> ToArray(const std::vector<double>& values) { return Copy(values); }
py::array_t<long long> ToArray(const std::vector<long long>& values) { return Copy(values); }
py::array_t<int> ToArray(const std::vector<int>& values) { return Copy(values); }

py::object ToPython(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& v : value) out.append(ToPython(v));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : value.items()) out[py::str(k)] = ToPython(v);
      return out;
    }
    default:
      return py::none();
  }
}

nlohmann::json FromPython(const py::handle& value) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<long long>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [k, v] : value.cast<py::dict>()) out[py::str(k).cast<std::string>()] = FromPython(v);
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& v : value) out.push_back(FromPython(v));
    return out;
  }
  if (py::hasattr(value, "tolist")) return FromPython(value.attr("tolist")());  // numpy scalars and arrays
  Raise(Error{ErrorCode::kUsage, "cannot convert a " + py::str(value.get_type().attr("__name__")).cast<std::string>() +
                                     " to a number, text, list or mapping"});
}

py::dict CurveToDict(const AllanCurve& c) {
  py::dict d;
  d["statistic"] = c.statistic;
  d["tau0"] = c.sample_period_s;
  d["samples"] = c.samples;
  d["confidence"] = c.confidence;
  d["m"] = ToArray(c.m);
  d["taus"] = ToArray(c.tau_s);
  d["dev"] = ToArray(c.deviation);
  d["low"] = ToArray(c.deviation_low);
  d["high"] = ToArray(c.deviation_high);
  d["edf"] = ToArray(c.edf);
  d["n"] = ToArray(c.term_count);
  d["alpha"] = ToArray(c.alpha);
  return d;
}

AllanCurve CurveFromDict(const py::dict& d) {
  AllanCurve c;
  if (d.contains("statistic")) c.statistic = py::str(d["statistic"]).cast<std::string>();
  c.sample_period_s = d.contains("tau0") ? d["tau0"].cast<double>() : 0.0;
  c.samples = d.contains("samples") ? d["samples"].cast<long long>() : 0;
  c.confidence = d.contains("confidence") ? d["confidence"].cast<double>() : 0.683;
  c.m = VectorFrom<long long>(d, "m");
  c.tau_s = VectorFrom<double>(d, "taus");
  c.deviation = VectorFrom<double>(d, "dev");
  c.deviation_low = VectorFrom<double>(d, "low");
  c.deviation_high = VectorFrom<double>(d, "high");
  c.edf = VectorFrom<double>(d, "edf");
  c.term_count = VectorFrom<long long>(d, "n");
  c.alpha = VectorFrom<int>(d, "alpha");
  const std::size_t n = c.tau_s.size();
  for (std::size_t size : {c.m.size(), c.deviation.size(), c.deviation_low.size(), c.deviation_high.size(),
                           c.edf.size(), c.term_count.size(), c.alpha.size()})
    if (size != n) Raise(Error{ErrorCode::kUsage, "the curve's arrays differ in length"});
  if (!(c.sample_period_s > 0.0) || !std::isfinite(c.sample_period_s))
    Raise(Error{ErrorCode::kUsage, "the curve's tau0 must be a positive sample period [s]"});
  return c;
}

py::dict PsdToDict(const PsdEstimate& p) {
  py::dict d;
  d["window"] = p.window;
  d["segment"] = p.segment_samples;
  d["segments"] = p.segments_averaged;
  d["rate"] = p.sample_rate_hz;
  d["freq"] = ToArray(p.freq_hz);
  d["density"] = ToArray(p.density);
  d["binned_freq"] = ToArray(p.binned_freq_hz);
  d["binned_density"] = ToArray(p.binned_density);
  d["binned_count"] = ToArray(p.binned_count);
  d["binned_edf"] = ToArray(p.binned_edf);
  return d;
}

PsdEstimate PsdFromDict(const py::dict& d) {
  PsdEstimate p;
  p.window = py::str(d["window"]).cast<std::string>();
  p.segment_samples = d["segment"].cast<long long>();
  p.segments_averaged = d["segments"].cast<long long>();
  p.sample_rate_hz = d["rate"].cast<double>();
  p.freq_hz = VectorFrom<double>(d, "freq");
  p.density = VectorFrom<double>(d, "density");
  p.binned_freq_hz = VectorFrom<double>(d, "binned_freq");
  p.binned_density = VectorFrom<double>(d, "binned_density");
  p.binned_count = VectorFrom<long long>(d, "binned_count");
  p.binned_edf = VectorFrom<double>(d, "binned_edf");
  return p;
}

}  // namespace sn::python
