// Kalibr's imu.yaml (read by kalibr_common ImuParameters with PyYAML
// safe_load) and OpenVINS's kalibr_imu_chain.yaml (read by ov_core's
// YamlParser over OpenCV's cv::FileStorage: a "%YAML:1.0" first line, the
// values under imu0).
#include "exports/export_renderers.h"
#include "exports/export_text.h"

#include <tuple>

namespace sn::export_render {
namespace {

using export_text::Number;

Status CheckBothSensors(const Inputs& in, const char* consumer) {
  for (const auto& [r, kind, other] :
       {std::tuple{in.gyro, "gyroscope", "accelerometer"}, std::tuple{in.accel, "accelerometer", "gyroscope"}}) {
    if (r == nullptr)
      return InputError(std::string("export --format ") + consumer + ": the model has no " + kind + " channel, and " +
                        consumer + " needs both sensors (Kalibr stops with \"Field '" + kind +
                        "_noise_density' missing\"); give --" + (std::string(kind) == "gyroscope" ? "gyro" : "accel") +
                        "-from PARAMS.yaml with a fitted " + kind + " (this file's " + other + " is kept)");
    if (!(r->random_walk > 0.0))
      return InputError(std::string("export --format ") + consumer + ": the " + kind +
                        " random walk is 0 (the model has no bias drift term), which Kalibr refuses (\"invalid " +
                        kind + "_random_walk\"); fit a model with a random walk or Gauss-Markov term");
  }
  return {};
}

}  // namespace

Expected<ExportDocument> Kalibr(const Inputs& in, bool openvins) {
  const char* consumer = openvins ? "openvins" : "kalibr";
  if (auto ok = CheckBothSensors(in, consumer); !ok) return std::unexpected(ok.error());
  const ExportOptions& o = in.options;
  std::string s;
  // OpenCV's YAML reader insists on its directive as the very first line.
  if (openvins) s += "%YAML:1.0\n";
  s += HeaderLines("#", o,
                   openvins ? "kalibr_imu_chain.yaml (OpenVINS IMU noise, OpenCV FileStorage)"
                            : "imu.yaml (Kalibr IMU noise, kalibr_calibrate_imu_camera --imu)");
  s += "# Conventions: continuous-time densities. noise_density = N, the white-noise density\n"
       "# (sqrt of the TWO-sided PSD; ADEV = N/sqrt(tau)) in rad/s/sqrt(Hz) or m/s^2/sqrt(Hz); a sample\n"
       "# at update_rate has std N*sqrt(update_rate). random_walk = K, the bias random-walk density\n"
       "# (ADEV = K sqrt(tau/3)) in rad/s^2/sqrt(Hz) or m/s^3/sqrt(Hz). Kalibr has no Gauss-Markov\n"
       "# slot: a GM with T >> 1/rate is written as the random walk K = sigma*sqrt(2/T).\n";
  s += NoteLines("#", in.channels);
  const std::string indent = openvins ? "  " : "";
  if (openvins) s += "imu0:\n";
  s += indent + "accelerometer_noise_density: " + Number(in.accel->noise_density) + "  # m/s^2/sqrt(Hz)\n";
  s += indent + "accelerometer_random_walk: " + Number(in.accel->random_walk) + "  # m/s^3/sqrt(Hz)\n";
  s += indent + "gyroscope_noise_density: " + Number(in.gyro->noise_density) + "  # rad/s/sqrt(Hz)\n";
  s += indent + "gyroscope_random_walk: " + Number(in.gyro->random_walk) + "  # rad/s^2/sqrt(Hz)\n";
  s += indent + "rostopic: " + export_text::YamlQuoted(o.rostopic) + "\n";
  s += indent + "update_rate: " + Number(o.sample_rate_hz) + "  # Hz\n";
  if (openvins) {
    // OpenVINS reads T_i_b and time_offset beside the noise; identity and 0
    // until the camera-IMU calibration replaces them.
    s += "  # T_i_b and time_offset: identity and 0 here; the camera-IMU calibration provides them\n";
    s += "  T_i_b:\n"
         "    - [1.0, 0.0, 0.0, 0.0]\n"
         "    - [0.0, 1.0, 0.0, 0.0]\n"
         "    - [0.0, 0.0, 1.0, 0.0]\n"
         "    - [0.0, 0.0, 0.0, 1.0]\n";
    s += "  time_offset: 0.0\n";
    // VioManagerOptions and StateOptions read these too and stop when one is
    // missing: the IMU intrinsics of the "kalibr" model, identity scale and
    // misalignment (Tw, Ta), identity sensor frames (R_IMUtoGYRO,
    // R_IMUtoACC) and no g-sensitivity (Tg), until an intrinsic calibration
    // replaces them.
    s += "  # IMU intrinsics (OpenVINS's kalibr model): identity Tw, Ta, R_IMUtoGYRO, R_IMUtoACC and zero Tg,\n"
         "  # i.e. an ideal IMU; an intrinsic calibration (Kalibr's imu0 M, C_gyro_i, A) provides them\n";
    s += "  model: \"kalibr\"\n";
    const char* identity =
        "    - [1.0, 0.0, 0.0]\n"
        "    - [0.0, 1.0, 0.0]\n"
        "    - [0.0, 0.0, 1.0]\n";
    for (const char* name : {"Tw", "R_IMUtoGYRO", "Ta", "R_IMUtoACC"}) s += std::string("  ") + name + ":\n" + identity;
    s += "  Tg:\n"
         "    - [0.0, 0.0, 0.0]\n"
         "    - [0.0, 0.0, 0.0]\n"
         "    - [0.0, 0.0, 0.0]\n";
  }
  return ExportDocument{s, {}};
}

}  // namespace sn::export_render
