#include "lib/kalman/filter_export.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "lib/message_text.h"
#include "lib/units.h"

namespace sn {
namespace {

std::string Num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

const char* KindName(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "gyroscope" : "accelerometer"; }
const char* SiRate(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "rad/s" : "m/s^2"; }
const char* SiDensity(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "rad/s/sqrt(Hz)" : "m/s^2/sqrt(Hz)"; }
const char* SiWalk(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "rad/s^2/sqrt(Hz)" : "m/s^3/sqrt(Hz)"; }
const char* SiBiasRate(ImuSensorKind k) { return k == ImuSensorKind::kGyroscope ? "rad/s^2" : "m/s^3"; }

std::string JsonString(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// User text (channel names, units, the source path, the topic) in the written
// files. A comment ends at a newline, so a name holding one would start a line
// the consumer parses: control characters are escaped in comments, an XML
// comment also may not hold "--", and a YAML value is quoted when not plain.
std::string CommentText(std::string_view s) { return EscapeControl(s); }

std::string XmlCommentText(std::string_view s) {
  std::string t = EscapeControl(s);
  for (std::size_t at = t.find("--"); at != std::string::npos; at = t.find("--", at)) t.replace(at, 2, "- -");
  return t;
}

std::string YamlScalar(std::string_view s) {
  auto plain_char = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '/' || c == '_' ||
           c == '.' || c == '-';
  };
  // YAML 1.1 reads these plain words as booleans or null, not as the string.
  std::string lower(s);
  for (char& c : lower) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  bool special = false;
  for (const char* w : {"true", "false", "yes", "no", "on", "off", "y", "n", "null"}) special = special || lower == w;
  const bool plain = !s.empty() && !special && std::all_of(s.begin(), s.end(), plain_char) &&
                     ((s.front() >= 'a' && s.front() <= 'z') || (s.front() >= 'A' && s.front() <= 'Z') ||
                      s.front() == '/' || s.front() == '_');
  if (plain) return std::string(s);
  std::string out = "\"";
  for (const char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

const ReducedNoise* Find(const std::vector<ReducedNoise>& v, ImuSensorKind k) {
  for (const ReducedNoise& r : v)
    if (r.kind == k) return &r;
  return nullptr;
}

std::string Header(const std::string& comment, const ExportOptions& o, std::string_view what,
                   const std::string& close = "") {
  auto text = [&](std::string_view s) { return comment == "<!--" ? XmlCommentText(s) : CommentText(s); };
  std::string h = comment + " " + std::string(what) + " written by sensornoise";
  if (!o.tool_version.empty()) h += " " + text(o.tool_version);
  if (!o.source.empty()) h += " from " + text(o.source);
  h += close + "\n";
  h += comment + " Axis policy: " + AxisPolicyName(o.axis_policy) +
       (o.axis_policy == AxisPolicy::kWorst ? " (largest value over the axes of each sensor)"
                                            : " (RMS over the axes: the mean variance)") + close + "\n";
  return h;
}

std::string Notes(const std::string& comment, const std::vector<ReducedNoise>& channels) {
  std::string s = comment + " How the fitted terms were mapped (per channel):\n";
  for (const ReducedNoise& r : channels)
    for (const std::string& n : r.notes) s += comment + "   " + CommentText(r.name) + ": " + CommentText(n) + "\n";
  return s;
}

}  // namespace

Expected<ExportFormat> ParseExportFormat(std::string_view t) {
  if (t == "kalibr") return ExportFormat::kKalibr;
  if (t == "px4") return ExportFormat::kPx4;
  if (t == "ardupilot") return ExportFormat::kArduPilot;
  if (t == "gazebo") return ExportFormat::kGazebo;
  if (t == "json") return ExportFormat::kJson;
  return UsageError("--format " + Quote(t) + " unknown; expected kalibr, px4, ardupilot, gazebo or json");
}

const char* ExportFormatName(ExportFormat f) {
  switch (f) {
    case ExportFormat::kKalibr: return "kalibr";
    case ExportFormat::kPx4: return "px4";
    case ExportFormat::kArduPilot: return "ardupilot";
    case ExportFormat::kGazebo: return "gazebo";
    case ExportFormat::kJson: return "json";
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
    case AxisPolicy::kPerAxis: return "per_axis";
    case AxisPolicy::kWorst: return "worst";
    case AxisPolicy::kMean: return "mean";
  }
  return "unknown";
}

Status ExportOptions::Validate() const {
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0)
    return InputError("sample rate = " + Num(sample_rate_hz) + " Hz; required finite and > 0");
  if (!std::isfinite(filter_rate_hz) || filter_rate_hz <= 0.0)
    return UsageError("ExportOptions::filter_rate_hz = " + Num(filter_rate_hz) + "; required > 0");
  if (!std::isfinite(gm_random_walk_min_samples) || gm_random_walk_min_samples <= 0.0)
    return UsageError("ExportOptions::gm_random_walk_min_samples = " + Num(gm_random_walk_min_samples) +
                      "; required > 0");
  if (!std::isfinite(flicker_match_tau_s) || flicker_match_tau_s <= 0.0)
    return UsageError("ExportOptions::flicker_match_tau_s = " + Num(flicker_match_tau_s) +
                      "; required > 0");
  return {};
}

Expected<std::vector<ReducedNoise>> ReduceChannels(const std::vector<ExportChannel>& channels,
                                                   const ExportOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  if (channels.empty()) return InputError("export: no channels");
  std::vector<ReducedNoise> out;
  const double fs = o.sample_rate_hz;
  for (const ExportChannel& ch : channels) {
    const UnitScale unit = ClassifyUnits(ch.units);
    if (unit.quantity == Quantity::kOther)
      return InputError("export: channel " + Quote(ch.name) + " has units " + Quote(ch.units) +
                        "; known: rad/s, mrad/s, rad/h, deg/s, deg/h, m/s^2, g, mg, ug (refusing to guess a conversion)");
    const NoiseModel& m = ch.model;
    bool finite = std::isfinite(m.bias.value);
    for (const std::optional<Parameter>* p :
         {&m.white, &m.quantization, &m.random_walk, &m.bias_instability})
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
      r.notes.push_back("quantization Q = " + Num(q) + " " + si + "*s -> white, N^2 += 2 Q^2 fs (same per-sample "
                        "variance 2 Q^2/dt^2 at " + Num(fs) + " Hz; its MA(1) correlation is lost)");
    }
    for (std::size_t i = 0; i < m.gauss_markov.size(); ++i) {
      const double sigma = m.gauss_markov[i].sigma.value * u;
      const double t = m.gauss_markov[i].correlation_time_s.value;
      const std::string gm = "gauss_markov[" + std::to_string(i) + "] (sigma = " + Num(sigma) + " " + si +
                             ", T = " + Num(t) + " s)";
      if (t * fs >= o.gm_random_walk_min_samples) {
        const double drive = 2.0 * sigma * sigma / t;
        k2 += drive;
        r.notes.push_back(gm + " -> random walk K = sigma sqrt(2/T) = " + Num(std::sqrt(drive)) + " " +
                          SiWalk(r.kind) + " (T >> 1/rate: RRW-like for tau << T)");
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
      r.notes.push_back("bias instability B = " + Num(b) + " " + si +
                        " (no slot in any consumer) -> random walk K = " + Num(std::sqrt(kb2)) +
                        " whose AV K^2 tau/3 equals the flicker floor (2 ln2/pi) B^2 at tau = " +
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
    r.turn_on_bias = std::abs(m.bias.value * u);
    out.push_back(std::move(r));
  }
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
      a.bias_correlation_time_s = with_t > 0 ? std::exp(log_t / with_t) : 0.0;
    }
    a.gazebo_random_walk = a.random_walk;
    out.push_back(std::move(a));
  }
  return out;
}

Expected<std::string> RenderFilterExport(ExportFormat format, const std::vector<ExportChannel>& channels,
                                         const ExportOptions& o) {
  auto reduced = ReduceChannels(channels, o);
  if (!reduced) return std::unexpected(reduced.error());
  if (o.axis_policy == AxisPolicy::kPerAxis && format != ExportFormat::kJson)
    return UsageError(std::string("export --format ") + ExportFormatName(format) +
                      " takes one value per sensor; use the axis policy 'worst' or 'mean' (per_axis: json only)");
  const std::vector<ReducedNoise> sensors = AggregateAxes(*reduced, o.axis_policy);
  const ReducedNoise* gyro = Find(sensors, ImuSensorKind::kGyroscope);
  const ReducedNoise* accel = Find(sensors, ImuSensorKind::kAccelerometer);
  const double f_ekf = o.filter_rate_hz;
  std::string s;
  switch (format) {
    case ExportFormat::kKalibr: {
      s += Header("#", o, "kalibr_imu.yaml (Kalibr / OpenVINS IMU noise)");
      s += "# Conventions: continuous-time densities. noise_density = N, the white-noise density\n"
           "# (sqrt of the TWO-sided PSD; ADEV = N/sqrt(tau)) in rad/s/sqrt(Hz) or m/s^2/sqrt(Hz); a sample\n"
           "# at update_rate has std N*sqrt(update_rate). random_walk = K, the bias random-walk density\n"
           "# (ADEV = K sqrt(tau/3)) in rad/s^2/sqrt(Hz) or m/s^3/sqrt(Hz). Kalibr has no Gauss-Markov\n"
           "# slot: a GM with T >> 1/rate is written as the random walk K = sigma*sqrt(2/T).\n";
      s += Notes("#", *reduced);
      if (accel) {
        s += "accelerometer_noise_density: " + Num(accel->noise_density) + "  # m/s^2/sqrt(Hz)\n";
        s += "accelerometer_random_walk: " + Num(accel->random_walk) + "  # m/s^3/sqrt(Hz)\n";
      } else {
        s += "# no accelerometer channel: accelerometer_noise_density / accelerometer_random_walk not written\n";
      }
      if (gyro) {
        s += "gyroscope_noise_density: " + Num(gyro->noise_density) + "  # rad/s/sqrt(Hz)\n";
        s += "gyroscope_random_walk: " + Num(gyro->random_walk) + "  # rad/s^2/sqrt(Hz)\n";
      } else {
        s += "# no gyroscope channel: gyroscope_noise_density / gyroscope_random_walk not written\n";
      }
      s += "rostopic: " + YamlScalar(o.rostopic) + "\n";
      s += "update_rate: " + Num(o.sample_rate_hz) + "  # Hz\n";
      break;
    }
    case ExportFormat::kPx4:
    case ExportFormat::kArduPilot: {
      const bool px4 = format == ExportFormat::kPx4;
      s += Header("#", o, px4 ? "PX4 EKF2 IMU noise parameters" : "ArduPilot EKF3 IMU noise parameters");
      s += "# Conventions: DISCRETE values at the EKF prediction rate f_ekf = " + Num(f_ekf) +
           " Hz (dt = " + Num(1.0 / f_ekf) + " s).\n"
           "# The EKF adds (dt*NOISE)^2 to the delta-angle (delta-velocity) variance per step; a white rate of\n"
           "# density N adds N^2*dt, so NOISE = N*sqrt(f_ekf) [rad/s, m/s^2]. It adds (dt^2*B_NOISE)^2 to the\n"
           "# delta-angle (delta-velocity) bias variance; a bias random walk K adds K^2*dt^3, so\n"
           "# B_NOISE = K*sqrt(f_ekf) [rad/s^2, m/s^3]. Change f_ekf and these scale with sqrt(f_ekf).\n"
           "# These are the SENSOR's noise only: vibration and model errors usually call for larger values.\n";
      s += Notes("#", *reduced);
      const std::string set = px4 ? "param set " : "";
      const char* gn = px4 ? "EKF2_GYR_NOISE" : "EK3_GYRO_P_NSE";
      const char* gb = px4 ? "EKF2_GYR_B_NOISE" : "EK3_GBIAS_P_NSE";
      const char* an = px4 ? "EKF2_ACC_NOISE" : "EK3_ACC_P_NSE";
      const char* ab = px4 ? "EKF2_ACC_B_NOISE" : "EK3_ABIAS_P_NSE";
      const double root = std::sqrt(f_ekf);
      if (gyro) {
        s += set + gn + " " + Num(gyro->noise_density * root) + "  # rad/s\n";
        s += set + gb + " " + Num(gyro->random_walk * root) + "  # rad/s^2\n";
      } else {
        s += std::string("# no gyroscope channel: ") + gn + ", " + gb + " not written\n";
      }
      if (accel) {
        s += set + an + " " + Num(accel->noise_density * root) + "  # m/s^2\n";
        s += set + ab + " " + Num(accel->random_walk * root) + "  # m/s^3\n";
      } else {
        s += std::string("# no accelerometer channel: ") + an + ", " + ab + " not written\n";
      }
      break;
    }
    case ExportFormat::kGazebo: {
      s += Header("<!--", o, "Gazebo / RotorS IMU plugin block", " -->");
      s += "<!-- Conventions (RotorS gazebo_imu_plugin): noise density N continuous [rad/s/sqrt(Hz), m/s^2/sqrt(Hz)],\n"
           "     sample std N/sqrt(dt); the bias is a Gauss-Markov process with correlation time T and driving\n"
           "     density random_walk K (stationary std K*sqrt(T/2)): for our GM (sigma, T), K = sigma*sqrt(2/T) exactly.\n"
           "     Other slow terms are added to K in quadrature; turn_on_bias_sigma is |bias| of this one recording. -->\n";
      for (const ReducedNoise& r : *reduced)
        for (const std::string& n : r.notes) s += "<!--   " + XmlCommentText(r.name) + ": " + XmlCommentText(n) + " -->\n";
      s += "<plugin name=\"imu_plugin\" filename=\"librotors_gazebo_imu_plugin.so\">\n";
      auto block = [&](const ReducedNoise* r, const char* prefix, const char* snake) {
        if (!r) {
          s += std::string("  <!-- no ") + snake + " channel -->\n";
          return;
        }
        const bool has_t = r->bias_correlation_time_s > 0.0;
        const double t = has_t ? r->bias_correlation_time_s : 1.0e7;
        s += std::string("  <!-- ") + snake + "_noise_density [" + SiDensity(r->kind) + "] -->\n";
        s += std::string("  <") + prefix + "NoiseDensity>" + Num(r->noise_density) + "</" + prefix + "NoiseDensity>\n";
        s += std::string("  <!-- ") + snake + "_random_walk [" + SiWalk(r->kind) + "] -->\n";
        s += std::string("  <") + prefix + "RandomWalk>" + Num(r->gazebo_random_walk) + "</" + prefix + "RandomWalk>\n";
        s += std::string("  <!-- ") + snake + "_bias_correlation_time [s]" +
             (has_t ? "" : ": no slow Gauss-Markov term, a very long T makes the bias a random walk") + " -->\n";
        s += std::string("  <") + prefix + "BiasCorrelationTime>" + Num(t) + "</" + prefix + "BiasCorrelationTime>\n";
        s += std::string("  <!-- ") + snake + "_turn_on_bias_sigma [" + SiRate(r->kind) + "] -->\n";
        s += std::string("  <") + prefix + "TurnOnBiasSigma>" + Num(r->turn_on_bias) + "</" + prefix + "TurnOnBiasSigma>\n";
      };
      block(gyro, "gyroscope", "gyroscope");
      block(accel, "accelerometer", "accelerometer");
      s += "</plugin>\n";
      break;
    }
    case ExportFormat::kJson: {
      auto entry = [&](const ReducedNoise& r) {
        std::string e = "    {\"name\": " + JsonString(r.name) + ", \"sensor\": \"" + KindName(r.kind) +
                        "\", \"units_in\": " + JsonString(r.units_in) + ", \"noise_density\": " + Num(r.noise_density) +
                        ", \"noise_density_units\": \"" + SiDensity(r.kind) + "\", \"random_walk\": " +
                        Num(r.random_walk) + ", \"random_walk_units\": \"" + SiWalk(r.kind) +
                        "\", \"bias_correlation_time_s\": " + Num(r.bias_correlation_time_s) +
                        ", \"turn_on_bias\": " + Num(r.turn_on_bias) + ", \"discrete_noise_at_filter_rate\": " +
                        Num(r.noise_density * std::sqrt(f_ekf)) + ", \"discrete_bias_noise_at_filter_rate\": " +
                        Num(r.random_walk * std::sqrt(f_ekf)) + ", \"discrete_bias_noise_units\": \"" +
                        SiBiasRate(r.kind) + "\", \"mapping\": [";
        for (std::size_t i = 0; i < r.notes.size(); ++i) e += (i ? ", " : "") + JsonString(r.notes[i]);
        return e + "]}";
      };
      s += "{\n  \"tool\": {\"name\": \"sensornoise\", \"version\": " + JsonString(o.tool_version) + "},\n";
      s += "  \"source\": " + JsonString(o.source) + ",\n";
      s += "  \"conventions\": " +
           JsonString("SI units; noise_density = continuous white density N (sqrt of the two-sided PSD, ADEV = "
                      "N/sqrt(tau)); random_walk = continuous bias random-walk density K (ADEV = K sqrt(tau/3)); "
                      "discrete_* = value * sqrt(filter_rate_hz), the PX4/ArduPilot convention") + ",\n";
      s += "  \"sample_rate_hz\": " + Num(o.sample_rate_hz) + ", \"filter_rate_hz\": " + Num(f_ekf) +
           ", \"axis_policy\": \"" + AxisPolicyName(o.axis_policy) + "\",\n";
      s += "  \"channels\": [\n";
      for (std::size_t i = 0; i < reduced->size(); ++i) s += entry((*reduced)[i]) + (i + 1 < reduced->size() ? ",\n" : "\n");
      s += "  ],\n  \"sensors\": [\n";
      for (std::size_t i = 0; i < sensors.size(); ++i) s += entry(sensors[i]) + (i + 1 < sensors.size() ? ",\n" : "\n");
      s += "  ]\n}\n";
      break;
    }
  }
  return s;
}

}  // namespace sn
