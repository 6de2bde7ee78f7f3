// Gazebo: the RotorS gazebo_imu_plugin block (Gazebo classic, and PX4's fork
// of it in PX4-SITL_gazebo) and the SDF <sensor type="imu"> block whose
// <noise type="gaussian"> elements gz-sim's IMU sensor reads through
// libsdformat (sdf::Noise: stddev, bias_mean, bias_stddev,
// dynamic_bias_stddev, dynamic_bias_correlation_time).
#include <cmath>

#include "exports/export_renderers.h"
#include "exports/export_text.h"

namespace sn::export_render {
namespace {

using export_text::Number;

// A pure random walk has no correlation time; both simulators then need a
// very long one, which makes their first-order bias process a random walk
// over any simulated run.
constexpr double kRandomWalkCorrelationTimeS = 1.0e7;

// The bias correlation time both simulators take: the dominant slow
// Gauss-Markov term's, or a very long one for a pure random walk.
double CorrelationTime(const ReducedNoise& r) {
  return r.bias_correlation_time_s > 0.0 ? r.bias_correlation_time_s : kRandomWalkCorrelationTimeS;
}

const char* TurnOnNote() {
  return "turn-on bias: the bias of THIS record, one power-up: one draw of the turn-on distribution, "
         "not its sigma, which needs the biases of several power-ups (their standard deviation); "
         "accelerometer: gravity removed (see the notes)";
}

}  // namespace

ExportDocument Rotors(const Inputs& in) {
  const ExportOptions& o = in.options;
  const bool px4 = o.rotors_fork == RotorsFork::kPx4;
  ExportDocument doc;
  std::string& s = doc.text;
  s += HeaderLines(
      "<!--", o, px4 ? "RotorS IMU plugin block (PX4-SITL_gazebo's fork)" : "RotorS IMU plugin block (upstream RotorS)",
      " -->");
  s += "<!-- Conventions (gazebo_imu_plugin): noise density N continuous [rad/s/sqrt(Hz), m/s^2/sqrt(Hz)],\n"
       "     sample std N/sqrt(dt); the bias is a Gauss-Markov process with correlation time T and driving\n"
       "     density random walk K (stationary std K*sqrt(T/2)): for our GM (sigma, T), K = sigma*sqrt(2/T) exactly.\n"
       "     Other slow terms are added to K in quadrature. -->\n";
  s += "<!-- " + export_text::XmlComment(TurnOnNote()) + " -->\n";
  s += NoteLines("<!--", in.channels, " -->");
  s += "<plugin name=\"rotors_gazebo_imu_plugin\" filename=\"librotors_gazebo_imu_plugin.so\">\n";
  s += "  <!-- robotNamespace and linkName MUST be filled in: without them the plugin stops (\"Please specify a\n"
       "       linkName\", \"Couldn't find specified link\"); the export options robot-namespace and link-name fill "
       "them -->\n";
  s += "  <robotNamespace>" +
       (o.robot_namespace ? export_text::XmlText(*o.robot_namespace) : std::string("FILL_IN_robot_namespace")) +
       "</robotNamespace>\n";
  s += "  <linkName>" + (o.link_name.empty() ? std::string("FILL_IN_imu_link") : export_text::XmlText(o.link_name)) +
       "</linkName>\n";
  auto block = [&](const ReducedNoise* r, const char* prefix, const char* walk_element) {
    if (!r) {
      s += std::string("  <!-- no ") + prefix + " channel: the plugin's built-in defaults apply to it -->\n";
      doc.warnings.push_back(std::string("no ") + prefix + " channel: RotorS uses its built-in defaults for it");
      return;
    }
    const bool has_t = r->bias_correlation_time_s > 0.0;
    const double t = CorrelationTime(*r);
    const std::string p = prefix;
    s += "  <" + p + "NoiseDensity>" + Number(r->noise_density) + "</" + p + "NoiseDensity>\n";
    s += "  <" + std::string(walk_element) + ">" + Number(r->gazebo_random_walk) + "</" + walk_element + ">\n";
    if (!has_t) s += "  <!-- no slow Gauss-Markov term: a very long T makes the bias a random walk -->\n";
    s += "  <" + p + "BiasCorrelationTime>" + Number(t) + "</" + p + "BiasCorrelationTime>\n";
    s += "  <" + p + "TurnOnBiasSigma>" + Number(r->turn_on_bias) + "</" + p + "TurnOnBiasSigma>\n";
  };
  s += "  <!-- gyroscope: NoiseDensity rad/s/sqrt(Hz), random walk rad/s^2/sqrt(Hz), correlation time s,\n"
       "       turn-on bias rad/s -->\n";
  // Upstream RotorS reads gyroscopeBiasRandomWalk, PX4's fork gyroscopeRandomWalk;
  // both read accelerometerRandomWalk.
  block(in.gyro, "gyroscope", px4 ? "gyroscopeRandomWalk" : "gyroscopeBiasRandomWalk");
  s += "  <!-- accelerometer: NoiseDensity m/s^2/sqrt(Hz), random walk m/s^3/sqrt(Hz), correlation time s,\n"
       "       turn-on bias m/s^2 -->\n";
  block(in.accel, "accelerometer", "accelerometerRandomWalk");
  s += "</plugin>\n";
  return doc;
}

ExportDocument Sdf(const Inputs& in) {
  const ExportOptions& o = in.options;
  const double rate = o.sample_rate_hz;
  ExportDocument doc;
  std::string& s = doc.text;
  s += HeaderLines("<!--", o, "SDF <sensor type=\"imu\"> block for gz-sim (libsdformat <noise>)", " -->");
  s += "<!-- Conventions (gz-sensors GaussianNoiseModel): stddev is the per-sample white noise std at\n"
       "     update_rate, N*sqrt(update_rate); change update_rate and it must scale with sqrt(update_rate).\n"
       "     dynamic_bias_stddev is the driving density K of the first-order bias process with correlation\n"
       "     time dynamic_bias_correlation_time = T (stationary std K*sqrt(T/2); the RotorS recursion).\n"
       "     bias_mean/bias_stddev are the turn-on bias, drawn once per run with a random sign. precision is\n"
       "     not written: the fitted quantization term is angle quantization (IEEE Std 952), folded into stddev,\n"
       "     not output rounding. The same values go to the x, y and z axes (the axis policy). -->\n";
  s += "<!-- " + export_text::XmlComment(TurnOnNote()) + " -->\n";
  s += NoteLines("<!--", in.channels, " -->");
  s += "<sensor name=\"imu_sensor\" type=\"imu\">\n";
  s += "  <always_on>true</always_on>\n";
  s += "  <update_rate>" + Number(rate) + "</update_rate>\n";
  s += "  <imu>\n";
  auto group = [&](const ReducedNoise* r, const char* element, const char* name) {
    if (!r) {
      s += std::string("    <!-- no ") + name + " channel: <" + element + "> not written (noise-free in gz-sim) -->\n";
      doc.warnings.push_back(std::string("no ") + name + " channel: gz-sim simulates it without noise");
      return;
    }
    const double t = CorrelationTime(*r);
    s += std::string("    <") + element + ">\n";
    for (const char* axis : {"x", "y", "z"}) {
      s += std::string("      <") + axis + ">\n";
      s += "        <noise type=\"gaussian\">\n";
      s += "          <mean>0.0</mean>\n";
      s += "          <stddev>" + Number(r->noise_density * std::sqrt(rate)) + "</stddev>\n";
      s += "          <bias_mean>0.0</bias_mean>\n";
      s += "          <bias_stddev>" + Number(r->turn_on_bias) + "</bias_stddev>\n";
      s += "          <dynamic_bias_stddev>" + Number(r->gazebo_random_walk) + "</dynamic_bias_stddev>\n";
      s += "          <dynamic_bias_correlation_time>" + Number(t) + "</dynamic_bias_correlation_time>\n";
      s += "        </noise>\n";
      s += std::string("      </") + axis + ">\n";
    }
    s += std::string("    </") + element + ">\n";
  };
  s += "    <!-- angular velocity: stddev rad/s, bias rad/s, dynamic_bias_stddev rad/s^2/sqrt(Hz), time s -->\n";
  group(in.gyro, "angular_velocity", "gyroscope");
  s += "    <!-- linear acceleration: stddev m/s^2, bias m/s^2, dynamic_bias_stddev m/s^3/sqrt(Hz), time s -->\n";
  group(in.accel, "linear_acceleration", "accelerometer");
  s += "  </imu>\n";
  s += "</sensor>\n";
  return doc;
}

}  // namespace sn::export_render
