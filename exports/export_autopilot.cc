// PX4 EKF2 and ArduPilot EKF3 parameter files in the ground stations' line
// grammar: one "NAME VALUE" (PX4; MAVProxy/pymavlink MAVParmDict.load) or
// "NAME,VALUE" (ArduPilot; Mission Planner ParamFile, also pymavlink) per
// line, comments only on lines of their own starting with '#'.
#include <cmath>

#include "exports/autopilot_ranges.h"
#include "exports/export_renderers.h"
#include "exports/export_text.h"

namespace sn::export_render {

ExportDocument Autopilot(const Inputs& in, bool px4) {
  using export_text::Number;
  const double f_ekf = in.filter_rate_hz;
  ExportDocument doc;
  std::string& s = doc.text;
  s += HeaderLines("#", in.options, px4 ? "PX4 EKF2 IMU noise parameters" : "ArduPilot EKF3 IMU noise parameters");
  s += "# Filter rate: f_ekf = " + Number(f_ekf) + " Hz (dt = " + Number(1.0 / f_ekf) + " s)" +
       (in.options.filter_rate_hz ? ", from --filter-rate.\n"
        : px4                     ? ", EKF2's prediction rate (EKF2_PREDICT_US = 10000 us).\n"
                                  : ", EKF3's prediction rate (EKF_TARGET_DT = 0.012 s).\n");
  s += "# Conventions: DISCRETE values at f_ekf. The EKF adds (dt*NOISE)^2 to the delta-angle\n"
       "# (delta-velocity) variance per step; a white rate of density N adds N^2*dt, so\n"
       "# NOISE = N*sqrt(f_ekf) [rad/s, m/s^2]. It adds (dt^2*B_NOISE)^2 to the delta-angle\n"
       "# (delta-velocity) bias variance; a bias random walk K adds K^2*dt^3, so\n"
       "# B_NOISE = K*sqrt(f_ekf) [rad/s^2, m/s^3]. Another f_ekf scales them with sqrt(f_ekf).\n"
       "# These are the SENSOR's noise only: vibration and model errors usually call for larger values.\n"
       "# Units per line: NOISE rad/s or m/s^2, B_NOISE rad/s^2 or m/s^3.\n";
  s += NoteLines("#", in.channels);
  const char* gn = px4 ? "EKF2_GYR_NOISE" : "EK3_GYRO_P_NSE";
  const char* gb = px4 ? "EKF2_GYR_B_NOISE" : "EK3_GBIAS_P_NSE";
  const char* an = px4 ? "EKF2_ACC_NOISE" : "EK3_ACC_P_NSE";
  const char* ab = px4 ? "EKF2_ACC_B_NOISE" : "EK3_ABIAS_P_NSE";
  const char separator = px4 ? ' ' : ',';
  const double root = std::sqrt(f_ekf);
  std::string lines;
  auto line = [&](const char* name, double value) {
    if (auto w = AutopilotRangeWarning(name, value)) {
      doc.warnings.push_back(*w);
      lines += "# WARNING: " + export_text::Comment(*w) + "\n";
    }
    lines += std::string(name) + separator + Number(value) + "\n";
  };
  if (in.gyro) {
    line(gn, in.gyro->noise_density * root);
    line(gb, in.gyro->random_walk * root);
  } else {
    lines += std::string("# no gyroscope channel: ") + gn + ", " + gb + " not written\n";
  }
  if (in.accel) {
    line(an, in.accel->noise_density * root);
    line(ab, in.accel->random_walk * root);
  } else {
    lines += std::string("# no accelerometer channel: ") + an + ", " + ab + " not written\n";
  }
  s += lines;
  return doc;
}

}  // namespace sn::export_render
