// PX4 EKF2 and ArduPilot EKF3 parameter files in the ground stations' line
// grammar: one "NAME VALUE" (PX4; MAVProxy/pymavlink MAVParmDict.load) or
// "NAME,VALUE" (ArduPilot; Mission Planner ParamFile, also pymavlink) per
// line, comments only on lines of their own starting with '#'; and PX4's
// values as QGroundControl's parameter file (ParameterManager::
// readParametersFromStream: lines not starting with '#' split at tabs into
// exactly five fields, vehicle id, component id, name, value, MAV_PARAM_TYPE).
#include <cmath>
#include <sstream>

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

ExportDocument Px4Qgc(const Inputs& in) {
  ExportDocument px4 = Autopilot(in, true);
  ExportDocument doc;
  doc.warnings = px4.warnings;
  // QGroundControl's own header; it loads into the vehicle of system id 1
  // (the default MAV_SYS_ID), component 1 (MAV_COMP_ID_AUTOPILOT1); type 9 is
  // MAV_PARAM_TYPE_REAL32, PX4's type for these parameters.
  doc.text =
      "# Onboard parameters for Vehicle 1\n"
      "#\n"
      "# Stack: PX4 Pro\n"
      "#\n"
      "# QGroundControl parameter file: Vehicle-Id, Component-Id, Name, Value, Type (9 = REAL32), tab-separated.\n"
      "# Load it in QGroundControl (Vehicle Setup > Parameters > Tools > Load from file). For another\n"
      "# system id, change the first column.\n";
  std::istringstream lines(px4.text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') {
      doc.text += line + "\n";
      continue;
    }
    const auto space = line.find(' ');
    doc.text += "1\t1\t" + line.substr(0, space) + "\t" + line.substr(space + 1) + "\t9\n";
  }
  return doc;
}

ExportDocument Vins(const Inputs& in) {
  using export_text::Number;
  const double fs = in.options.sample_rate_hz;
  ExportDocument doc;
  std::string& s = doc.text;
  // VINS reads its configuration with OpenCV's cv::FileStorage, which insists
  // on its directive as the very first line.
  s += "%YAML:1.0\n";
  s += HeaderLines("#", in.options, "VINS-Mono / VINS-Fusion IMU noise (the imu block of its config)");
  s += "# Conventions: DISCRETE standard deviations at the IMU rate fs = " + Number(fs) +
       " Hz, as VINS's mid-point\n"
       "# preintegration (IntegrationBase) uses them: each step adds 0.5*gyr_n^2*dt^2 to the attitude\n"
       "# variance from the two samples it averages, where a white rate of density N adds N^2*dt, so\n"
       "# gyr_n = N*sqrt(2*fs) (acc_n likewise); it adds gyr_w^2*dt^2 to the bias variance, where a\n"
       "# bias random walk K adds K^2*dt, so gyr_w = K*sqrt(fs) (acc_w likewise). N, K as in the Kalibr\n"
       "# export. Units: acc_n m/s^2, gyr_n rad/s, acc_w m/s^3, gyr_w rad/s^2 (a bias step of w*dt).\n"
       "# These are the SENSOR's noise only: VINS's shipped configs inflate them for vibration and\n"
       "# model errors. Paste the four keys into the VINS config; g_norm and the rest stay yours.\n";
  s += NoteLines("#", in.channels);
  const double two_fs = std::sqrt(2.0 * fs), root_fs = std::sqrt(fs);
  if (in.accel) {
    s += "acc_n: " + Number(in.accel->noise_density * two_fs) + "  # m/s^2\n";
    s += "acc_w: " + Number(in.accel->random_walk * root_fs) + "  # m/s^3\n";
  } else {
    s += "# no accelerometer channel: acc_n, acc_w not written\n";
  }
  if (in.gyro) {
    s += "gyr_n: " + Number(in.gyro->noise_density * two_fs) + "  # rad/s\n";
    s += "gyr_w: " + Number(in.gyro->random_walk * root_fs) + "  # rad/s^2\n";
  } else {
    s += "# no gyroscope channel: gyr_n, gyr_w not written\n";
  }
  return doc;
}

}  // namespace sn::export_render
