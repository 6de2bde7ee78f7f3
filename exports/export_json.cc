// Every channel's raw and reduced values, and the per-sensor aggregates, as JSON.
#include <cmath>

#include "exports/export_renderers.h"
#include "exports/export_text.h"

namespace sn::export_render {

ExportDocument Json(const Inputs& in, const std::vector<ReducedNoise>& sensors) {
  using export_text::JsonString;
  using export_text::Number;
  const double f_ekf = in.filter_rate_hz;
  auto si = [](ImuSensorKind k, const char* gyro_units, const char* accel_units) {
    return k == ImuSensorKind::kGyroscope ? gyro_units : accel_units;
  };
  auto entry = [&](const ReducedNoise& r) {
    std::string e = "    {\"name\": " + JsonString(r.name) + ", \"sensor\": \"" +
                    si(r.kind, "gyroscope", "accelerometer") + "\", \"units_in\": " + JsonString(r.units_in) +
                    ", \"noise_density\": " + Number(r.noise_density) + ", \"noise_density_units\": \"" +
                    si(r.kind, "rad/s/sqrt(Hz)", "m/s^2/sqrt(Hz)") + "\", \"random_walk\": " + Number(r.random_walk) +
                    ", \"random_walk_units\": \"" + si(r.kind, "rad/s^2/sqrt(Hz)", "m/s^3/sqrt(Hz)") +
                    "\", \"bias_correlation_time_s\": " + Number(r.bias_correlation_time_s) +
                    ", \"bias\": " + Number(r.bias) + ", \"turn_on_bias\": " + Number(r.turn_on_bias) +
                    ", \"discrete_noise_at_filter_rate\": " + Number(r.noise_density * std::sqrt(f_ekf)) +
                    ", \"discrete_bias_noise_at_filter_rate\": " + Number(r.random_walk * std::sqrt(f_ekf)) +
                    ", \"discrete_bias_noise_units\": \"" + si(r.kind, "rad/s^2", "m/s^3") +
                    "\", \"inflation_applied\": " + Number(r.inflation_applied) +
                    ", \"inflation_principled\": " + Number(r.inflation_walk) + ", \"mapping\": [";
    for (std::size_t i = 0; i < r.notes.size(); ++i) e += (i ? ", " : "") + JsonString(r.notes[i]);
    return e + "]}";
  };
  const ExportOptions& o = in.options;
  std::string s;
  s += "{\n  \"tool\": {\"name\": \"sensornoise\", \"version\": " + JsonString(o.tool_version) + "},\n";
  s += "  \"source\": " + JsonString(o.source) + ",\n";
  s += "  \"warnings\": [";
  for (std::size_t i = 0; i < o.model_check_failures.size(); ++i)
    s += (i ? ", " : "") + JsonString(ModelCheckWarning(o.model_check_failures[i]));
  s += "],\n";
  s += "  \"conventions\": " +
       JsonString(
           "SI units; noise_density = continuous white density N (sqrt of the two-sided PSD, ADEV = "
           "N/sqrt(tau)); random_walk = continuous bias random-walk density K (ADEV = K sqrt(tau/3)); "
           "discrete_* = value * sqrt(filter_rate_hz), the PX4/ArduPilot convention; bias = this record's "
           "bias (accelerometers: gravity removed), turn_on_bias its magnitude: one power-up, not a sigma") +
       ",\n";
  s += "  \"inflation\": " + JsonString(InflationLine(o)) + ",\n";
  s += "  \"sample_rate_hz\": " + Number(o.sample_rate_hz) + ", \"filter_rate_hz\": " + Number(f_ekf) +
       ", \"axis_policy\": \"" + AxisPolicyName(o.axis_policy) + "\",\n";
  s += "  \"channels\": [\n";
  for (std::size_t i = 0; i < in.channels.size(); ++i)
    s += entry(in.channels[i]) + (i + 1 < in.channels.size() ? ",\n" : "\n");
  s += "  ],\n  \"sensors\": [\n";
  for (std::size_t i = 0; i < sensors.size(); ++i) s += entry(sensors[i]) + (i + 1 < sensors.size() ? ",\n" : "\n");
  s += "  ]\n}\n";
  return ExportDocument{s, {}};
}

}  // namespace sn::export_render
