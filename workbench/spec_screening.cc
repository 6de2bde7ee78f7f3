#include "workbench/spec_screening.h"
#include "lib/text_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "lib/chi_square.h"
#include "lib/message_text.h"
#include "lib/units.h"

namespace sn {
namespace {

using units::kMicroG;
using units::kRadPerDeg;
using units::kSecondsPerHour;
using units::kSqrtSecondsPerHour;

/// A unit a limit may be written in: what it measures and its factor to SI
/// (rad/s or m/s^2 based, per the figure's dimension).
struct LimitUnit {
  const char* name;
  SpecFigure figure;
  Quantity quantity;
  double to_si;
};

// N [rad/s/sqrt(Hz)] = [rad/sqrt(s)]; 1 deg/sqrt(h) = (pi/180)/60 rad/sqrt(s).
// B [rad/s]; 1 deg/h = (pi/180)/3600 rad/s. K [rad/s/sqrt(s)]; 1 deg/h/sqrt(h) =
// (pi/180)/(3600 * 60) rad/s^1.5. Accelerometers: 1 m/s/sqrt(h) = 1/60 m/s^1.5;
// 1 ug = 9.80665e-6 m/s^2; 1 m/s/h/sqrt(h) = 1/(3600 * 60) m/s^2.5.
const LimitUnit kUnits[] = {
    {"deg/sqrt(h)", SpecFigure::kWhite, Quantity::kAngularRate, kRadPerDeg / kSqrtSecondsPerHour},
    {"deg/s/sqrt(hz)", SpecFigure::kWhite, Quantity::kAngularRate, kRadPerDeg},
    {"deg/sqrt(s)", SpecFigure::kWhite, Quantity::kAngularRate, kRadPerDeg},
    {"rad/s/sqrt(hz)", SpecFigure::kWhite, Quantity::kAngularRate, 1.0},
    {"rad/sqrt(s)", SpecFigure::kWhite, Quantity::kAngularRate, 1.0},
    {"m/s/sqrt(h)", SpecFigure::kWhite, Quantity::kAcceleration, 1.0 / kSqrtSecondsPerHour},
    {"ug/sqrt(hz)", SpecFigure::kWhite, Quantity::kAcceleration, kMicroG},
    {"mg/sqrt(hz)", SpecFigure::kWhite, Quantity::kAcceleration, 1e3 * kMicroG},
    {"m/s^2/sqrt(hz)", SpecFigure::kWhite, Quantity::kAcceleration, 1.0},
    {"m/s/sqrt(s)", SpecFigure::kWhite, Quantity::kAcceleration, 1.0},
    {"deg/h", SpecFigure::kBiasInstability, Quantity::kAngularRate, kRadPerDeg / kSecondsPerHour},
    {"deg/s", SpecFigure::kBiasInstability, Quantity::kAngularRate, kRadPerDeg},
    {"rad/s", SpecFigure::kBiasInstability, Quantity::kAngularRate, 1.0},
    {"ug", SpecFigure::kBiasInstability, Quantity::kAcceleration, kMicroG},
    {"mg", SpecFigure::kBiasInstability, Quantity::kAcceleration, 1e3 * kMicroG},
    {"m/s^2", SpecFigure::kBiasInstability, Quantity::kAcceleration, 1.0},
    {"deg/h/sqrt(h)", SpecFigure::kRandomWalk, Quantity::kAngularRate,
     kRadPerDeg / (kSecondsPerHour * kSqrtSecondsPerHour)},
    {"deg/s/sqrt(s)", SpecFigure::kRandomWalk, Quantity::kAngularRate, kRadPerDeg},
    {"rad/s/sqrt(s)", SpecFigure::kRandomWalk, Quantity::kAngularRate, 1.0},
    {"m/s/h/sqrt(h)", SpecFigure::kRandomWalk, Quantity::kAcceleration, 1.0 / (kSecondsPerHour * kSqrtSecondsPerHour)},
    {"m/s^2/sqrt(s)", SpecFigure::kRandomWalk, Quantity::kAcceleration, 1.0},
};

struct FigureKey {
  const char* key;
  SpecFigure figure;
};
const FigureKey kKeys[] = {
    {"arw", SpecFigure::kWhite},
    {"vrw", SpecFigure::kWhite},
    {"noise_density", SpecFigure::kWhite},
    {"white", SpecFigure::kWhite},
    {"bias_instability", SpecFigure::kBiasInstability},
    {"rrw", SpecFigure::kRandomWalk},
    {"random_walk", SpecFigure::kRandomWalk},
};

std::string Normalized(std::string_view unit) {
  std::string out;
  for (char c : unit)
    if (c != ' ') out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  // The micro sign and "s2" spellings a datasheet may use.
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\xc2\xb5", "u"}, {"s2", "s^2"}, {"\xc2\xb0", "deg"}}) {
    for (std::size_t at = out.find(from); at != std::string::npos; at = out.find(from, at + to.size()))
      out.replace(at, from.size(), to);
  }
  // "s^^2" if the input already said s^2.
  for (std::size_t at = out.find("s^^2"); at != std::string::npos; at = out.find("s^^2")) out.replace(at, 4, "s^2");
  return out;
}

std::string UnitList(SpecFigure figure) {
  std::string out;
  for (const LimitUnit& u : kUnits)
    if (u.figure == figure) out += (out.empty() ? "" : ", ") + std::string(u.name);
  return out;
}

const char* FigureName(SpecFigure f) {
  switch (f) {
    case SpecFigure::kWhite:
      return "white noise (ARW/VRW/noise density)";
    case SpecFigure::kBiasInstability:
      return "bias instability";
    case SpecFigure::kRandomWalk:
      return "random walk (RRW)";
  }
  return "";
}

std::string Line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? "line " + std::to_string(mark.line + 1) + ": " : "";
}

Expected<double> PositiveNumber(const YAML::Node& node, const std::string& where) {
  double v = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, v) || !std::isfinite(v) || !(v > 0.0))
    return InputError(where + ": expected a positive finite number");
  return v;
}

// The limit's SI factor and quantity from its unit (one of the figure's).
Status SetUnit(SpecLimit& limit, const std::string& where) {
  const std::string normalized = Normalized(limit.unit);
  const LimitUnit* unit = nullptr;
  for (const LimitUnit& u : kUnits)
    if (normalized == u.name) unit = &u;
  if (!unit || unit->figure != limit.figure)
    return InputError(where + ": unit " + Quote(limit.unit) + " is not one of " + FigureName(limit.figure) + ": " +
                      UnitList(limit.figure));
  limit.to_si = unit->to_si;
  limit.quantity = unit->quantity;
  return {};
}

Expected<SpecLimit> ReadLimit(const std::string& signal, const std::string& key, const YAML::Node& node,
                              const std::string& source) {
  const std::string where = source + ": " + Line(node) + Clip(signal + "." + key);
  const FigureKey* figure = nullptr;
  for (const FigureKey& k : kKeys)
    if (key == k.key) figure = &k;
  if (!figure)
    return InputError(where +
                      ": unknown figure; known: arw, vrw, noise_density, white, bias_instability, rrw, "
                      "random_walk");
  if (!node.IsMap()) return InputError(where + ": expected {max: VALUE, unit: UNIT}");
  std::set<std::string> seen;
  for (const auto& kv : node) {
    const std::string k = kv.first.Scalar();
    if (k != "max" && k != "unit") return InputError(where + ": unknown key " + Quote(k) + " (max, unit)");
    if (!seen.insert(k).second) return InputError(where + ": duplicate key " + Quote(k));
  }
  if (!node["max"] || !node["unit"]) return InputError(where + ": needs both max and unit");
  SpecLimit limit;
  limit.signal = signal;
  limit.key = key;
  limit.figure = figure->figure;
  auto value = PositiveNumber(node["max"], where + ".max");
  if (!value) return std::unexpected(value.error());
  limit.value = *value;
  limit.unit = node["unit"].Scalar();
  if (auto ok = SetUnit(limit, where); !ok) return std::unexpected(ok.error());
  return limit;
}

/// Value and interval of one figure [SI], and what they rest on.
struct Estimate {
  std::optional<double> value;
  double low = 0.0, high = 0.0;
  std::string basis;
};

Estimate FromParameter(const Parameter& p, double scale, double z) {
  Estimate e;
  e.value = p.value * scale;
  const double half = std::isfinite(p.stderr_) ? z * p.stderr_ * scale : 0.0;
  e.low = std::max(0.0, *e.value - half);
  e.high = *e.value + half;
  e.basis = std::isfinite(p.stderr_) ? "fit" : "fit (no standard error: the value alone)";
  return e;
}

/// The least upper bound over the curve of factor(tau) * high(tau), high the
/// chi-square upper limit of the point at `confidence` [channel units].
std::optional<double> CurveBound(const AllanCurve& curve, double confidence, double (*factor)(double tau)) {
  std::optional<double> best;
  for (std::size_t i = 0; i < curve.size(); ++i) {
    if (!(curve.deviation[i] > 0.0) || !(curve.edf[i] > 0.0)) continue;
    auto interval = ChiSquareDeviationInterval(curve.deviation[i], curve.edf[i], 2.0 * confidence - 1.0);
    if (!interval) continue;
    const double bound = factor(curve.tau_s[i]) * interval->high;
    if (std::isfinite(bound) && (!best || bound < *best)) best = bound;
  }
  return best;
}

double WhiteFactor(double tau) { return std::sqrt(tau); }                             // AV >= N^2 / tau
double FlickerFactor(double) { return 1.0 / std::sqrt(2.0 * std::log(2.0) / M_PI); }  // AV >= (2 ln2/pi) B^2
double RandomWalkFactor(double tau) { return std::sqrt(3.0 / tau); }                  // AV >= K^2 tau / 3

Expected<Estimate> EstimateFigure(SpecFigure figure, const SpecChannelInput& c, double confidence) {
  const double z = NormalQuantile(0.5 * (1.0 + confidence));
  const NoiseModel& m = c.model;
  auto bound = [&](double (*factor)(double)) -> Expected<Estimate> {
    if (!c.allan || c.allan->size() == 0) return InputError("no Allan curve to bound an absent term");
    Estimate e;
    const auto b = CurveBound(*c.allan, confidence, factor);
    if (!b) return InputError("no Allan point with a confidence interval to bound an absent term");
    e.high = *b;
    e.basis = "Allan upper bound (term not in the model)";
    return e;
  };
  switch (figure) {
    case SpecFigure::kWhite: {
      // The effective white level at taus above a front end (white + front end),
      // the one every ARW the user reads is (lib/noise_model.h).
      const double n = EffectiveWhiteDensity(m, c.tau0_s);
      if (!(n > 0.0)) return bound(WhiteFactor);
      Parameter p{n};
      if (m.white && m.white->value > 0.0 && std::isfinite(m.white->stderr_))
        p.stderr_ = m.white->stderr_ * (n / m.white->value);  // relative error of the dominant white term
      return FromParameter(p, 1.0, z);
    }
    case SpecFigure::kBiasInstability: {
      if (m.bias_instability && m.bias_instability->value > 0.0) return FromParameter(*m.bias_instability, 1.0, z);
      // No flicker term: the datasheet figure is the read-off ADEV minimum / 0.664
      // (IEEE Std 952-1997, C.3) with the chi-square interval of that point.
      if (c.classical.bias_instability && c.allan) {
        const AllanCurve& a = *c.allan;
        for (std::size_t i = 0; i < a.size(); ++i) {
          if (a.tau_s[i] != c.classical.bias_instability_tau_s || !(a.edf[i] > 0.0)) continue;
          auto interval = ChiSquareDeviationInterval(a.deviation[i], a.edf[i], confidence);
          if (!interval) break;
          const double f = FlickerFactor(0.0);
          Estimate e;
          e.value = *c.classical.bias_instability;
          e.low = interval->low * f;
          e.high = interval->high * f;
          e.basis = "Allan read-off (ADEV minimum / 0.664; no flicker term in the model)";
          return e;
        }
      }
      return bound(FlickerFactor);
    }
    case SpecFigure::kRandomWalk:
      if (m.random_walk && m.random_walk->value > 0.0) return FromParameter(*m.random_walk, 1.0, z);
      return bound(RandomWalkFactor);
  }
  return InputError("unknown figure");
}

}  // namespace

Expected<SpecFile> ParseSpecYaml(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return InputError(source + ": not valid YAML (line " + std::to_string(e.mark.line + 1) + "): " + Clip(e.msg));
  }
  if (!root.IsMap() || root.size() == 0)
    return InputError(source +
                      ": expected a mapping of signals to limits (gyro: {arw: {max: 0.3, unit: "
                      "deg/sqrt(h)}})");
  SpecFile spec;
  spec.path = source;
  try {
    std::set<std::string> signals;
    for (const auto& kv : root) {
      if (!kv.first.IsScalar()) return InputError(source + ": " + Line(kv.first) + "a key is not a plain scalar");
      const std::string key = kv.first.Scalar();
      if (!signals.insert(key).second)
        return InputError(source + ": " + Line(kv.first) + "duplicate key " + Quote(key));
      if (key == "confidence") {
        double c = 0.0;
        if (!kv.second.IsScalar() || !YAML::convert<double>::decode(kv.second, c) || !(c > 0.0 && c < 1.0))
          return InputError(source + ": " + Line(kv.second) + "confidence: expected a number in (0, 1)");
        spec.confidence = c;
        continue;
      }
      if (!kv.second.IsMap() || kv.second.size() == 0)
        return InputError(source + ": " + Line(kv.second) + Clip(key) + ": expected a mapping of figures to limits");
      std::set<std::string> figures;
      std::set<SpecFigure> kinds;
      for (const auto& f : kv.second) {
        if (!f.first.IsScalar()) return InputError(source + ": " + Line(f.first) + "a key is not a plain scalar");
        const std::string figure = f.first.Scalar();
        if (!figures.insert(figure).second)
          return InputError(source + ": " + Line(f.first) + "duplicate key " + Quote(key + "." + figure));
        auto limit = ReadLimit(key, figure, f.second, source);
        if (!limit) return std::unexpected(limit.error());
        if (!kinds.insert(limit->figure).second)
          return InputError(source + ": " + Line(f.first) + Clip(key + "." + figure) + ": a second limit on " +
                            FigureName(limit->figure) + " for " + Clip(key));
        spec.limits.push_back(*limit);
      }
    }
  } catch (const YAML::Exception& e) {
    return InputError(source + ": " + Clip(e.msg) + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  if (spec.limits.empty()) return InputError(source + ": no limits");
  return spec;
}

Expected<SpecFile> ReadSpecFile(const std::string& path) {
  auto text = ReadTextFile(path, kMaxSmallTextBytes, "spec file");
  if (!text) return std::unexpected(text.error());
  return ParseSpecYaml(*text, path);
}

Expected<std::vector<SpecCheck>> CheckAgainstSpec(const SpecFile& spec, const SpecChannelInput& channel) {
  const std::string signal = channel.name.substr(0, channel.name.find('/'));
  std::vector<SpecCheck> out;
  if (auto ok = CheckSpecUnits(spec, signal, channel.units); !ok) return std::unexpected(ok.error());
  const UnitScale scale = ClassifyUnits(channel.units);
  for (const SpecLimit& limit : spec.limits) {
    if (limit.signal != signal) continue;
    auto e = EstimateFigure(limit.figure, channel, spec.confidence);
    if (!e) return std::unexpected(e.error().WithContext(spec.path + ": " + Clip(channel.name) + ": " + limit.key));
    // Channel units -> SI -> the limit's unit.
    const double to_limit = scale.to_si / limit.to_si;
    SpecCheck check;
    check.channel = channel.name;
    check.key = limit.key;
    check.unit = limit.unit;
    check.limit = limit.value;
    if (e->value) check.value = *e->value * to_limit;
    check.low = e->low * to_limit;
    check.high = e->high * to_limit;
    check.basis = e->basis;
    if (check.high <= check.limit) {
      check.verdict = SpecVerdict::kPass;
    } else if (check.value && check.low > check.limit) {
      check.verdict = SpecVerdict::kFail;
    } else {
      check.verdict = SpecVerdict::kInconclusive;
    }
    out.push_back(check);
  }
  return out;
}

Status CheckSpecUnits(const SpecFile& spec, const std::string& signal, const std::string& units) {
  const UnitScale scale = ClassifyUnits(units);
  for (const SpecLimit& limit : spec.limits)
    if (limit.signal == signal && scale.quantity != limit.quantity)
      return InputError(fmt::format("{}: {}: the limit {}.{} is in {}, which the signal's units {} do not measure",
                                    spec.path, Clip(signal), Clip(limit.signal), Clip(limit.key), Clip(limit.unit),
                                    Quote(units)));
  return {};
}

std::vector<std::string> SpecSignalsMissing(const SpecFile& spec, const std::vector<std::string>& signals) {
  std::vector<std::string> out;
  for (const SpecLimit& l : spec.limits)
    if (std::find(signals.begin(), signals.end(), l.signal) == signals.end() &&
        std::find(out.begin(), out.end(), l.signal) == out.end())
      out.push_back(l.signal);
  return out;
}

std::string SpecChecksSummary(const std::vector<SpecCheck>& checks) {
  std::string out;
  for (const SpecCheck& c : checks) out += (out.empty() ? "" : ", ") + c.key + " " + SpecVerdictName(c.verdict);
  return out;
}

bool AnySpecFail(const std::vector<SpecCheck>& checks) {
  return std::any_of(checks.begin(), checks.end(), [](const SpecCheck& c) { return c.verdict == SpecVerdict::kFail; });
}

Expected<SpecLimit> ParseDatasheetFigure(SpecFigure figure, const std::string& text, const std::string& where) {
  // A number immediately followed by its unit: "0.3deg/sqrt(h)", "5 deg/h".
  const std::optional<NumberWithUnit> q = SplitNumberAndUnit(text);
  if (!q) return UsageError(where + ": " + Quote(Clip(text, 40)) + " does not start with a number");
  if (!(q->value > 0.0)) return UsageError(where + ": the value must be > 0");
  SpecLimit limit;
  limit.figure = figure;
  limit.value = q->value;
  limit.unit = q->unit;
  if (auto ok = SetUnit(limit, where); !ok) return UsageError(ok.error().message);
  return limit;
}

}  // namespace sn
