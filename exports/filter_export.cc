#include "exports/filter_export.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "exports/export_renderers.h"
#include "exports/export_text.h"
#include "lib/message_text.h"
#include "lib/units.h"

namespace sn {
namespace {

std::string Num(double v) { return export_text::Number(v); }

const char* KindName(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "gyroscope" : "accelerometer"; }
const char* SiRate(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "rad/s" : "m/s^2"; }
const char* SiDensity(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "rad/s/sqrt(Hz)" : "m/s^2/sqrt(Hz)"; }
const char* SiWalk(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "rad/s^2/sqrt(Hz)" : "m/s^3/sqrt(Hz)"; }

const ReducedNoise* Find(const std::vector<ReducedNoise>& v, ImuSensorKind k) {
  for (const ReducedNoise& r : v)
    if (r.kind == k) return &r;
  return nullptr;
}

// Standard gravity (CGPM 1901; ISO 80000-3).
constexpr double kStandardGravity = 9.80665;
// A static record's accelerometer mean this close to g0 in magnitude is taken
// to hold gravity: |m| between half and one and a half g0.
constexpr double kGravityBandLow = 0.5 * kStandardGravity;
constexpr double kGravityBandHigh = 1.5 * kStandardGravity;

// The accelerometer axes' means hold gravity along the direction of their
// vector m: what is left after removing g0 m/|m| is the bias (plus the local
// gravity's departure from g0 along m, up to ~0.03 m/s^2 over the Earth).
void RemoveGravity(std::vector<ReducedNoise>& channels) {
  double m2 = 0.0;
  for (const ReducedNoise& r : channels)
    if (r.kind == ImuSensorKind::kAccelerometer) m2 += r.bias * r.bias;
  const double m = std::sqrt(m2);
  if (!(m >= kGravityBandLow && m <= kGravityBandHigh)) {
    for (ReducedNoise& r : channels)
      if (r.kind == ImuSensorKind::kAccelerometer)
        r.notes.push_back("bias " + Num(r.bias) + " m/s^2 kept as it is: the accelerometer mean |m| = " + Num(m) +
                          " m/s^2 is far from gravity, so no gravity was removed");
    return;
  }
  for (ReducedNoise& r : channels) {
    if (r.kind != ImuSensorKind::kAccelerometer) continue;
    const double gravity = kStandardGravity * r.bias / m;
    r.notes.push_back("gravity removed from the bias: mean " + Num(r.bias) + " m/s^2 - g0 m/|m| (" + Num(gravity) +
                      "; |m| = " + Num(m) + " m/s^2, g0 = 9.80665) = " + Num(r.bias - gravity) + " m/s^2");
    r.bias -= gravity;
    r.turn_on_bias = std::abs(r.bias);
  }
}

// The integrals a filter of this sensor kind carries: a gyro's angle; an
// accelerometer's velocity and position.
struct Integrals {
  std::vector<int> orders;
  std::vector<std::string> quantities;
};
Integrals IntegralsOf(ImuSensorKind k) {
  if (k == ImuSensorKind::kGyroscope) return {{1}, {"angle"}};
  return {{1, 2}, {"velocity", "position"}};
}

// The principled factors of one reduced channel for both consumer families.
void PrincipledFactors(const ExportChannel& ch, const ExportOptions& o, ReducedNoise& r) {
  const Integrals in = IntegralsOf(r.kind);
  InflationOptions io = o.inflation;
  io.white_like_samples = o.gm_random_walk_min_samples;
  auto one = [&](bool gazebo, double& factor, std::string& reasoning) {
    auto inflation = InflationFor(ch.model, ch.alternatives, ConsumerModel(r, gazebo), o.sample_rate_hz, in.orders,
                                  in.quantities, io);
    if (inflation) {
      factor = inflation->factor;
      reasoning = inflation->reasoning;
    } else {
      factor = 0.0;
      reasoning = "no principled factor: " + inflation.error().message;
    }
  };
  one(false, r.inflation_walk, r.inflation_walk_reasoning);
  if (r.bias_correlation_time_s > 0.0) {
    one(true, r.inflation_gm, r.inflation_gm_reasoning);
  } else {
    r.inflation_gm = r.inflation_walk;
    r.inflation_gm_reasoning = r.inflation_walk_reasoning;
  }
}

// Scales every channel's noise density and random walk by the factor the
// options ask for (exports/inflation.h: one factor on both keeps the filter's
// gain and scales its covariance), and says so in its notes.
void ApplyInflation(std::vector<ReducedNoise>& channels, bool gazebo, const ExportOptions& o) {
  for (ReducedNoise& r : channels) {
    const double principled = gazebo ? r.inflation_gm : r.inflation_walk;
    const std::string& why = gazebo ? r.inflation_gm_reasoning : r.inflation_walk_reasoning;
    double a = 1.0;
    std::string note;
    switch (o.inflation_mode) {
      case InflationMode::kNone:
        note = "not inflated (--inflate none); the principled factor: " + why;
        break;
      case InflationMode::kAuto:
        a = principled > 0.0 ? principled : 1.0;
        note = "inflated x" + Num(a) + " (--inflate auto): " + why;
        break;
      case InflationMode::kFactor:
        a = o.inflation_factor;
        note = "inflated x" + Num(a) + " (--inflate " + Num(a) + ", the user's factor); the principled factor: " + why;
        break;
    }
    r.noise_density *= a;
    r.random_walk *= a;
    r.gazebo_random_walk *= a;
    r.inflation_applied = a;
    r.notes.push_back(note);
  }
}

}  // namespace

NoiseModel ConsumerModel(const ReducedNoise& r, bool gazebo) {
  NoiseModel m;
  const double u = r.to_si > 0.0 ? r.to_si : 1.0;
  m.white = Parameter{r.noise_density / u};
  const double k = (gazebo ? r.gazebo_random_walk : r.random_walk) / u;
  if (k > 0.0) {
    if (gazebo && r.bias_correlation_time_s > 0.0) {
      // RotorS's GM bias slot: stationary variance K^2 T / 2 (filter_export.h).
      m.gauss_markov.push_back(
          {Parameter{k * std::sqrt(r.bias_correlation_time_s / 2.0)}, Parameter{r.bias_correlation_time_s}, true});
    } else {
      m.random_walk = Parameter{k};
    }
  }
  return m;
}

Status ParseInflation(std::string_view t, ExportOptions& o) {
  if (t == "none") {
    o.inflation_mode = InflationMode::kNone;
    return {};
  }
  if (t == "auto") {
    o.inflation_mode = InflationMode::kAuto;
    return {};
  }
  const std::optional<double> v = ParsePositiveNumber(t);
  if (!v || *v > 1e6) return UsageError("--inflate " + Quote(t) + ": expected auto, none or a factor in (0, 1e6]");
  o.inflation_mode = InflationMode::kFactor;
  o.inflation_factor = *v;
  return {};
}

Expected<ExportFormat> ParseExportFormat(std::string_view t) {
  if (t == "kalibr") return ExportFormat::kKalibr;
  if (t == "px4") return ExportFormat::kPx4;
  if (t == "ardupilot") return ExportFormat::kArduPilot;
  if (t == "openvins") return ExportFormat::kOpenVins;
  if (t == "vins") return ExportFormat::kVins;
  if (t == "px4-qgc") return ExportFormat::kPx4Qgc;
  if (t == "gazebo") return ExportFormat::kGazebo;
  if (t == "sdf") return ExportFormat::kSdf;
  if (t == "json") return ExportFormat::kJson;
  if (t == "gtsam") return ExportFormat::kGtsam;
  return UsageError("--format " + Quote(t) +
                    " unknown; expected kalibr, openvins, vins, px4, px4-qgc, ardupilot, gtsam, gazebo, sdf or json");
}

const char* ExportFormatName(ExportFormat f) {
  switch (f) {
    case ExportFormat::kKalibr:
      return "kalibr";
    case ExportFormat::kOpenVins:
      return "openvins";
    case ExportFormat::kVins:
      return "vins";
    case ExportFormat::kPx4Qgc:
      return "px4-qgc";
    case ExportFormat::kSdf:
      return "sdf";
    case ExportFormat::kGtsam:
      return "gtsam";
    case ExportFormat::kPx4:
      return "px4";
    case ExportFormat::kArduPilot:
      return "ardupilot";
    case ExportFormat::kGazebo:
      return "gazebo";
    case ExportFormat::kJson:
      return "json";
  }
  return "unknown";
}

Expected<AxisPolicy> ParseAxisPolicy(std::string_view t) {
  if (t == "per_axis") return AxisPolicy::kPerAxis;
  if (t == "worst") return AxisPolicy::kWorst;
  if (t == "mean") return AxisPolicy::kMean;
  return UsageError("axis policy " + Quote(t) + " unknown; expected per_axis, worst or mean");
}

const char* AxisPolicyName(AxisPolicy p) {
  switch (p) {
    case AxisPolicy::kPerAxis:
      return "per_axis";
    case AxisPolicy::kWorst:
      return "worst";
    case AxisPolicy::kMean:
      return "mean";
  }
  return "unknown";
}

Expected<RotorsFork> ParseRotorsFork(std::string_view t) {
  if (t == "upstream") return RotorsFork::kUpstream;
  if (t == "px4") return RotorsFork::kPx4;
  return UsageError("--rotors-fork " + Quote(t) + " unknown; expected upstream or px4");
}

// EKF2 predicts every EKF2_PREDICT_US = 10000 us (PX4 parameter reference);
// EKF3 every EKF_TARGET_DT = 0.012 s (AP_NavEKF3_core.h).
double FilterRateFor(ExportFormat format, const ExportOptions& o) {
  if (o.filter_rate_hz) return *o.filter_rate_hz;
  return format == ExportFormat::kArduPilot ? 1.0 / 0.012 : 100.0;
}

Status ExportOptions::Validate() const {
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0)
    return InputError("sample rate = " + Num(sample_rate_hz) + " Hz; required finite and > 0");
  if (filter_rate_hz && (!std::isfinite(*filter_rate_hz) || *filter_rate_hz <= 0.0))
    return UsageError("ExportOptions::filter_rate_hz = " + Num(*filter_rate_hz) + "; required > 0");
  if (!std::isfinite(gm_random_walk_min_samples) || gm_random_walk_min_samples <= 0.0)
    return UsageError("ExportOptions::gm_random_walk_min_samples = " + Num(gm_random_walk_min_samples) +
                      "; required > 0");
  if (!std::isfinite(flicker_match_tau_s) || flicker_match_tau_s <= 0.0)
    return UsageError("ExportOptions::flicker_match_tau_s = " + Num(flicker_match_tau_s) + "; required > 0");
  // Text the files carry outside comments (Kalibr's and OpenVINS's rostopic,
  // RotorS's and SDF's link and namespace): a control character or invalid
  // UTF-8 there is read back differently by OpenCV, PyYAML or an XML parser,
  // or not at all, so it is refused rather than escaped into another name.
  for (const auto& [name, text] : {std::pair<const char*, const std::string*>{"rostopic", &rostopic},
                                   {"link name", &link_name},
                                   {"robot namespace", robot_namespace ? &*robot_namespace : nullptr}}) {
    if (text == nullptr) continue;
    const bool control = std::any_of(text->begin(), text->end(), [](char c) {
      const auto u = static_cast<unsigned char>(c);
      return u < 0x20 || u == 0x7f;
    });
    if (control || !IsValidUtf8(*text))
      return UsageError(std::string("the ") + name + " " + Quote(EscapeControl(*text)) + " holds " +
                        (control ? "a control character" : "invalid UTF-8") +
                        ", which the consumer's parser would read as another name; give plain text");
  }
  if (inflation_mode == InflationMode::kFactor && !(std::isfinite(inflation_factor) && inflation_factor > 0.0))
    return UsageError("ExportOptions::inflation_factor = " + Num(inflation_factor) + "; required finite and > 0");
  return inflation.Validate();
}

Expected<std::vector<ReducedNoise>> ReduceChannels(const std::vector<ExportChannel>& channels, const ExportOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  if (channels.empty()) return InputError("export: no channels");
  std::vector<ReducedNoise> out;
  const double fs = o.sample_rate_hz;
  for (const ExportChannel& ch : channels) {
    const UnitScale unit = ClassifyUnits(ch.units);
    if (unit.quantity == Quantity::kOther)
      return InputError(
          "export: channel " + Quote(ch.name) + " has units " + Quote(ch.units) +
          "; known: rad/s, mrad/s, rad/h, deg/s, deg/h, m/s^2, g, mg, ug (refusing to guess a conversion)");
    const NoiseModel& m = ch.model;
    bool finite = std::isfinite(m.bias.value);
    for (const std::optional<Parameter>* p : {&m.white, &m.quantization, &m.random_walk, &m.bias_instability})
      if (p->has_value()) finite = finite && std::isfinite((*p)->value) && (*p)->value >= 0.0;
    if (m.rate_ramp) finite = finite && std::isfinite(m.rate_ramp->value);  // a slope may be negative
    for (const GaussMarkovTerm& gm : m.gauss_markov)
      finite = finite && std::isfinite(gm.sigma.value) && gm.sigma.value >= 0.0 &&
               std::isfinite(gm.correlation_time_s.value) && gm.correlation_time_s.value > 0.0;
    if (!finite)
      return InputError("export: channel " + Quote(ch.name) + " has a non-finite or negative model parameter");
    // Every consumer's measurement noise is the noise density: zero makes its
    // filter singular (innovation variance 0), so a zero or absent white level is refused.
    if (!HasMeasurementNoise(m, 1.0 / fs))
      return InputError("export: channel " + Quote(ch.name) +
                        " has no non-zero white, front-end or quantization noise: a noise density of 0 makes a "
                        "consumer's filter singular");
    ReducedNoise r;
    r.name = ch.name;
    r.kind = unit.quantity == Quantity::kAngularRate ? ImuSensorKind::kGyroscope : ImuSensorKind::kAccelerometer;
    r.units_in = ch.units;
    r.to_si = unit.to_si;
    const double u = unit.to_si;
    const std::string si = SiRate(r.kind);
    double n2 = 0.0, k2 = 0.0, dominant_drive = 0.0;
    if (m.white) {
      const double n = m.white->value * u;
      n2 += n * n;
      r.notes.push_back("white N = " + Num(n) + " " + SiDensity(r.kind) + " -> noise density");
    }
    if (m.quantization) {
      const double q = m.quantization->value * u;
      n2 += 2.0 * q * q * fs;
      r.notes.push_back("quantization Q = " + Num(q) + " " + si +
                        "*s -> white, N^2 += 2 Q^2 fs (same per-sample "
                        "variance 2 Q^2/dt^2 at " +
                        Num(fs) + " Hz; its MA(1) correlation is lost)");
    }
    for (std::size_t i = 0; i < m.gauss_markov.size(); ++i) {
      const double sigma = m.gauss_markov[i].sigma.value * u;
      const double t = m.gauss_markov[i].correlation_time_s.value;
      const std::string gm =
          "gauss_markov[" + std::to_string(i) + "] (sigma = " + Num(sigma) + " " + si + ", T = " + Num(t) + " s)";
      if (t * fs >= o.gm_random_walk_min_samples) {
        const double drive = 2.0 * sigma * sigma / t;
        k2 += drive;
        r.notes.push_back(gm + " -> random walk K = sigma sqrt(2/T) = " + Num(std::sqrt(drive)) + " " + SiWalk(r.kind) +
                          " (T >> 1/rate: RRW-like for tau << T)");
        if (drive > dominant_drive) {
          dominant_drive = drive;
          r.bias_correlation_time_s = t;
        }
      } else {
        // The sampled AR(1)'s zero-frequency level (docs/theory.md, "Front end"): the
        // effective white level every consumer's noise density stands for.
        n2 += WhiteEquivalentSquared(m.gauss_markov[i], 1.0 / fs) * u * u;
        r.notes.push_back(gm + " -> white, N^2 += tau0 sigma^2 (1 + phi)/(1 - phi) (T < " +
                          Num(o.gm_random_walk_min_samples) + " samples: a front end, white for tau >> T)");
      }
    }
    if (m.random_walk) {
      const double k = m.random_walk->value * u;
      k2 += k * k;
      r.notes.push_back("random walk K = " + Num(k) + " " + SiWalk(r.kind) + " -> random walk");
    }
    if (m.bias_instability) {
      const double b = m.bias_instability->value * u;
      const double kb2 = 3.0 * (2.0 * std::numbers::ln2 / std::numbers::pi) * b * b / o.flicker_match_tau_s;
      k2 += kb2;
      r.notes.push_back("bias instability B = " + Num(b) + " " + si + " (no slot in any consumer) -> random walk K = " +
                        Num(std::sqrt(kb2)) + " whose AV K^2 tau/3 equals the flicker floor (2 ln2/pi) B^2 at tau = " +
                        Num(o.flicker_match_tau_s) + " s");
    }
    if (m.rate_ramp) r.notes.push_back("rate ramp (deterministic) not exported");
    r.noise_density = std::sqrt(n2);
    if (!(r.noise_density > 0.0) || !std::isfinite(r.noise_density))
      return InputError("export: channel " + Quote(ch.name) + " has noise density " + Num(r.noise_density) +
                        "; required finite and > 0 (a consumer's filter is singular without measurement noise)");
    // A random walk of 0 is legitimate (no bias drift modelled): consumers take
    // it as a constant bias, and their filters stay regular.
    r.random_walk = std::sqrt(k2);
    if (!std::isfinite(r.random_walk))
      return InputError("export: channel " + Quote(ch.name) + " has random walk " + Num(r.random_walk) +
                        "; required finite");
    r.gazebo_random_walk = r.random_walk;
    r.bias = m.bias.value * u;
    r.turn_on_bias = std::abs(r.bias);
    PrincipledFactors(ch, o, r);
    out.push_back(std::move(r));
  }
  RemoveGravity(out);
  return out;
}

std::vector<ReducedNoise> AggregateAxes(const std::vector<ReducedNoise>& reduced, AxisPolicy policy) {
  std::vector<ReducedNoise> out;
  for (ImuSensorKind kind : {ImuSensorKind::kGyroscope, ImuSensorKind::kAccelerometer}) {
    std::vector<const ReducedNoise*> axes;
    for (const ReducedNoise& r : reduced)
      if (r.kind == kind) axes.push_back(&r);
    if (axes.empty()) continue;
    if (policy == AxisPolicy::kPerAxis) {
      for (const ReducedNoise* r : axes) out.push_back(*r);
      continue;
    }
    ReducedNoise a;
    a.kind = kind;
    a.units_in = axes.front()->units_in;
    std::string names;
    for (const ReducedNoise* r : axes) names += (names.empty() ? "" : ", ") + r->name;
    a.name = std::string(KindName(kind)) + " (" + AxisPolicyName(policy) + " of " + names + ")";
    if (policy == AxisPolicy::kWorst) {
      const ReducedNoise* walk_axis = axes.front();
      for (const ReducedNoise* r : axes) {
        a.noise_density = std::max(a.noise_density, r->noise_density);
        a.random_walk = std::max(a.random_walk, r->random_walk);
        a.turn_on_bias = std::max(a.turn_on_bias, r->turn_on_bias);
        if (r->turn_on_bias >= a.turn_on_bias) a.bias = r->bias;
        if (r->random_walk > walk_axis->random_walk) walk_axis = r;
      }
      a.bias_correlation_time_s = walk_axis->bias_correlation_time_s;
    } else {
      double n2 = 0.0, k2 = 0.0, b2 = 0.0, log_t = 0.0;
      int with_t = 0;
      for (const ReducedNoise* r : axes) {
        n2 += r->noise_density * r->noise_density;
        k2 += r->random_walk * r->random_walk;
        b2 += r->turn_on_bias * r->turn_on_bias;
        if (r->bias_correlation_time_s > 0.0) {
          log_t += std::log(r->bias_correlation_time_s);
          ++with_t;
        }
      }
      const double count = static_cast<double>(axes.size());
      a.noise_density = std::sqrt(n2 / count);
      a.random_walk = std::sqrt(k2 / count);
      a.turn_on_bias = std::sqrt(b2 / count);
      a.bias = a.turn_on_bias;
      a.bias_correlation_time_s = with_t > 0 ? std::exp(log_t / with_t) : 0.0;
    }
    a.gazebo_random_walk = a.random_walk;
    // Each axis carries its own factor already; the sensor's is the largest.
    for (const ReducedNoise* r : axes) {
      a.inflation_walk = std::max(a.inflation_walk, r->inflation_walk);
      a.inflation_gm = std::max(a.inflation_gm, r->inflation_gm);
      a.inflation_applied = std::max(a.inflation_applied, r->inflation_applied);
    }
    out.push_back(std::move(a));
  }
  return out;
}

namespace export_render {

std::string ModelCheckWarning(const std::string& failure) {
  return failure +
         ": this model FAILS its own check on the recording, so a filter given these values is not "
         "consistent with the sensor (over- or under-confident); refit it (another model, a longer record) before use";
}

std::string InflationLine(const ExportOptions& o) {
  const std::string mode = o.inflation_mode == InflationMode::kNone   ? "none (the sensor's own values)"
                           : o.inflation_mode == InflationMode::kAuto ? "auto (the principled factor of each channel)"
                                                                      : Num(o.inflation_factor) + " (the user's)";
  return "Inflation: " + mode + ". The principled factor (per channel in the notes): the smallest on the noise " +
         "density and random walk whose predicted drift bounds the fitted model at its " +
         Num(100.0 * o.inflation.confidence) + " % upper bound and the close alternatives over horizons " +
         Num(o.inflation.horizon_from_s) + " to " + Num(o.inflation.horizon_to_s) +
         " s (export --horizon FROM:TO, default 1:600; docs/robotics.md, Inflation)";
}

std::string HeaderLines(const std::string& comment, const ExportOptions& o, std::string_view what,
                        const std::string& close) {
  auto text = [&](std::string_view t) {
    return comment == "<!--" ? export_text::XmlComment(t) : export_text::Comment(t);
  };
  std::string h = comment + " " + std::string(what) + " written by sensornoise";
  if (!o.tool_version.empty()) h += " " + text(o.tool_version);
  if (!o.source.empty()) h += " from " + text(o.source);
  h += close + "\n";
  for (const std::string& failure : o.model_check_failures)
    h += comment + " WARNING: " + text(ModelCheckWarning(failure)) + close + "\n";
  h += comment + " " + text(InflationLine(o)) + close + "\n";
  h += comment + " Axis policy: " + AxisPolicyName(o.axis_policy) +
       (o.axis_policy == AxisPolicy::kWorst ? " (largest value over the axes of each sensor)"
                                            : " (RMS over the axes: the mean variance)") +
       close + "\n";
  return h;
}

std::string NoteLines(const std::string& comment, const std::vector<ReducedNoise>& channels, const std::string& close) {
  auto text = [&](std::string_view t) {
    return comment == "<!--" ? export_text::XmlComment(t) : export_text::Comment(t);
  };
  std::string s = comment + " How the fitted terms were mapped (per channel):" + close + "\n";
  for (const ReducedNoise& r : channels)
    for (const std::string& n : r.notes) s += comment + "   " + text(r.name) + ": " + text(n) + close + "\n";
  return s;
}

}  // namespace export_render

Expected<ExportDocument> RenderFilterExport(ExportFormat format, const std::vector<ExportChannel>& channels,
                                            const ExportOptions& o) {
  auto reduced = ReduceChannels(channels, o);
  if (!reduced) return std::unexpected(reduced.error());
  if (o.axis_policy == AxisPolicy::kPerAxis && format != ExportFormat::kJson)
    return UsageError(std::string("export --format ") + ExportFormatName(format) +
                      " takes one value per sensor; use the axis policy 'worst' or 'mean' (per_axis: json only)");
  ApplyInflation(*reduced, format == ExportFormat::kGazebo || format == ExportFormat::kSdf, o);
  const std::vector<ReducedNoise> sensors = AggregateAxes(*reduced, o.axis_policy);
  const export_render::Inputs in{*reduced, Find(sensors, ImuSensorKind::kGyroscope),
                                 Find(sensors, ImuSensorKind::kAccelerometer), o, FilterRateFor(format, o)};
  auto document = [&]() -> Expected<ExportDocument> {
    switch (format) {
      case ExportFormat::kKalibr:
        return export_render::Kalibr(in, false);
      case ExportFormat::kOpenVins:
        return export_render::Kalibr(in, true);
      case ExportFormat::kVins:
        return export_render::Vins(in);
      case ExportFormat::kPx4:
        return export_render::Autopilot(in, true);
      case ExportFormat::kPx4Qgc:
        return export_render::Px4Qgc(in);
      case ExportFormat::kArduPilot:
        return export_render::Autopilot(in, false);
      case ExportFormat::kGtsam:
        return export_render::Gtsam(in);
      case ExportFormat::kGazebo:
        return export_render::Rotors(in);
      case ExportFormat::kSdf:
        return export_render::Sdf(in);
      case ExportFormat::kJson:
        return export_render::Json(in, sensors);
    }
    return UsageError("export: unknown format");
  }();
  if (document)
    for (const std::string& failure : o.model_check_failures)
      document->warnings.push_back(export_render::ModelCheckWarning(failure));
  return document;
}

}  // namespace sn
