#include "cli/results_json.h"

#include <cmath>
#include <fstream>

#include "cli/command.h"

namespace sn::cli {
namespace {

// JSON has no NaN: non-finite values (an interval that does not exist) are null.
nlohmann::json Numbers(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

Expected<std::vector<double>> ReadNumbers(const nlohmann::json& j, const char* key, const std::string& where,
                                          bool required = true) {
  std::vector<double> out;
  if (!j.contains(key)) {
    if (required) return InputError(where + ": missing '" + key + "'");
    return out;
  }
  if (!j[key].is_array()) return InputError(where + ": '" + key + "' is not an array");
  for (const auto& x : j[key]) out.push_back(x.is_number() ? x.get<double>() : std::nan(""));
  return out;
}

template <typename T>
std::vector<T> ReadIntegers(const nlohmann::json& j, const char* key) {
  std::vector<T> out;
  if (j.contains(key) && j[key].is_array())
    for (const auto& x : j[key]) out.push_back(x.is_number() ? x.get<T>() : T{});
  return out;
}

}  // namespace

nlohmann::json ResultsSkeleton(const RecordingInfo& recording) {
  nlohmann::json out;
  out["tool"] = {{"name", "sensornoise"}, {"version", Version()}};
  double rate = recording.signals.empty() ? 0.0 : recording.signals[0].sample_rate_hz;
  long long samples = recording.signals.empty() ? 0 : recording.signals[0].samples;
  out["recording"] = {{"path", recording.path},
                      {"size_bytes", recording.file_size_bytes},
                      {"sample_rate_hz", rate},
                      {"samples", samples},
                      {"duration_s", rate > 0 ? static_cast<double>(samples) / rate : 0.0}};
  nlohmann::json signals = nlohmann::json::array();
  for (const SignalInfo& s : recording.signals) {
    nlohmann::json js = {{"path", s.path},       {"shape", s.shape},     {"type", s.element_type},
                         {"units", s.units},     {"axes", s.axes},       {"samples", s.samples},
                         {"sample_rate_hz", s.sample_rate_hz}, {"rate_source", s.rate_source},
                         {"storage", s.storage}};
    if (s.time.present)
      js["time"] = {{"path", s.time.path},     {"nominal_period_s", s.time.nominal_period_s},
                    {"jitter_rms_s", s.time.jitter_rms_s}, {"gaps", s.time.gaps},
                    {"duplicates", s.time.duplicates}, {"out_of_order", s.time.out_of_order}};
    signals.push_back(js);
  }
  out["recording"]["signals"] = signals;
  out["channels"] = nlohmann::json::array();
  return out;
}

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

Expected<AllanCurve> AllanCurveFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) return InputError(where + ": not an object");
  AllanCurve c;
  c.statistic = j.value("statistic", std::string("oadev"));
  c.sample_period_s = j.value("sample_period_s", 0.0);
  c.samples = j.value("samples", 0LL);
  c.confidence = j.value("confidence", 0.683);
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
  c.m = ReadIntegers<long long>(j, "m");
  c.term_count = ReadIntegers<long long>(j, "term_count");
  c.alpha = ReadIntegers<int>(j, "alpha");
  if (c.tau_s.size() != c.deviation.size() || c.tau_s.empty())
    return InputError(where + ": tau_s and adev must be non-empty and of equal length");
  if (c.sample_period_s <= 0.0 && !c.m.empty() && c.m[0] > 0) c.sample_period_s = c.tau_s[0] / static_cast<double>(c.m[0]);
  return c;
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
  if (!j.is_object()) return InputError(where + ": not an object");
  PsdEstimate p;
  p.window = j.value("window", std::string("hann"));
  p.segment_samples = j.value("segment_samples", 0LL);
  p.segments_averaged = j.value("segments_averaged", 0LL);
  p.sample_rate_hz = j.value("sample_rate_hz", 0.0);
  auto f = ReadNumbers(j, "freq_hz", where);
  if (!f) return std::unexpected(f.error());
  auto d = ReadNumbers(j, "density", where);
  if (!d) return std::unexpected(d.error());
  auto e = ReadNumbers(j, "edf", where, false);
  if (!e) return std::unexpected(e.error());
  p.binned_freq_hz = *f;
  p.binned_density = *d;
  p.binned_edf = *e;
  p.binned_count = ReadIntegers<long long>(j, "count");
  if (p.binned_freq_hz.size() != p.binned_density.size())
    return InputError(where + ": freq_hz and density differ in length");
  return p;
}

nlohmann::json ScreeningToJson(const ChannelAnalysis& a) {
  const OutlierScan& o = a.outliers;
  nlohmann::json shocks = nlohmann::json::array();
  for (const Shock& s : o.shocks)
    shocks.push_back({{"first", s.first},
                      {"t_s", static_cast<double>(s.first) / a.sample_rate_hz},
                      {"duration_s", static_cast<double>(s.samples) / a.sample_rate_hz},
                      {"peak_sigma", s.peak_sigma}});
  nlohmann::json out = {
      {"resolution",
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

Expected<ChannelAnalysis> ChannelAnalysisFromJson(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("name")) return InputError(where + ": a channel needs a name");
  ChannelAnalysis a;
  a.name = j["name"].get<std::string>();
  const std::string w = where + ": channel " + a.name;
  a.units = j.value("units", std::string());
  a.sample_rate_hz = j.value("sample_rate_hz", 0.0);
  a.samples = j.value("samples", 0LL);
  a.mean = j.value("mean", 0.0);
  if (!j.contains("allan")) return InputError(w + ": no 'allan' curve");
  auto curve = AllanCurveFromJson(j["allan"], w + ".allan");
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
      a.lines.push_back(SpectralLine{l["freq_hz"].get<double>(), l.value("amplitude", 0.0), l.value("snr_db", 0.0)});
    }
  }
  if (a.sample_rate_hz <= 0.0 && a.allan[0].sample_period_s > 0) a.sample_rate_hz = 1.0 / a.allan[0].sample_period_s;
  if (a.samples <= 0) a.samples = a.allan[0].samples;
  return a;
}

Expected<nlohmann::json> ReadJsonFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) return InputError(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    return InputError(path + ": not valid JSON: " + e.what());
  }
}

}  // namespace sn::cli
