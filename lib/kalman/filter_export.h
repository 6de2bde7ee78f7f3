// Filter-parameter export (issue 5 section 4): the fitted noise model turned
// into the noise parameters of common navigation filters and simulators,
// unit-safe, each output stating its conventions. Pure functions: they return
// the file text; the CLI writes it (atomically).
//
// Common reduction (per channel, SI: rad/s for gyros, m/s^2 for accels):
//   N_eff^2 = N^2 + 2 Q^2 fs + sum_{GM: T < gm_random_walk_min_samples/fs} 2 sigma^2 T
//             (quantization folded into the white density with the same
//              per-sample variance 2 Q^2/dt^2, bias_model.h; a GM much shorter
//              than the filter's horizon is white-like, AV -> 2 sigma^2 T/tau,
//              docs/theory.md, Conventions)
//   K_eff^2 = K^2 + sum_{GM: T >= that} 2 sigma^2 / T + 3 (2 ln2/pi) B^2 / tau_B
//             (a GM with T >> 1/fs is a random walk of K = sigma sqrt(2/T) for
//              tau << T, section 2.1; bias instability B, which no consumer can
//              represent, as the random walk whose AV equals the flicker floor
//              at tau_B = flicker_match_tau_s)
//   the rate ramp (deterministic) is not exported.
// Consumers:
//   Kalibr / OpenVINS  noise_density = N_eff [u/sqrt(Hz)], random_walk = K_eff
//                      [u/s/sqrt(Hz)]: continuous-time; discrete std = N sqrt(fs).
//   PX4 EKF2           EKF2_GYR_NOISE / EKF2_ACC_NOISE = N_eff sqrt(f_ekf) [rad/s, m/s^2]
//                      (the EKF adds (dt * param)^2 to the delta-angle/velocity
//                      variance each step, and a white rate of density N gives
//                      N^2 dt there); EKF2_GYR_B_NOISE / EKF2_ACC_B_NOISE =
//                      K_eff sqrt(f_ekf) [rad/s^2, m/s^3] (the EKF adds
//                      (dt^2 * param)^2 to the delta-angle bias variance, a
//                      random walk gives K^2 dt^3).
//   ArduPilot EKF3     EK3_GYRO_P_NSE, EK3_ACC_P_NSE, EK3_GBIAS_P_NSE,
//                      EK3_ABIAS_P_NSE: the same discrete conversion at the EKF rate.
//   Gazebo / RotorS    noise density N_eff, and one GM bias slot (RotorS
//                      gazebo_imu_plugin: b' = phi b + sqrt(-K^2 T/2 expm1(-2dt/T)) w):
//                      bias_correlation_time = T of the dominant slow GM,
//                      random_walk = its sigma sqrt(2/T) (exact: RotorS's
//                      stationary variance is K^2 T/2 = sigma^2), other slow
//                      terms added in quadrature; turn_on_bias_sigma = |bias| of
//                      this recording (one power-up; a population value needs several).
//   json               every channel's raw and reduced values.
// Autopilot values are the SENSOR's noise only; users usually inflate them to
// cover vibration and model errors.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

enum class ExportFormat { kKalibr, kPx4, kArduPilot, kGazebo, kJson };
enum class AxisPolicy { kPerAxis, kWorst, kMean };
enum class ImuSensorKind { kGyroscope, kAccelerometer };

/// "kalibr" | "px4" | "ardupilot" | "gazebo" | "json"; usage error otherwise.
Expected<ExportFormat> ParseExportFormat(std::string_view text);
const char* ExportFormatName(ExportFormat format);
/// "per_axis" | "worst" | "mean"; usage error otherwise.
Expected<AxisPolicy> ParseAxisPolicy(std::string_view text);
const char* AxisPolicyName(AxisPolicy policy);

/// One channel of params.yaml: its name ("gyro/x"), units as stored and model.
struct ExportChannel {
  std::string name;
  std::string units;
  NoiseModel model;
};

struct ExportOptions {
  double sample_rate_hz = 0.0;    ///< IMU rate fs [Hz] (Kalibr update_rate; quantization folding)
  double filter_rate_hz = 100.0;  ///< EKF prediction rate f_ekf [Hz] for PX4 / ArduPilot (both default to 100 Hz)
  AxisPolicy axis_policy = AxisPolicy::kWorst;  ///< one value per sensor: worst axis or RMS mean
  std::string rostopic = "/imu0";
  /// A GM is mapped to a random walk when T >= this many sample periods, to white noise below.
  double gm_random_walk_min_samples = 10.0;
  double flicker_match_tau_s = 100.0;  ///< tau_B of the bias-instability mapping [s]
  std::string source;                  ///< e.g. the params.yaml path, quoted in the header comment
  std::string tool_version;            ///< written into the header comment
  [[nodiscard]] Status Validate() const;
};

/// A channel (or a sensor's axis aggregate) reduced to filter terms, SI units.
struct ReducedNoise {
  std::string name;                 ///< "gyro/x", or "gyro (worst of x, y, z)"
  ImuSensorKind kind = ImuSensorKind::kGyroscope;
  std::string units_in;             ///< the channel's own units
  double to_si = 1.0;               ///< factor from the channel's units to SI
  double noise_density = 0.0;       ///< N_eff [rad/s/sqrt(Hz) | m/s^2/sqrt(Hz)]
  double random_walk = 0.0;         ///< K_eff [rad/s^2/sqrt(Hz) | m/s^3/sqrt(Hz)]
  double bias_correlation_time_s = 0.0;  ///< dominant slow GM's T; 0 when none
  double gazebo_random_walk = 0.0;  ///< sqrt(dominant GM's 2 sigma^2/T + rest of K_eff^2) = K_eff
  double turn_on_bias = 0.0;        ///< |bias| [SI]
  std::vector<std::string> notes;   ///< how each term was mapped, in words
};

/// Reduces every channel (see the header comment). Input error when a
/// channel's units are unknown (known: rad/s, deg/s, deg/h, rad/h; m/s^2, m/s2,
/// g, mg), its model has no non-zero white, front-end or quantization noise (a
/// noise density of 0 makes every consumer's filter singular), or there is no
/// channel. Names and other user text are escaped in the files' comments.
Expected<std::vector<ReducedNoise>> ReduceChannels(const std::vector<ExportChannel>& channels,
                                                   const ExportOptions& options);

/// Aggregates the channels of one sensor kind under the policy (worst: the
/// largest N_eff and K_eff over the axes, T of the axis with the largest K;
/// mean: RMS of N_eff and K_eff, geometric mean of T). Empty when none.
std::vector<ReducedNoise> AggregateAxes(const std::vector<ReducedNoise>& reduced, AxisPolicy policy);

/// The text of the file in `format`. Usage error for per_axis with a
/// single-value format (kalibr, px4, ardupilot, gazebo); the errors of ReduceChannels.
Expected<std::string> RenderFilterExport(ExportFormat format, const std::vector<ExportChannel>& channels,
                                         const ExportOptions& options);

}  // namespace sn
