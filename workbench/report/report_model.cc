#include "workbench/report/report_model.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lib/noise_terms.h"

namespace sn::report {
namespace {

// ordered_json keeps the file's key order (signals, options and timings print as written).
using json = nlohmann::ordered_json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Parsing context: every failure names the JSON path ("channels[2].allan.adev").
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[nodiscard]] std::unexpected<Error> Fail(const std::string& path, const std::string& what) const {
    return InputError(fmt::format("{}: {}: {}", source_, path, what));
  }

  static const json* Find(const json& object, const char* key) {
    if (!object.is_object()) return nullptr;
    const auto it = object.find(key);
    if (it == object.end() || it->is_null()) return nullptr;
    return &*it;
  }

  Expected<std::string> String(const json& object, const char* key, const std::string& path, bool required) const {
    const json* v = Find(object, key);
    if (v == nullptr) {
      if (required) return Fail(path + "." + key, "missing (required)");
      return std::string();
    }
    if (!v->is_string()) return Fail(path + "." + key, "expected a string");
    return v->get<std::string>();
  }

  Expected<std::optional<double>> Number(const json& object, const char* key, const std::string& path) const {
    const json* v = Find(object, key);
    if (v == nullptr) return std::optional<double>();
    if (!v->is_number()) return Fail(path + "." + key, "expected a number");
    return std::optional<double>(v->get<double>());
  }

  Expected<std::optional<long long>> Integer(const json& object, const char* key, const std::string& path) const {
    const json* v = Find(object, key);
    if (v == nullptr) return std::optional<long long>();
    if (v->is_number_integer() || v->is_number_unsigned()) {
      return std::optional<long long>(v->get<long long>());
    }
    if (v->is_number_float() && std::floor(v->get<double>()) == v->get<double>()) {
      return std::optional<long long>(static_cast<long long>(v->get<double>()));
    }
    return Fail(path + "." + key, "expected an integer");
  }

  Expected<std::vector<double>> Numbers(const json& object, const char* key, const std::string& path,
                                        bool required) const {
    const json* v = Find(object, key);
    if (v == nullptr) {
      if (required) return Fail(path + "." + key, "missing (required)");
      return std::vector<double>();
    }
    if (!v->is_array()) return Fail(path + "." + key, "expected an array of numbers");
    std::vector<double> out;
    out.reserve(v->size());
    for (std::size_t i = 0; i < v->size(); ++i) {
      const json& e = (*v)[i];
      if (e.is_null()) {
        out.push_back(kNaN);
      } else if (e.is_number()) {
        out.push_back(e.get<double>());
      } else {
        return Fail(fmt::format("{}.{}[{}]", path, key, i), "expected a number");
      }
    }
    return out;
  }

  // {"x": 1.0, "x_stderr": 0.1} -> Parameter.
  Expected<std::optional<Parameter>> Param(const json& object, const char* key, const std::string& path) const {
    auto value = Number(object, key, path);
    if (!value) return std::unexpected(value.error());
    if (!value->has_value()) return std::optional<Parameter>();
    Parameter p;
    p.value = **value;
    const std::string stderr_key = std::string(key) + "_stderr";
    auto se = Number(object, stderr_key.c_str(), path);
    if (!se) return std::unexpected(se.error());
    if (se->has_value()) p.stderr_ = **se;
    return std::optional<Parameter>(p);
  }

  // A term object like "white": {"density": ..., "density_stderr": ...}.
  Expected<std::optional<Parameter>> Term(const json& model, const char* term, const char* key,
                                          const std::string& path) const {
    const json* t = Find(model, term);
    if (t == nullptr) return std::optional<Parameter>();
    const std::string term_path = path + "." + term;
    if (!t->is_object()) return Fail(term_path, "expected an object");
    auto p = Param(*t, key, term_path);
    if (!p) return p;
    if (!p->has_value()) return Fail(term_path + "." + key, "missing (required in this term)");
    return p;
  }

 private:
  std::string source_;
};

std::string ScalarText(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "null";
  if (v.is_number_float()) return fmt::format("{:.6g}", v.get<double>());
  return v.dump();
}

// Flattens an object (or a scalar, as one row keyed `prefix`) into key/value rows.
void Flatten(const json& v, const std::string& prefix, std::vector<KeyValue>& out) {
  if (v.is_object()) {
    for (const auto& [key, value] : v.items()) {
      Flatten(value, prefix.empty() ? key : prefix + "." + key, out);
    }
    return;
  }
  if (v.is_array()) {
    const bool scalars = std::all_of(v.begin(), v.end(), [](const json& e) { return !e.is_object() && !e.is_array(); });
    if (scalars && v.size() <= 16) {
      std::string text;
      for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + ScalarText(v[i]);
      out.push_back({prefix, "[" + text + "]"});
    } else if (scalars) {
      out.push_back({prefix, fmt::format("[{} values]", v.size())});
    } else {
      for (std::size_t i = 0; i < v.size(); ++i) Flatten(v[i], fmt::format("{}[{}]", prefix, i), out);
    }
    return;
  }
  out.push_back({prefix.empty() ? "value" : prefix, ScalarText(v)});
}

std::vector<KeyValue> Flattened(const json* v) {
  std::vector<KeyValue> out;
  if (v != nullptr) Flatten(*v, "", out);
  return out;
}

// Drops the "[N values]" rows of long arrays (curves, autocorrelation sequences):
// they are figures, not table cells.
std::vector<KeyValue> WithoutLongArrays(std::vector<KeyValue> rows) {
  std::erase_if(rows, [](const KeyValue& kv) {
    return kv.value.size() > 8 && kv.value.front() == '[' && kv.value.ends_with(" values]");
  });
  return rows;
}

Expected<DeviationCurve> ReadCurve(const Reader& r, const json& object, const std::string& path,
                                   const char* deviation_key) {
  if (!object.is_object()) return r.Fail(path, "expected an object");
  DeviationCurve c;
  auto tau = r.Numbers(object, "tau_s", path, true);
  if (!tau) return std::unexpected(tau.error());
  auto dev = r.Numbers(object, deviation_key, path, true);
  if (!dev) return std::unexpected(dev.error());
  auto low = r.Numbers(object, "adev_low", path, false);
  if (!low) return std::unexpected(low.error());
  auto high = r.Numbers(object, "adev_high", path, false);
  if (!high) return std::unexpected(high.error());
  auto edf = r.Numbers(object, "edf", path, false);
  if (!edf) return std::unexpected(edf.error());
  auto statistic = r.String(object, "statistic", path, false);
  if (!statistic) return std::unexpected(statistic.error());
  if (!statistic->empty()) c.statistic = *statistic;
  c.tau_s = std::move(*tau);
  c.deviation = std::move(*dev);
  c.low = std::move(*low);
  c.high = std::move(*high);
  c.edf = std::move(*edf);
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {deviation_key, &c.deviation}, {"adev_low", &c.low}, {"adev_high", &c.high}, {"edf", &c.edf}};
  for (const auto& [key, values] : arrays) {
    if (values->empty() && key != deviation_key) continue;
    if (values->size() != c.tau_s.size()) {
      return r.Fail(fmt::format("{}.{}", path, key),
                    fmt::format("{} values, tau_s has {}", values->size(), c.tau_s.size()));
    }
  }
  if (c.low.empty() != c.high.empty()) {
    return r.Fail(path, "adev_low and adev_high must be given together");
  }
  return c;
}

Expected<NoiseModel> ReadNoiseModel(const Reader& r, const json& m, const std::string& path) {
  if (!m.is_object()) return r.Fail(path, "expected an object");
  NoiseModel model;
  for (const ScalarNoiseTerm& t : kScalarNoiseTerms) {
    auto p = r.Term(m, std::string(t.name).c_str(), std::string(t.parameter).c_str(), path);
    if (!p) return std::unexpected(p.error());
    model.*t.in_model = *p;
  }
  auto bias = r.Term(m, "bias", "value", path);
  if (!bias) return std::unexpected(bias.error());
  if (bias->has_value()) model.bias = **bias;
  if (const json* gm = Reader::Find(m, "gauss_markov")) {
    if (!gm->is_array()) return r.Fail(path + ".gauss_markov", "expected an array");
    for (std::size_t i = 0; i < gm->size(); ++i) {
      const std::string p = fmt::format("{}.gauss_markov[{}]", path, i);
      const json& e = (*gm)[i];
      if (!e.is_object()) return r.Fail(p, "expected an object");
      GaussMarkovTerm term;
      auto sigma = r.Param(e, "sigma", p);
      if (!sigma) return std::unexpected(sigma.error());
      auto tau = r.Param(e, "tau_c_s", p);
      if (!tau) return std::unexpected(tau.error());
      if (!sigma->has_value()) return r.Fail(p + ".sigma", "missing (required in this term)");
      if (!tau->has_value()) return r.Fail(p + ".tau_c_s", "missing (required in this term)");
      term.sigma = **sigma;
      term.correlation_time_s = **tau;
      if (const json* id = Reader::Find(e, "identifiable")) {
        if (!id->is_boolean()) return r.Fail(p + ".identifiable", "expected true or false");
        term.identifiable = id->get<bool>();
      }
      model.gauss_markov.push_back(term);
    }
  }
  if (const json* tones = Reader::Find(m, "sinusoid")) {
    if (!tones->is_array()) return r.Fail(path + ".sinusoid", "expected an array");
    for (std::size_t i = 0; i < tones->size(); ++i) {
      const std::string p = fmt::format("{}.sinusoid[{}]", path, i);
      const json& e = (*tones)[i];
      if (!e.is_object()) return r.Fail(p, "expected an object");
      auto amplitude = r.Param(e, "amplitude", p);
      if (!amplitude) return std::unexpected(amplitude.error());
      auto frequency = r.Number(e, "frequency_hz", p);
      if (!frequency) return std::unexpected(frequency.error());
      if (!amplitude->has_value()) return r.Fail(p + ".amplitude", "missing (required in this term)");
      if (!frequency->has_value() || !(**frequency > 0.0)) return r.Fail(p + ".frequency_hz", "missing or not > 0");
      model.sinusoids.push_back(SinusoidTerm{**amplitude, **frequency});
    }
  }
  return model;
}

Expected<ChannelResult> ReadChannel(const Reader& r, const json& c, const std::string& path) {
  if (!c.is_object()) return r.Fail(path, "expected an object");
  ChannelResult ch;
  auto name = r.String(c, "name", path, true);
  if (!name) return std::unexpected(name.error());
  if (name->empty()) return r.Fail(path + ".name", "empty");
  ch.name = *name;
  auto units = r.String(c, "units", path, true);
  if (!units) return std::unexpected(units.error());
  ch.units = *units;
  const json* allan = Reader::Find(c, "allan");
  if (allan == nullptr) return r.Fail(path + ".allan", "missing (required)");
  auto curve = ReadCurve(r, *allan, path + ".allan", "adev");
  if (!curve) return std::unexpected(curve.error());
  ch.allan = std::move(*curve);

  if (const json* psd = Reader::Find(c, "psd")) {
    const std::string p = path + ".psd";
    if (!psd->is_object()) return r.Fail(p, "expected an object");
    auto f = r.Numbers(*psd, "freq_hz", p, true);
    if (!f) return std::unexpected(f.error());
    auto d = r.Numbers(*psd, "density", p, true);
    if (!d) return std::unexpected(d.error());
    if (f->size() != d->size()) {
      return r.Fail(p + ".density", fmt::format("{} values, freq_hz has {}", d->size(), f->size()));
    }
    ch.psd = PsdCurve{std::move(*f), std::move(*d)};
  }
  if (const json* lines = Reader::Find(c, "fft_lines")) {
    const std::string p = path + ".fft_lines";
    if (!lines->is_array()) return r.Fail(p, "expected an array");
    std::vector<FftLine> out;
    for (std::size_t i = 0; i < lines->size(); ++i) {
      const std::string lp = fmt::format("{}[{}]", p, i);
      FftLine line;
      auto f = r.Number((*lines)[i], "freq_hz", lp);
      if (!f) return std::unexpected(f.error());
      if (!f->has_value()) return r.Fail(lp + ".freq_hz", "missing");
      auto a = r.Number((*lines)[i], "amplitude", lp);
      if (!a) return std::unexpected(a.error());
      auto s = r.Number((*lines)[i], "snr_db", lp);
      if (!s) return std::unexpected(s.error());
      line.freq_hz = **f;
      line.amplitude = a->value_or(kNaN);
      line.snr_db = s->value_or(kNaN);
      out.push_back(line);
    }
    ch.fft_lines = std::move(out);
  }
  if (const json* warnings = Reader::Find(c, "warnings")) {
    if (!warnings->is_array()) return r.Fail(path + ".warnings", "expected an array of strings");
    for (const json& w : *warnings) ch.warnings.push_back(ScalarText(w));
  }
  if (const json* m = Reader::Find(c, "noise_model")) {
    auto model = ReadNoiseModel(r, *m, path + ".noise_model");
    if (!model) return std::unexpected(model.error());
    ch.noise_model = std::move(*model);
  }
  if (const json* cl = Reader::Find(c, "classical")) {
    const std::string p = path + ".classical";
    if (!cl->is_object()) return r.Fail(p, "expected an object");
    ClassicalReadOff ro;
    struct Field {
      const char* key;
      std::optional<double>* value;
      const char* tau_key;
      double* tau;
    };
    const Field fields[] = {{"N", &ro.n, "N_tau_s", &ro.n_tau_s},
                            {"B", &ro.b, "B_tau_s", &ro.b_tau_s},
                            {"K", &ro.k, "K_tau_s", &ro.k_tau_s}};
    for (const Field& f : fields) {
      auto v = r.Number(*cl, f.key, p);
      if (!v) return std::unexpected(v.error());
      *f.value = *v;
      auto t = r.Number(*cl, f.tau_key, p);
      if (!t) return std::unexpected(t.error());
      if (t->has_value()) *f.tau = **t;
    }
    ch.classical = ro;
  }
  if (const json* v = Reader::Find(c, "validation")) {
    const std::string p = path + ".validation";
    if (!v->is_object()) return r.Fail(p, "expected an object");
    ValidationResult val;
    auto verdict = r.String(*v, "verdict", p, false);
    if (!verdict) return std::unexpected(verdict.error());
    val.verdict = *verdict;
    if (const json* reasons = Reader::Find(*v, "reasons")) {
      if (!reasons->is_array()) return r.Fail(p + ".reasons", "expected an array of strings");
      for (std::size_t i = 0; i < reasons->size(); ++i) {
        if (!(*reasons)[i].is_string()) {
          return r.Fail(fmt::format("{}.reasons[{}]", p, i), "expected a string");
        }
        val.reasons.push_back((*reasons)[i].get<std::string>());
      }
    }
    const std::pair<const char*, std::optional<double>*> nis[] = {
        {"nis_mean", &val.nis_mean}, {"nis_low", &val.nis_low}, {"nis_high", &val.nis_high}};
    for (const auto& [key, slot] : nis) {
      auto n = r.Number(*v, key, p);
      if (!n) return std::unexpected(n.error());
      *slot = *n;
    }
    if (const json* after = Reader::Find(*v, "allan_after")) {
      auto curve = ReadCurve(r, *after, p + ".allan_after", "adev");
      if (!curve) return std::unexpected(curve.error());
      val.allan_after = std::move(*curve);
    }
    if (const json* white = Reader::Find(*v, "predicted_white")) {
      auto curve = ReadCurve(r, *white, p + ".predicted_white", "adev");
      if (!curve) return std::unexpected(curve.error());
      val.predicted_white = std::move(*curve);
    }
    if (const json* band = Reader::Find(*v, "corrected_band")) {
      const std::string bp = p + ".corrected_band";
      if (!band->is_object()) return r.Fail(bp, "expected an object");
      auto tau = r.Numbers(*band, "tau_s", bp, true);
      if (!tau) return std::unexpected(tau.error());
      auto low = r.Numbers(*band, "accept_low", bp, true);
      if (!low) return std::unexpected(low.error());
      auto high = r.Numbers(*band, "accept_high", bp, true);
      if (!high) return std::unexpected(high.error());
      if (low->size() != tau->size() || high->size() != tau->size()) {
        return r.Fail(bp, fmt::format("accept_low/accept_high have {}/{} values, tau_s has {}", low->size(),
                                      high->size(), tau->size()));
      }
      val.corrected_band.tau_s = std::move(*tau);
      val.corrected_band.low = std::move(*low);
      val.corrected_band.high = std::move(*high);
    }
    auto confidence = r.Number(*v, "nis_confidence", p);
    if (!confidence) return std::unexpected(confidence.error());
    val.nis_confidence = *confidence;
    if (const json* accept = Reader::Find(*v, "nis_accept")) {
      if (!accept->is_array() || accept->size() != 2) {
        return r.Fail(p + ".nis_accept", "expected [low, high]");
      }
      if ((*accept)[0].is_number()) val.nis_accept_low = (*accept)[0].get<double>();
      if ((*accept)[1].is_number()) val.nis_accept_high = (*accept)[1].get<double>();
    }
    if (const json* notes = Reader::Find(*v, "notes")) {
      if (!notes->is_array()) return r.Fail(p + ".notes", "expected an array of strings");
      for (const json& n : *notes) val.notes.push_back(ScalarText(n));
    }
    val.whiteness = WithoutLongArrays(Flattened(Reader::Find(*v, "whiteness")));
    static constexpr const char* kConsumed[] = {"verdict",   "reasons",     "notes",          "nis_mean",
                                                "nis_low",   "nis_high",    "nis_confidence", "nis_accept",
                                                "whiteness", "allan_after", "predicted_white"};
    json rest = json::object();
    for (const auto& [key, value] : v->items()) {
      if (std::find(std::begin(kConsumed), std::end(kConsumed), key) == std::end(kConsumed)) rest[key] = value;
    }
    val.other = WithoutLongArrays(Flattened(&rest));
    ch.validation = std::move(val);
  }
  if (const json* fit = Reader::Find(c, "fit"); fit != nullptr && fit->is_object()) {
    if (const json* q = Reader::Find(*fit, "quality"); q != nullptr && q->is_object()) {
      const std::string p = path + ".fit.quality";
      FitQualityCurve fq;
      auto ratio = r.Numbers(*q, "ratio", p, true);
      if (!ratio) return std::unexpected(ratio.error());
      auto low = r.Numbers(*q, "accept_low", p, true);
      if (!low) return std::unexpected(low.error());
      auto high = r.Numbers(*q, "accept_high", p, true);
      if (!high) return std::unexpected(high.error());
      if (ratio->size() != ch.allan.tau_s.size() || low->size() != ratio->size() || high->size() != ratio->size())
        return r.Fail(p, "ratio, accept_low and accept_high must have one value per tau of allan.tau_s");
      fq.tau_s = ch.allan.tau_s;
      fq.ratio = std::move(*ratio);
      fq.low = std::move(*low);
      fq.high = std::move(*high);
      for (auto [key, slot] : {std::pair{"worst_ratio", &fq.worst_ratio}, std::pair{"worst_tau_s", &fq.worst_tau_s},
                               std::pair{"outside", &fq.outside}, std::pair{"judged", &fq.judged}}) {
        auto v = r.Number(*q, key, p);
        if (!v) return std::unexpected(v.error());
        *slot = *v;
      }
      ch.fit_quality = std::move(fq);
    }
  }
  return ch;
}

Expected<ReportData> ReadRoot(const Reader& r, const json& root) {
  if (!root.is_object()) return r.Fail("$", "expected a JSON object at the top level");
  ReportData data;
  const json* tool = Reader::Find(root, "tool");
  if (tool == nullptr) return r.Fail("tool", "missing (required)");
  if (!tool->is_object()) return r.Fail("tool", "expected an object");
  auto tool_name = r.String(*tool, "name", "tool", false);
  if (!tool_name) return std::unexpected(tool_name.error());
  if (!tool_name->empty()) data.tool_name = *tool_name;
  auto version = r.String(*tool, "version", "tool", false);
  if (!version) return std::unexpected(version.error());
  data.tool_version = *version;

  const json* rec = Reader::Find(root, "recording");
  if (rec == nullptr) return r.Fail("recording", "missing (required)");
  if (!rec->is_object()) return r.Fail("recording", "expected an object");
  auto path = r.String(*rec, "path", "recording", false);
  if (!path) return std::unexpected(path.error());
  data.recording.path = *path;
  auto sha = r.String(*rec, "sha256", "recording", false);
  if (!sha) return std::unexpected(sha.error());
  data.recording.sha256 = *sha;
  auto size = r.Integer(*rec, "size_bytes", "recording");
  if (!size) return std::unexpected(size.error());
  data.recording.size_bytes = *size;
  auto samples = r.Integer(*rec, "samples", "recording");
  if (!samples) return std::unexpected(samples.error());
  data.recording.samples = *samples;
  auto rate = r.Number(*rec, "sample_rate_hz", "recording");
  if (!rate) return std::unexpected(rate.error());
  data.recording.sample_rate_hz = *rate;
  auto duration = r.Number(*rec, "duration_s", "recording");
  if (!duration) return std::unexpected(duration.error());
  data.recording.duration_s = *duration;
  if (const json* signals = Reader::Find(*rec, "signals")) {
    if (!signals->is_array()) return r.Fail("recording.signals", "expected an array");
    for (const json& s : *signals) {
      std::vector<KeyValue> rows;
      if (s.is_object()) {
        Flatten(s, "", rows);
      } else {
        rows.push_back({"name", ScalarText(s)});
      }
      data.recording.signals.push_back(std::move(rows));
    }
  }
  data.recording.timestamp_quality = Flattened(Reader::Find(*rec, "timestamp_quality"));

  const json* channels = Reader::Find(root, "channels");
  if (channels == nullptr) return r.Fail("channels", "missing (required)");
  if (!channels->is_array()) return r.Fail("channels", "expected an array");
  if (channels->empty()) return r.Fail("channels", "empty; nothing to report");
  for (std::size_t i = 0; i < channels->size(); ++i) {
    auto ch = ReadChannel(r, (*channels)[i], fmt::format("channels[{}]", i));
    if (!ch) return std::unexpected(ch.error());
    data.channels.push_back(std::move(*ch));
  }

  if (const json* prov = Reader::Find(root, "provenance")) {
    if (!prov->is_object()) return r.Fail("provenance", "expected an object");
    Provenance p;
    if (const json* cmd = Reader::Find(*prov, "command_line")) {
      if (cmd->is_string()) {
        p.command_line = cmd->get<std::string>();
      } else if (cmd->is_array()) {
        for (std::size_t i = 0; i < cmd->size(); ++i) {
          p.command_line += (i ? " " : "") + ScalarText((*cmd)[i]);
        }
      } else {
        return r.Fail("provenance.command_line", "expected a string or an array of strings");
      }
    }
    p.options = Flattened(Reader::Find(*prov, "options"));
    p.timings_s = Flattened(Reader::Find(*prov, "timings_s"));
    data.provenance = std::move(p);
  }
  if (const json* exports = Reader::Find(root, "exports")) {
    if (!exports->is_object()) return r.Fail("exports", "expected an object");
    for (const auto& [format, text] : exports->items()) {
      if (text.is_null()) continue;
      data.exports[format] = text.is_string() ? text.get<std::string>() : text.dump(2);
    }
  }
  return data;
}

}  // namespace

std::string StatisticName(std::string_view statistic) {
  if (statistic == "oadev") return "overlapping Allan deviation";
  if (statistic == "adev") return "Allan deviation";
  if (statistic == "mdev") return "modified Allan deviation";
  if (statistic == "ohdev") return "overlapping Hadamard deviation";
  if (statistic == "hdev") return "Hadamard deviation";
  if (statistic == "totdev") return "total deviation";
  return std::string(statistic);
}

std::string ChannelResult::Signal() const {
  const auto slash = name.rfind('/');
  return slash == std::string::npos ? name : name.substr(0, slash);
}

std::string ChannelResult::Axis() const {
  const auto slash = name.rfind('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

std::vector<std::string> ReportData::Signals() const {
  std::vector<std::string> out;
  for (const ChannelResult& c : channels) {
    const std::string s = c.Signal();
    if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
  }
  return out;
}

std::vector<const ChannelResult*> ReportData::ChannelsOf(std::string_view signal) const {
  std::vector<const ChannelResult*> out;
  for (const ChannelResult& c : channels) {
    if (c.Signal() == signal) out.push_back(&c);
  }
  return out;
}

Expected<ReportData> ParseResults(std::string_view json_text, std::string_view source) {
  const Reader reader{std::string(source)};
  json root;
  try {
    root = json::parse(json_text.begin(), json_text.end());
  } catch (const json::exception& e) {
    return InputError(fmt::format("{}: not valid JSON: {}", source, e.what()));
  }
  try {
    return ReadRoot(reader, root);
  } catch (const json::exception& e) {
    // Unexpected shapes that slipped through the typed readers (e.g. out-of-range integers).
    return InputError(fmt::format("{}: {}", source, e.what()));
  }
}

Expected<ReportData> ReadResults(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return InputError(fmt::format("{}: cannot open for reading", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return InputError(fmt::format("{}: read error", path.string()));
  return ParseResults(text.str(), path.string());
}

}  // namespace sn::report
