#include "workbench/result/results_json.h"
#include "lib/text_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "lib/message_text.h"

namespace sn {
namespace {

// JSON has no NaN: non-finite values (an interval that does not exist) are null.
nlohmann::json Numbers(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

// A null element is a value the writer had as non-finite (Numbers above);
// anything else that is not a number is refused.
Expected<std::vector<double>> ReadNumbers(const nlohmann::json& j, const char* key, const std::string& where,
                                          bool required = true) {
  std::vector<double> out;
  if (!j.contains(key)) {
    if (required) return InputError(where + ": missing '" + key + "'");
    return out;
  }
  if (!j[key].is_array()) return InputError(where + ": '" + key + "' is not an array");
  for (const auto& x : j[key]) {
    if (!x.is_number() && !x.is_null())
      return InputError(where + ": " + key + "[" + std::to_string(out.size()) + "] = " + Clip(x.dump(), 24) +
                        " is not a number");
    out.push_back(x.is_number() ? x.get<double>() : std::nan(""));
  }
  return out;
}

template <typename T>
Expected<std::vector<T>> ReadIntegers(const nlohmann::json& j, const char* key, const std::string& where) {
  std::vector<T> out;
  if (!j.contains(key)) return out;
  if (!j[key].is_array()) return InputError(where + ": '" + key + "' is not an array");
  for (const auto& x : j[key]) {
    // Whole numbers within T only: a cast of 1e300 or 2.5 would be undefined or silently wrong.
    const double v = x.is_number() ? x.get<double>() : std::nan("");
    if (!(std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9e15 &&
          v >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
          v <= static_cast<double>(std::numeric_limits<T>::max())))
      return InputError(where + ": " + key + "[" + std::to_string(out.size()) + "] = " + Clip(x.dump(), 24) +
                        " is not an integer");
    out.push_back(static_cast<T>(v));
  }
  return out;
}

// An optional per-tau (per-bin) array: empty, or as long as the abscissa.
Status SameLength(std::size_t size, std::size_t expected, const char* key, const char* abscissa,
                  const std::string& where) {
  if (size != 0 && size != expected)
    return InputError(where + ": '" + key + "' has " + std::to_string(size) + " values, '" + abscissa + "' " +
                      std::to_string(expected));
  return {};
}

// Strictly increasing, finite and > 0: a tau or frequency axis. A reversed or
// repeated axis would be fitted as if it were a curve.
Status IncreasingPositive(const std::vector<double>& v, const char* key, const std::string& where) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (!(std::isfinite(v[i]) && v[i] > 0.0))
      return InputError(where + ": " + key + "[" + std::to_string(i) + "] = " + FormatNumber(v[i]) +
                        "; required finite and > 0");
    if (i > 0 && !(v[i] > v[i - 1]))
      return InputError(where + ": " + key + " is not increasing (" + key + "[" + std::to_string(i) +
                        "] = " + FormatNumber(v[i]) + " after " + FormatNumber(v[i - 1]) + ")");
  }
  return {};
}

// `nan_allowed`: a null of the file (NaN here) passes; a negative or infinite value never does.
Status FiniteNonNegative(const std::vector<double>& v, const char* key, const std::string& where,
                         bool nan_allowed = false) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!(std::isfinite(v[i]) && v[i] >= 0.0) && !(nan_allowed && std::isnan(v[i])))
      return InputError(where + ": " + key + "[" + std::to_string(i) + "] = " + FormatNumber(v[i]) +
                        "; required finite and >= 0");
  return {};
}

// nlohmann's value() and get() throw on a wrong type ("tau_s": "abc", a number
// as a name): the readers below run inside this, so the throw becomes an input error.
template <typename F>
auto Guarded(const std::string& where, F&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const nlohmann::json::exception& e) {
    return InputError(where + ": " + Clip(e.what(), 100));
  }
}

// An optional number >= 0 (a rate, a period, a count); absent: the fallback.
Expected<double> Scalar(const nlohmann::json& j, const char* key, double fallback, const std::string& where) {
  if (!j.contains(key)) return fallback;
  const nlohmann::json& v = j[key];
  if (!v.is_number() || !std::isfinite(v.get<double>()) || v.get<double>() < 0.0)
    return InputError(where + ": '" + key + "' = " + Clip(v.dump(), 24) + "; required a finite number >= 0");
  return v.get<double>();
}

// The optional "samples" count; a value beyond long long is clamped (converting
// it unclamped is undefined behaviour).
Expected<long long> SampleCount(const nlohmann::json& j, const std::string& where) {
  auto samples = Scalar(j, "samples", 0.0, where);
  if (!samples) return std::unexpected(samples.error());
  return static_cast<long long>(std::min(*samples, 9e18));
}

}  // namespace

nlohmann::json AllanCurveToJson(const AllanCurve& c) {
  return {{"statistic", c.statistic},
          {"sample_period_s", c.sample_period_s},
          {"samples", c.samples},
          {"confidence", c.confidence},
          {"tau_s", Numbers(c.tau_s)},
          {"adev", Numbers(c.deviation)},
          {"adev_low", Numbers(c.deviation_low)},
          {"adev_high", Numbers(c.deviation_high)},
          {"edf", Numbers(c.edf)},
          {"m", c.m},
          {"term_count", c.term_count},
          {"alpha", c.alpha}};
}

Expected<AllanCurve> AllanCurveFromJson(const nlohmann::json& j, const std::string& where, CurveUse use) {
  return Guarded(where, [&]() -> Expected<AllanCurve> {
    if (!j.is_object()) return InputError(where + ": not an object");
    AllanCurve c;
    c.statistic = j.value("statistic", std::string("oadev"));
    auto period = Scalar(j, "sample_period_s", 0.0, where);
    if (!period) return std::unexpected(period.error());
    c.sample_period_s = *period;
    auto samples = SampleCount(j, where);
    if (!samples) return std::unexpected(samples.error());
    c.samples = *samples;
    c.confidence = j.value("confidence", 0.683);
    if (!(c.confidence > 0.0 && c.confidence < 1.0))
      return InputError(where + ": confidence = " + FormatNumber(c.confidence) + "; required 0 < c < 1");
    for (auto [key, target] : {std::pair{"tau_s", &c.tau_s}, std::pair{"adev", &c.deviation}}) {
      auto v = ReadNumbers(j, key, where);
      if (!v) return std::unexpected(v.error());
      *target = std::move(*v);
    }
    for (auto [key, target] : {std::pair{"adev_low", &c.deviation_low}, std::pair{"adev_high", &c.deviation_high},
                               std::pair{"edf", &c.edf}}) {
      auto v = ReadNumbers(j, key, where, false);
      if (!v) return std::unexpected(v.error());
      *target = std::move(*v);
    }
    auto m = ReadIntegers<long long>(j, "m", where);
    if (!m) return std::unexpected(m.error());
    auto terms = ReadIntegers<long long>(j, "term_count", where);
    if (!terms) return std::unexpected(terms.error());
    auto alpha = ReadIntegers<int>(j, "alpha", where);
    if (!alpha) return std::unexpected(alpha.error());
    c.m = std::move(*m);
    c.term_count = std::move(*terms);
    c.alpha = std::move(*alpha);
    if (c.tau_s.empty()) return InputError(where + ": 'tau_s' is empty");
    if (c.tau_s.size() != c.deviation.size())
      return InputError(where + ": 'adev' has " + std::to_string(c.deviation.size()) + " values, 'tau_s' " +
                        std::to_string(c.tau_s.size()));
    const std::size_t n = c.tau_s.size();
    for (auto [key, size] :
         {std::pair{"adev_low", c.deviation_low.size()}, std::pair{"adev_high", c.deviation_high.size()},
          std::pair{"edf", c.edf.size()}, std::pair{"m", c.m.size()}, std::pair{"term_count", c.term_count.size()},
          std::pair{"alpha", c.alpha.size()}})
      if (auto ok = SameLength(size, n, key, "tau_s", where); !ok) return std::unexpected(ok.error());
    if (auto ok = IncreasingPositive(c.tau_s, "tau_s", where); !ok) return std::unexpected(ok.error());
    if (auto ok = FiniteNonNegative(c.deviation, "adev", where, use == CurveUse::kAsWritten); !ok)
      return std::unexpected(ok.error());
    for (std::size_t i = 0; i < c.m.size(); ++i)
      if (c.m[i] < 1)
        return InputError(where + ": m[" + std::to_string(i) + "] = " + std::to_string(c.m[i]) + "; required >= 1");
    if (c.sample_period_s <= 0.0 && !c.m.empty()) c.sample_period_s = c.tau_s[0] / static_cast<double>(c.m[0]);
    return c;
  });
}

nlohmann::json PsdToJson(const PsdEstimate& p) {
  return {{"window", p.window},
          {"segment_samples", p.segment_samples},
          {"segments_averaged", p.segments_averaged},
          {"sample_rate_hz", p.sample_rate_hz},
          {"freq_hz", Numbers(p.binned_freq_hz)},
          {"density", Numbers(p.binned_density)},
          {"count", p.binned_count},
          {"edf", Numbers(p.binned_edf)}};
}

Expected<PsdEstimate> PsdFromJson(const nlohmann::json& j, const std::string& where) {
  return Guarded(where, [&]() -> Expected<PsdEstimate> {
    if (!j.is_object()) return InputError(where + ": not an object");
    PsdEstimate p;
    p.window = j.value("window", std::string("hann"));
    for (auto [key, target] :
         {std::pair{"segment_samples", &p.segment_samples}, std::pair{"segments_averaged", &p.segments_averaged}}) {
      auto v = Scalar(j, key, 0.0, where);
      if (!v) return std::unexpected(v.error());
      *target = static_cast<long long>(std::min(*v, 9e18));
    }
    auto rate = Scalar(j, "sample_rate_hz", 0.0, where);
    if (!rate) return std::unexpected(rate.error());
    p.sample_rate_hz = *rate;
    auto f = ReadNumbers(j, "freq_hz", where);
    if (!f) return std::unexpected(f.error());
    auto d = ReadNumbers(j, "density", where);
    if (!d) return std::unexpected(d.error());
    auto e = ReadNumbers(j, "edf", where, false);
    if (!e) return std::unexpected(e.error());
    auto count = ReadIntegers<long long>(j, "count", where);
    if (!count) return std::unexpected(count.error());
    p.binned_freq_hz = *f;
    p.binned_density = *d;
    p.binned_edf = *e;
    p.binned_count = *count;
    if (p.binned_freq_hz.size() != p.binned_density.size())
      return InputError(where + ": 'density' has " + std::to_string(p.binned_density.size()) + " values, 'freq_hz' " +
                        std::to_string(p.binned_freq_hz.size()));
    const std::size_t n = p.binned_freq_hz.size();
    if (auto ok = SameLength(p.binned_edf.size(), n, "edf", "freq_hz", where); !ok) return std::unexpected(ok.error());
    if (auto ok = SameLength(p.binned_count.size(), n, "count", "freq_hz", where); !ok)
      return std::unexpected(ok.error());
    if (auto ok = IncreasingPositive(p.binned_freq_hz, "freq_hz", where); !ok) return std::unexpected(ok.error());
    if (auto ok = FiniteNonNegative(p.binned_density, "density", where); !ok) return std::unexpected(ok.error());
    return p;
  });
}

nlohmann::json ScreeningToJson(const ChannelAnalysis& a) {
  const OutlierScan& o = a.outliers;
  nlohmann::json shocks = nlohmann::json::array();
  for (const Shock& s : o.shocks)
    shocks.push_back({{"first", s.first},
                      {"t_s", static_cast<double>(s.first) / a.sample_rate_hz},
                      {"duration_s", static_cast<double>(s.samples) / a.sample_rate_hz},
                      {"peak_sigma", s.peak_sigma}});
  nlohmann::json out = {{"resolution",
                         {{"distinct_values", a.resolution.distinct},
                          {"distinct_capped", a.resolution.distinct_capped},
                          {"quantized", a.resolution.quantized},
                          {"lsb", a.resolution.lsb}}},
                        {"outliers",
                         {{"count", o.count},
                          {"fraction", o.fraction},
                          {"largest_sigma", o.largest_sigma},
                          {"threshold_sigma", o.threshold_sigma},
                          {"robust_sigma", o.robust_sigma},
                          {"expected_gaussian", o.expected_gaussian},
                          {"first_positions", o.first_positions},
                          {"far_above_gaussian", o.far_above_gaussian()},
                          {"replaced", a.outliers_replaced}}},
                        {"shocks", shocks},
                        {"warmup",
                         {{"window_s", a.warmup.window_s},
                          {"change", a.warmup.change},
                          {"change_sigma", a.warmup.change_sigma},
                          {"significant", a.warmup.significant}}}};
  return out;
}

nlohmann::json ChannelAnalysisToJson(const ChannelAnalysis& a) {
  nlohmann::json out = {{"name", a.name},
                        {"units", a.units},
                        {"sample_rate_hz", a.sample_rate_hz},
                        {"samples", a.samples},
                        {"mean", a.mean}};
  if (!a.allan.empty()) out["allan"] = AllanCurveToJson(a.allan[0]);
  nlohmann::json family = nlohmann::json::object();
  for (const AllanCurve& c : a.allan) family[c.statistic] = AllanCurveToJson(c);
  out["allan_family"] = family;
  out["psd"] = PsdToJson(a.psd);
  nlohmann::json lines = nlohmann::json::array();
  for (const SpectralLine& l : a.lines)
    lines.push_back({{"freq_hz", l.freq_hz}, {"amplitude", l.amplitude}, {"snr_db", l.snr_db}});
  out["fft_lines"] = lines;
  out["warnings"] = a.warnings;
  out["notes"] = a.notes;
  out["screening"] = ScreeningToJson(a);
  return out;
}

namespace {

// A number of the screening block: null is a value the writer had as non-finite.
double NumberOrNaN(const nlohmann::json& j, const char* key) {
  const nlohmann::json& v = j.at(key);
  if (v.is_null()) return std::nan("");
  return v.get<double>();
}

// What ScreeningToJson wrote, back into `a` (far_above_gaussian, t_s and
// duration_s are derived there and not read).
Status ReadScreening(const nlohmann::json& j, const std::string& where, ChannelAnalysis& a) {
  return Guarded(where, [&]() -> Status {
    if (!j.is_object()) return InputError(where + ": not an object");
    const nlohmann::json& r = j.at("resolution");
    a.resolution.distinct = r.at("distinct_values").get<long long>();
    a.resolution.distinct_capped = r.at("distinct_capped").get<bool>();
    a.resolution.quantized = r.at("quantized").get<bool>();
    a.resolution.lsb = NumberOrNaN(r, "lsb");
    const nlohmann::json& o = j.at("outliers");
    OutlierScan& scan = a.outliers;
    scan.count = o.at("count").get<long long>();
    scan.fraction = NumberOrNaN(o, "fraction");
    scan.largest_sigma = NumberOrNaN(o, "largest_sigma");
    scan.threshold_sigma = NumberOrNaN(o, "threshold_sigma");
    scan.robust_sigma = NumberOrNaN(o, "robust_sigma");
    scan.expected_gaussian = NumberOrNaN(o, "expected_gaussian");
    scan.first_positions = o.at("first_positions").get<std::vector<long long>>();
    a.outliers_replaced = o.at("replaced").get<long long>();
    for (const auto& s : j.at("shocks")) {
      // The run's length is stored as a duration: whole samples at the channel's rate.
      const double samples = std::round(NumberOrNaN(s, "duration_s") * a.sample_rate_hz);
      if (!(std::isfinite(samples) && samples >= 0 && samples < 9e15))
        return InputError(where + ": a shock's duration_s is not a whole number of samples");
      scan.shocks.push_back(
          Shock{s.at("first").get<long long>(), static_cast<long long>(samples), NumberOrNaN(s, "peak_sigma")});
    }
    const nlohmann::json& w = j.at("warmup");
    a.warmup.window_s = NumberOrNaN(w, "window_s");
    a.warmup.change = NumberOrNaN(w, "change");
    a.warmup.change_sigma = NumberOrNaN(w, "change_sigma");
    a.warmup.significant = w.at("significant").get<bool>();
    return {};
  });
}

}  // namespace

Expected<ChannelAnalysis> ChannelAnalysisFromJson(const nlohmann::json& j, const std::string& where, CurveUse use) {
  if (!j.is_object() || !j.contains("name") || !j["name"].is_string())
    return InputError(where + ": a channel needs a name (a string)");
  const std::string w = where + ": channel " + Clip(j["name"].get<std::string>());
  return Guarded(w, [&]() -> Expected<ChannelAnalysis> {
    ChannelAnalysis a;
    a.name = j["name"].get<std::string>();
    a.units = j.value("units", std::string());
    auto rate = Scalar(j, "sample_rate_hz", 0.0, w);
    if (!rate) return std::unexpected(rate.error());
    a.sample_rate_hz = *rate;
    auto samples = SampleCount(j, w);
    if (!samples) return std::unexpected(samples.error());
    a.samples = *samples;
    a.mean = j.value("mean", 0.0);
    if (!std::isfinite(a.mean)) return InputError(w + ": 'mean' is not finite");
    if (!j.contains("allan")) return InputError(w + ": no 'allan' curve");
    auto curve = AllanCurveFromJson(j["allan"], w + ".allan", use);
    if (!curve) return std::unexpected(curve.error());
    a.allan.push_back(std::move(*curve));
    if (j.contains("psd")) {
      auto psd = PsdFromJson(j["psd"], w + ".psd");
      if (!psd) return std::unexpected(psd.error());
      a.psd = std::move(*psd);
    }
    if (j.contains("fft_lines") && j["fft_lines"].is_array()) {
      for (const auto& l : j["fft_lines"]) {
        if (!l.is_object() || !l.contains("freq_hz") || !l["freq_hz"].is_number()) continue;
        // The lines seed the fit's tones: a frequency or amplitude no tone can have is refused.
        const SpectralLine line{l["freq_hz"].get<double>(), l.value("amplitude", 0.0), l.value("snr_db", 0.0)};
        if (!(std::isfinite(line.freq_hz) && line.freq_hz > 0.0) || !std::isfinite(line.amplitude) ||
            !std::isfinite(line.snr_db))
          return InputError(w + ": fft_lines[" + std::to_string(a.lines.size()) +
                            "]: freq_hz = " + FormatNumber(line.freq_hz) +
                            ", amplitude = " + FormatNumber(line.amplitude) + "; required finite, freq_hz > 0");
        a.lines.push_back(line);
      }
    }
    if (j.contains("allan_family")) {
      const nlohmann::json& family = j["allan_family"];
      if (!family.is_object()) return InputError(w + ": 'allan_family' is not an object");
      // The first statistic is "allan" itself; the others follow in the file's order.
      for (const auto& [statistic, curve_json] : family.items()) {
        if (statistic == a.allan[0].statistic) continue;
        auto c = AllanCurveFromJson(curve_json, w + ".allan_family." + Clip(statistic), use);
        if (!c) return std::unexpected(c.error());
        a.allan.push_back(std::move(*c));
      }
    }
    for (auto [key, target] : {std::pair{"warnings", &a.warnings}, std::pair{"notes", &a.notes}}) {
      if (!j.contains(key)) continue;
      if (!j[key].is_array()) return InputError(w + ": '" + key + "' is not an array of strings");
      for (const auto& s : j[key]) {
        if (!s.is_string()) return InputError(w + ": '" + key + "' is not an array of strings");
        target->push_back(s.get<std::string>());
      }
    }
    if (a.sample_rate_hz <= 0.0 && a.allan[0].sample_period_s > 0) a.sample_rate_hz = 1.0 / a.allan[0].sample_period_s;
    if (!(a.sample_rate_hz > 0.0) || !std::isfinite(a.sample_rate_hz))
      return InputError(w + ": no sample rate (neither 'sample_rate_hz' nor allan.sample_period_s)");
    if (a.samples <= 0) a.samples = a.allan[0].samples;
    if (j.contains("screening"))
      if (auto ok = ReadScreening(j["screening"], w + ".screening", a); !ok) return std::unexpected(ok.error());
    return a;
  });
}

Expected<nlohmann::json> ReadJsonFile(const std::string& path) {
  auto text = ReadTextFile(path, kMaxResultTextBytes, "JSON file");
  if (!text) return std::unexpected(text.error());
  try {
    return nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    return InputError(path + ": not valid JSON: " + Clip(e.what(), 100));
  }
}

}  // namespace sn
