// Filter-parameter export: the fitted noise model turned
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
//              tau << T, docs/theory.md, "Conventions"; bias instability B, which no consumer can
//              represent, as the random walk whose AV equals the flicker floor
//              at tau_B = flicker_match_tau_s)
//   the rate ramp (deterministic) is not exported.
// Consumers:
//   Kalibr / OpenVINS  noise_density = N_eff [u/sqrt(Hz)], random_walk = K_eff
//                      [u/s/sqrt(Hz)]: continuous-time; discrete std = N sqrt(fs).
//   VINS-Mono/Fusion   acc_n, gyr_n = N_eff sqrt(2 fs), acc_w, gyr_w = K_eff sqrt(fs): DISCRETE stds
//                      at the IMU rate, as its mid-point preintegration uses them
//                      (IntegrationBase: each step's attitude variance 0.5 gyr_n^2 dt^2 from the
//                      two samples it averages, where a white rate of density N gives N^2 dt;
//                      the bias's gyr_w^2 dt^2, where a random walk K gives K^2 dt).
//   PX4 EKF2           EKF2_GYR_NOISE / EKF2_ACC_NOISE = N_eff sqrt(f_ekf) [rad/s, m/s^2]
//                      (the EKF adds (dt * param)^2 to the delta-angle/velocity
//                      variance each step, and a white rate of density N gives
//                      N^2 dt there); EKF2_GYR_B_NOISE / EKF2_ACC_B_NOISE =
//                      K_eff sqrt(f_ekf) [rad/s^2, m/s^3] (the EKF adds
//                      (dt^2 * param)^2 to the delta-angle bias variance, a
//                      random walk gives K^2 dt^3).
//                      px4: "NAME VALUE" lines; px4-qgc: QGroundControl's parameter file
//                      (tab-separated vehicle id, component id, name, value, MAV_PARAM_TYPE).
//   ArduPilot EKF3     EK3_GYRO_P_NSE, EK3_ACC_P_NSE, EK3_GBIAS_P_NSE,
//                      EK3_ABIAS_P_NSE: the same discrete conversion at the EKF rate.
//   GTSAM              the IMU metadata line of its IMUKittiExampleGPS: continuous N as
//                      Accelerometer/GyroscopeSigma (PreintegrationParams covariances sigma^2 I),
//                      the bias's per-sample std K sqrt(dt), dt (exports/export_gtsam.cc).
//   Gazebo / RotorS    gazebo_imu_plugin block: noise density N_eff, and one GM bias slot
//                      (b' = phi b + sqrt(-K^2 T/2 expm1(-2dt/T)) w): bias_correlation_time
//                      = T of the dominant slow GM, random walk = K_eff (for that GM exactly
//                      sigma sqrt(2/T): RotorS's stationary variance K^2 T/2 = sigma^2).
//                      Element names of upstream RotorS (gyroscopeBiasRandomWalk,
//                      accelerometerRandomWalk) or of PX4's fork (gyroscopeRandomWalk).
//   SDF <imu> noise    gz-sim / libsdformat <noise type="gaussian"> per axis: stddev =
//                      N_eff sqrt(update_rate) (a per-sample std), dynamic_bias_stddev = K_eff and
//                      dynamic_bias_correlation_time = T (gz-sensors applies the RotorS
//                      recursion above to them), bias_mean 0 and bias_stddev = this record's
//                      bias (the turn-on draw; see below).
//   Turn-on bias       one record is one power-up: its bias is ONE draw of the turn-on
//                      distribution, not its sigma (that needs the biases of several
//                      power-ups). An accelerometer's static record also holds gravity: its
//                      mean vector m is taken as gravity along m, and g0 m/|m| is removed
//                      (g0 = 9.80665 m/s^2, so the local gravity's departure from g0 stays in).
//   json               every channel's raw and reduced values.
// Autopilot values are the SENSOR's noise only; users usually inflate them to
// cover vibration and model errors.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "exports/inflation.h"
#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

enum class ExportFormat { kKalibr, kOpenVins, kVins, kPx4, kPx4Qgc, kArduPilot, kGtsam, kGazebo, kSdf, kJson };
/// Every format, in the order the help text and Python list them.
inline constexpr ExportFormat kExportFormats[] = {
    ExportFormat::kKalibr,    ExportFormat::kOpenVins, ExportFormat::kVins,   ExportFormat::kPx4, ExportFormat::kPx4Qgc,
    ExportFormat::kArduPilot, ExportFormat::kGtsam,    ExportFormat::kGazebo, ExportFormat::kSdf, ExportFormat::kJson};
enum class RotorsFork { kUpstream, kPx4 };
enum class AxisPolicy { kPerAxis, kWorst, kMean };
enum class ImuSensorKind { kGyroscope, kAccelerometer };

/// "kalibr" | "openvins" | "vins" | "px4" | "px4-qgc" | "ardupilot" | "gtsam" | "gazebo" | "sdf" | "json"; usage
/// error otherwise.
Expected<ExportFormat> ParseExportFormat(std::string_view text);
const char* ExportFormatName(ExportFormat format);
/// "per_axis" | "worst" | "mean"; usage error otherwise.
Expected<AxisPolicy> ParseAxisPolicy(std::string_view text);
const char* AxisPolicyName(AxisPolicy policy);
/// "upstream" | "px4"; usage error otherwise.
Expected<RotorsFork> ParseRotorsFork(std::string_view text);

/// One channel of params.yaml: its name ("gyro/x"), units as stored and model.
struct ExportChannel {
  std::string name;
  std::string units;
  NoiseModel model;
  std::vector<AlternativeModel> alternatives;  ///< the selection's close runners-up (exports/inflation.h)
};

/// What the export does with the principled factor (exports/inflation.h),
/// which every file states either way: none keeps the sensor's own values.
enum class InflationMode { kNone, kAuto, kFactor };

struct ExportOptions {
  double sample_rate_hz = 0.0;  ///< IMU rate fs [Hz] (Kalibr update_rate; quantization folding)
  /// EKF prediction rate f_ekf [Hz] for px4 / ardupilot / json; unset = the consumer's own (FilterRateFor).
  std::optional<double> filter_rate_hz;
  AxisPolicy axis_policy = AxisPolicy::kWorst;     ///< one value per sensor: worst axis or RMS mean
  std::string rostopic = "/imu0";                  ///< kalibr / openvins
  RotorsFork rotors_fork = RotorsFork::kUpstream;  ///< gazebo: whose element names
  std::string link_name;  ///< gazebo: <linkName>; "" = a placeholder that says it must be filled
  /// gazebo: <robotNamespace>; unset = a placeholder, "" = none (RotorS takes an empty one)
  std::optional<std::string> robot_namespace;
  /// A GM is mapped to a random walk when T >= this many sample periods, to white noise below.
  double gm_random_walk_min_samples = 10.0;
  double flicker_match_tau_s = 100.0;  ///< tau_B of the bias-instability mapping [s]
  /// One line per channel whose model fails its own check on the recording
  /// ("gyro/x: ..."): written into every file as a WARNING comment (JSON:
  /// "warnings") and returned among the document's warnings.
  std::vector<std::string> model_check_failures;
  InflationMode inflation_mode = InflationMode::kNone;
  double inflation_factor = 1.0;  ///< kFactor: the user's factor (>= 1 not required, > 0)
  InflationOptions inflation;     ///< horizons and confidence of the principled factor
  std::string source;             ///< e.g. the params.yaml path, quoted in the header comment
  std::string tool_version;       ///< written into the header comment
  [[nodiscard]] Status Validate() const;
};

/// A channel (or a sensor's axis aggregate) reduced to filter terms, SI units.
struct ReducedNoise {
  std::string name;  ///< "gyro/x", or "gyro (worst of x, y, z)"
  ImuSensorKind kind = ImuSensorKind::kGyroscope;
  std::string units_in;                  ///< the channel's own units
  double to_si = 1.0;                    ///< factor from the channel's units to SI
  double noise_density = 0.0;            ///< N_eff [rad/s/sqrt(Hz) | m/s^2/sqrt(Hz)]
  double random_walk = 0.0;              ///< K_eff [rad/s^2/sqrt(Hz) | m/s^3/sqrt(Hz)]
  double bias_correlation_time_s = 0.0;  ///< dominant slow GM's T; 0 when none
  double gazebo_random_walk = 0.0;       ///< sqrt(dominant GM's 2 sigma^2/T + rest of K_eff^2) = K_eff
  double bias = 0.0;                     ///< this record's bias [SI], signed; gravity removed for accelerometers
  double turn_on_bias = 0.0;             ///< |bias| [SI]: one power-up's draw, not a sigma
  std::vector<std::string> notes;        ///< how each term was mapped, in words
  /// The principled factors (exports/inflation.h) for the white + random walk
  /// consumers and for Gazebo's white + one GM; 0 when they could not be computed.
  double inflation_walk = 0.0, inflation_gm = 0.0;
  std::string inflation_walk_reasoning, inflation_gm_reasoning;
  double inflation_applied = 1.0;  ///< the factor the values carry (1 with InflationMode::kNone)
};

/// Reduces every channel (see the header comment). Input error when a
/// channel's units are unknown (known: rad/s, deg/s, deg/h, rad/h; m/s^2, m/s2,
/// g, mg), its model has no non-zero white, front-end or quantization noise (a
/// noise density of 0 makes every consumer's filter singular), or there is no
/// channel. Names and other user text are escaped in the files' comments.
Expected<std::vector<ReducedNoise>> ReduceChannels(const std::vector<ExportChannel>& channels,
                                                   const ExportOptions& options);

/// "auto" | "none" | a positive number: usage error otherwise.
Status ParseInflation(std::string_view text, ExportOptions& options);

/// The consumer model a reduced channel stands for, in the channel's own units:
/// white N_eff + random walk K_eff, or with `gazebo` Gazebo's white + one GM
/// (sigma = K sqrt(T/2), T) when the channel has a slow GM.
NoiseModel ConsumerModel(const ReducedNoise& reduced, bool gazebo);

/// Aggregates the channels of one sensor kind under the policy (worst: the
/// largest N_eff and K_eff over the axes, T of the axis with the largest K;
/// mean: RMS of N_eff and K_eff, geometric mean of T). Empty when none.
std::vector<ReducedNoise> AggregateAxes(const std::vector<ReducedNoise>& reduced, AxisPolicy policy);

/// The EKF prediction rate used for `format`: options.filter_rate_hz when set,
/// else PX4 EKF2's 100 Hz (EKF2_PREDICT_US = 10000 us) for px4 and json, and
/// ArduPilot EKF3's 1/EKF_TARGET_DT = 1/0.012 s = 83.3 Hz for ardupilot.
double FilterRateFor(ExportFormat format, const ExportOptions& options);

struct ExportDocument {
  std::string text;
  /// Values outside the consumer's documented range, one line each (also
  /// written into the file as comments).
  std::vector<std::string> warnings;
};

/// The file in `format`. Usage error for per_axis with a single-value format
/// (all but json); input errors: the errors of ReduceChannels, and for kalibr
/// and openvins a model without both a gyroscope and an accelerometer channel
/// or with a random walk of 0 (Kalibr's ImuParameters refuses both: "Field
/// 'accelerometer_noise_density' missing", "invalid ..._random_walk").
Expected<ExportDocument> RenderFilterExport(ExportFormat format, const std::vector<ExportChannel>& channels,
                                            const ExportOptions& options);

}  // namespace sn
