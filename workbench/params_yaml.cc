#include "workbench/params_yaml.h"
#include "lib/text_file.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <map>
#include <span>
#include <sstream>
#include <string_view>
#include <vector>

#include "lib/message_text.h"
#include "lib/noise_terms.h"

namespace sn {
namespace {

// Bounds of the values (docs/formats.md, params.yaml). Beyond them a value is
// no sensor's, and its squares (variances, Kalman covariances) overflow.
constexpr double kMaxMagnitude = 1e100;  // any value in the signal's units
constexpr double kMaxSeconds = 1e12;     // tau_c_s: 30,000 years
constexpr double kMinRateHz = 1e-9;      // sample_rate_hz
constexpr double kMaxRateHz = 1e12;
constexpr long long kMaxNodes = 1'000'000;  // a walk over aliases (&a, *a) cannot blow up

std::string Line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? "line " + std::to_string(mark.line + 1) + ": " : "";
}

std::string Join(std::span<const std::string_view> keys) {
  std::string out;
  for (std::string_view k : keys) out += (out.empty() ? "" : ", ") + std::string(k);
  return out;
}

// yaml-cpp keeps both pairs of a repeated key: operator[] finds the first,
// iteration sees both, so two readers of one file could disagree. Refused at any level.
Status CheckKeys(const YAML::Node& node, const std::string& source, const std::string& path, long long& budget) {
  if (--budget < 0)
    return InputError(source + ": too many nodes (aliases expanding beyond " + std::to_string(kMaxNodes) + ")");
  if (node.IsMap()) {
    std::map<std::string, int> seen;
    for (const auto& kv : node) {
      if (!kv.first.IsScalar())
        return InputError(source + ": " + Line(kv.first) + "a key in " + (path.empty() ? "the top level" : Clip(path)) +
                          " is not a plain scalar");
      const std::string& key = kv.first.Scalar();
      const int line = kv.first.Mark().line + 1;
      if (auto it = seen.find(key); it != seen.end())
        return InputError(source + ": " + Line(kv.first) + "duplicate key " + Quote(key) +
                          (path.empty() ? "" : " in " + Clip(path)) + " (first at line " + std::to_string(it->second) +
                          ")");
      seen.emplace(key, line);
      const std::string child = path.empty() ? key : path + "." + key;
      if (auto ok = CheckKeys(kv.second, source, child, budget); !ok) return ok;
    }
  } else if (node.IsSequence()) {
    std::size_t index = 0;
    for (const auto& item : node)
      if (auto ok = CheckKeys(item, source, path + "[" + std::to_string(index++) + "]", budget); !ok) return ok;
  }
  return {};
}

// Where a value sits, for messages: "channel gyro/x gauss_markov[0].tau_c_s".
struct Place {
  const std::string& source;
  std::string scope;  ///< "channel gyro/x", or empty at the top level
  std::string path;   ///< "gauss_markov[0].tau_c_s"
  [[nodiscard]] Place Child(std::string_view key) const {
    const bool index = !key.empty() && key.front() == '[';
    return {source, scope, path.empty() || index ? path + std::string(key) : path + "." + std::string(key)};
  }
  [[nodiscard]] std::string Name() const {
    if (scope.empty()) return path.empty() ? "the top level" : path;
    return path.empty() ? scope : scope + " " + path;
  }
  [[nodiscard]] std::unexpected<Error> Fail(const YAML::Node& node, const std::string& problem) const {
    return InputError(source + ": " + Line(node) + Clip(Name(), 120) + problem);
  }
};

Status OnlyKeys(const YAML::Node& map, std::span<const std::string_view> known, const Place& at) {
  for (const auto& kv : map) {
    const std::string& key = kv.first.Scalar();
    bool ok = false;
    for (std::string_view k : known) ok = ok || key == k;
    if (!ok)
      return InputError(at.source + ": " + Line(kv.first) + "unknown key " + Quote(key) + " in " + at.Name() +
                        "; known: " + Join(known));
  }
  return {};
}

Status OnlyKeys(const YAML::Node& map, std::initializer_list<std::string_view> known, const Place& at) {
  return OnlyKeys(map, std::span<const std::string_view>(known.begin(), known.size()), at);
}

// The keys of a channel: its units and bias, every term of lib/noise_terms.h in
// the table's order, and the metadata blocks that `fit -o` and `run` write.
// An alternative (the `alternatives` list) holds its spec, its criterion
// margin and the terms: no units, bias or metadata of its own.
std::vector<std::string_view> ChannelKeys(bool alternative) {
  std::vector<std::string_view> keys;
  if (alternative) {
    keys = {"spec", "delta_criterion"};
  } else {
    keys = {"units", "bias"};
  }
  for (std::size_t k = 0; k < kScalarNoiseTerms.size(); ++k) {
    if (k == kScalarTermsBeforeGaussMarkov) keys.push_back(kGaussMarkovBlockName);
    keys.push_back(kScalarNoiseTerms[k].name);
  }
  keys.push_back(kSinusoidBlockName);
  if (!alternative)
    for (std::string_view k :
         {std::string_view("kalman"), std::string_view("fit"), std::string_view("classical"), std::string_view("notes"),
          std::string_view("validation"), std::string_view("alternatives")})
      keys.push_back(k);
  return keys;
}

enum class Bound { kFinite, kNonNegative, kPositive };

struct Limits {
  Bound bound = Bound::kFinite;
  double min = -kMaxMagnitude;  // inclusive, used with kPositive as a floor above 0
  double max = kMaxMagnitude;   // exclusive
};

constexpr Limits kSigned{Bound::kFinite, -kMaxMagnitude, kMaxMagnitude};
constexpr Limits kLevel{Bound::kNonNegative, 0.0, kMaxMagnitude};
constexpr Limits kSeconds{Bound::kPositive, 0.0, kMaxSeconds};
constexpr Limits kFrequency{Bound::kPositive, 0.0, kMaxRateHz};
constexpr Limits kRate{Bound::kPositive, kMinRateHz, kMaxRateHz};
constexpr Limits kStderr{Bound::kNonNegative, 0.0, HUGE_VAL};  // an unidentifiable term's may be huge

std::string Rule(const Limits& l) {
  std::string r = "required finite";
  if (l.bound == Bound::kNonNegative) r += ", >= 0";
  if (l.bound == Bound::kPositive) r += l.min > 0.0 ? ", >= " + FormatNumber(l.min) : ", > 0";
  if (l.bound == Bound::kFinite) r += ", above -" + FormatNumber(l.max);
  if (std::isfinite(l.max)) r += " and below " + FormatNumber(l.max);
  return r;
}

Expected<double> Number(const YAML::Node& node, const Place& at, const Limits& limits) {
  if (!node.IsScalar()) return at.Fail(node, ": expected a number");
  double v = 0.0;
  try {
    v = node.as<double>();
  } catch (const YAML::Exception&) {
    return at.Fail(node, ": " + Quote(node.Scalar()) + " is not a number");
  }
  const bool inside = std::isfinite(v) && v < limits.max &&
                      (limits.bound == Bound::kFinite        ? v > limits.min
                       : limits.bound == Bound::kNonNegative ? v >= 0.0
                                                             : v > 0.0 && v >= limits.min);
  if (!inside) return at.Fail(node, " = " + Clip(node.Scalar(), 24) + "; " + Rule(limits));
  return v;
}

// A list item of {key: value, key_stderr: se, key_crb: bound, ...}: value and standard error of `key`.
Expected<Parameter> ItemParam(const YAML::Node& item, std::string_view key, const Limits& limits, const Place& at) {
  const YAML::Node value = item[std::string(key)];
  if (!value) return at.Fail(item, ": missing '" + std::string(key) + "'");
  auto v = Number(value, at.Child(key), limits);
  if (!v) return std::unexpected(v.error());
  Parameter p;
  p.value = *v;
  // The standard error and the Cramér-Rao bound: each >= 0 when present.
  for (auto [suffix, field] : {std::pair{"_stderr", &Parameter::stderr_}, std::pair{"_crb", &Parameter::crb}}) {
    const std::string k = std::string(key) + suffix;
    if (const YAML::Node se = item[k]) {
      auto s = Number(se, at.Child(k), kStderr);
      if (!s) return std::unexpected(s.error());
      p.*field = *s;
    }
  }
  return p;
}

// A term block {key: value, key_stderr: se, key_crb: bound}; no other key.
Expected<Parameter> Param(const YAML::Node& block, std::string_view key, const Limits& limits, const Place& at) {
  if (!block.IsMap()) return at.Fail(block, ": expected a mapping with key '" + std::string(key) + "'");
  const std::string stderr_key = std::string(key) + "_stderr";
  const std::string crb_key = std::string(key) + "_crb";
  if (auto ok = OnlyKeys(block, {key, stderr_key, crb_key}, at); !ok) return std::unexpected(ok.error());
  return ItemParam(block, key, limits, at);
}

Expected<std::string> Text(const YAML::Node& node, const Place& at) {
  if (!node.IsScalar()) return at.Fail(node, ": expected a string");
  return node.Scalar();
}

// A channel, or with `alternative` set one entry of its `alternatives` list
// (whose terms go into cm.model).
Status ReadChannel(const YAML::Node& c, const Place& at, ChannelModel& cm, AlternativeModel* alternative = nullptr) {
  if (!c.IsMap()) return at.Fail(c, ": expected a mapping of terms");
  // The metadata blocks (fit, classical, kalman, notes) are what `fit -o` and
  // `run` write beside the terms; the kalman block is recomputed from the terms.
  static const std::vector<std::string_view> kChannelKeys = ChannelKeys(false);
  static const std::vector<std::string_view> kAlternativeKeys = ChannelKeys(true);
  if (auto ok = OnlyKeys(c, alternative != nullptr ? kAlternativeKeys : kChannelKeys, at); !ok) return ok;
  NoiseModel& m = cm.model;
  for (const auto& term : c) {
    const std::string& key = term.first.Scalar();
    const YAML::Node v = term.second;
    const Place here = at.Child(key);
    Expected<Parameter> p = Parameter{};
    if (key == "kalman" || key == "classical" || key == "fit" || key == "notes") continue;
    if (alternative != nullptr && key == "spec") {
      auto spec = Text(v, here);
      if (!spec) return std::unexpected(spec.error());
      alternative->spec = *spec;
      continue;
    }
    if (alternative != nullptr && key == "delta_criterion") {
      auto delta = Number(v, here, kLevel);
      if (!delta) return std::unexpected(delta.error());
      alternative->delta_criterion = *delta;
      continue;
    }
    if (key == "alternatives") {
      if (!v.IsSequence()) return here.Fail(v, ": expected a list of models {spec, delta_criterion, terms}");
      int index = 0;
      for (const auto& item : v) {
        const Place place = here.Child("[" + std::to_string(index++) + "]");
        ChannelModel terms;
        AlternativeModel a;
        if (auto ok = ReadChannel(item, place, terms, &a); !ok) return ok;
        if (!terms.model.HasAnyNoiseTerm()) return place.Fail(item, ": an alternative model without a noise term");
        a.model = std::move(terms.model);
        cm.alternatives.push_back(std::move(a));
      }
      continue;
    }
    if (key == "validation") {
      // The run's own check of this model ({verdict, reasons}): a failing one
      // is carried into every export as a warning.
      if (!v.IsMap()) return here.Fail(v, ": expected a mapping {verdict, reasons}");
      if (auto ok = OnlyKeys(v, {"verdict", "reasons"}, here); !ok) return ok;
      auto verdict = Text(v["verdict"], here.Child("verdict"));
      if (!verdict) return std::unexpected(verdict.error());
      if (*verdict != "pass" && *verdict != "fail")
        return here.Child("verdict").Fail(v["verdict"], ": " + Quote(*verdict) + " is not pass or fail");
      if (*verdict == "fail") {
        std::string reasons;
        if (const YAML::Node r = v["reasons"]) {
          if (!r.IsSequence()) return here.Child("reasons").Fail(r, ": expected a list of sentences");
          for (const auto& sentence : r) {
            auto t = Text(sentence, here.Child("reasons"));
            if (!t) return std::unexpected(t.error());
            reasons += (reasons.empty() ? "" : "; ") + *t;
          }
        }
        cm.check_failure = reasons.empty() ? "the model check failed" : reasons;
      }
      continue;
    }
    if (key == "units") {
      auto u = Text(v, here);
      if (!u) return std::unexpected(u.error());
      cm.units = *u;
      continue;
    }
    if (const ScalarNoiseTerm* t = FindScalarNoiseTerm(key)) {
      if ((p = Param(v, t->parameter, t->may_be_negative ? kSigned : kLevel, here))) m.*t->in_model = *p;
    } else if (key == "bias") {
      if ((p = Param(v, "value", kSigned, here))) m.bias = *p;
    } else if (key == kGaussMarkovBlockName) {
      if (!v.IsSequence()) return here.Fail(v, ": expected a list of {sigma, tau_c_s}");
      int index = 0;
      for (const auto& g : v) {
        const Place item = here.Child("[" + std::to_string(index++) + "]");
        if (!g.IsMap()) return item.Fail(g, ": expected a mapping {sigma, tau_c_s}");
        // identifiable and random_walk_equivalent are written by `fit -o` (the
        // latter derived from sigma and tau_c_s, so not read).
        if (auto ok = OnlyKeys(g,
                               {"sigma", "sigma_stderr", "sigma_crb", "tau_c_s", "tau_c_s_stderr", "tau_c_s_crb",
                                "identifiable", "random_walk_equivalent"},
                               item);
            !ok)
          return ok;
        GaussMarkovTerm gm;
        auto sigma = ItemParam(g, "sigma", kLevel, item);
        if (!sigma) return std::unexpected(sigma.error());
        auto tau = ItemParam(g, "tau_c_s", kSeconds, item);
        if (!tau) return std::unexpected(tau.error());
        gm.sigma = *sigma;
        gm.correlation_time_s = *tau;
        if (const YAML::Node id = g["identifiable"]) {
          try {
            gm.identifiable = id.as<bool>();
          } catch (const YAML::Exception&) {
            return item.Child("identifiable")
                .Fail(id, ": " + Quote(id.IsScalar() ? id.Scalar() : "") + " is not true or false");
          }
        }
        if (const YAML::Node rw = g["random_walk_equivalent"]) {
          if (auto ok = Number(rw, item.Child("random_walk_equivalent"), kStderr); !ok)
            return std::unexpected(ok.error());
        }
        m.gauss_markov.push_back(gm);
      }
    } else if (key == kSinusoidBlockName) {
      if (!v.IsSequence()) return here.Fail(v, ": expected a list of {amplitude, frequency_hz}");
      int index = 0;
      for (const auto& g : v) {
        const Place item = here.Child("[" + std::to_string(index++) + "]");
        if (!g.IsMap()) return item.Fail(g, ": expected a mapping {amplitude, frequency_hz}");
        if (auto ok = OnlyKeys(g, {"amplitude", "amplitude_stderr", "amplitude_crb", "frequency_hz"}, item); !ok)
          return ok;
        auto amplitude = ItemParam(g, "amplitude", kLevel, item);
        if (!amplitude) return std::unexpected(amplitude.error());
        const YAML::Node f = g["frequency_hz"];
        if (!f) return item.Fail(g, ": missing 'frequency_hz'");
        auto frequency = Number(f, item.Child("frequency_hz"), kFrequency);
        if (!frequency) return std::unexpected(frequency.error());
        m.sinusoids.push_back(SinusoidTerm{*amplitude, *frequency});
      }
    }
    if (!p) return std::unexpected(p.error());
  }
  return {};
}

Status ReadRecording(const YAML::Node& r, const Place& at, ModelFile& file) {
  if (!r.IsMap()) return at.Fail(r, ": expected a mapping {path, sample_rate_hz, samples}");
  if (auto ok = OnlyKeys(r, {"path", "sample_rate_hz", "samples"}, at); !ok) return ok;
  if (const YAML::Node rate = r["sample_rate_hz"]) {
    auto v = Number(rate, at.Child("sample_rate_hz"), kRate);
    if (!v) return std::unexpected(v.error());
    file.sample_rate_hz = *v;
  }
  if (const YAML::Node path = r["path"]) {
    auto p = Text(path, at.Child("path"));
    if (!p) return std::unexpected(p.error());
    file.recording_path = *p;
  }
  if (const YAML::Node samples = r["samples"]) {
    const Place here = at.Child("samples");
    long long n = -1;
    try {
      if (samples.IsScalar()) n = samples.as<long long>();
    } catch (const YAML::Exception&) {
      n = -1;
    }
    if (n < 0)
      return here.Fail(samples,
                       " = " + Quote(samples.IsScalar() ? samples.Scalar() : "", 24) + "; required an integer >= 0");
    file.samples = n;
  }
  return {};
}

}  // namespace

Expected<ModelFile> ParseModelYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return InputError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + Clip(e.msg));
  }
  if (!root.IsMap()) return InputError(source + ": expected a mapping with a 'channels' key");
  ModelFile file;
  try {
    long long budget = kMaxNodes;
    if (auto ok = CheckKeys(root, source, "", budget); !ok) return std::unexpected(ok.error());
    const Place top{source, "", ""};
    // tool and conventions are what the writer puts first; sample_rate_hz at
    // the top is the short form of recording.sample_rate_hz for hand-written models.
    if (auto ok = OnlyKeys(root, {"tool", "recording", "conventions", "sample_rate_hz", "channels"}, top); !ok)
      return std::unexpected(ok.error());
    if (const YAML::Node rate = root["sample_rate_hz"]) {
      auto v = Number(rate, top.Child("sample_rate_hz"), kRate);
      if (!v) return std::unexpected(v.error());
      file.sample_rate_hz = *v;
    }
    if (const YAML::Node recording = root["recording"]) {
      if (file.sample_rate_hz && recording.IsMap() && recording["sample_rate_hz"])
        return InputError(source + ": both sample_rate_hz and recording.sample_rate_hz; give one");
      if (auto ok = ReadRecording(recording, top.Child("recording"), file); !ok) return std::unexpected(ok.error());
    }
    const YAML::Node channels = root["channels"];
    if (!channels || !channels.IsMap() || channels.size() == 0)
      return InputError(source + ": no 'channels' mapping (expected channels: {gyro/x: {...}, ...})");
    for (const auto& entry : channels) {
      ChannelModel cm;
      cm.name = entry.first.Scalar();
      const Place at{source, "channel " + Clip(cm.name), ""};
      if (cm.name.find('/') == std::string::npos || cm.name.front() == '/' || cm.name.back() == '/')
        return at.Fail(entry.first, ": channel names are <signal>/<axis>, e.g. gyro/x");
      if (auto ok = ReadChannel(entry.second, at, cm); !ok) return std::unexpected(ok.error());
      file.channels.push_back(std::move(cm));
    }
  } catch (const YAML::Exception& e) {
    return InputError(source + ": " + Clip(e.msg) + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  return file;
}

Expected<ModelFile> ReadModelFile(const std::string& path) {
  auto text = ReadTextFile(path, kMaxSmallTextBytes, "model file");
  if (!text) return std::unexpected(text.error());
  return ParseModelYaml(*text, path);
}

std::vector<ExportChannel> ExportChannelsOf(const ModelFile& file, std::vector<std::string>& check_failures) {
  std::vector<ExportChannel> channels;
  for (const ChannelModel& c : file.channels) {
    channels.push_back({c.name, c.units, c.model, c.alternatives});
    if (!c.check_failure.empty()) check_failures.push_back(c.name + " (" + c.check_failure + ")");
  }
  return channels;
}

}  // namespace sn
