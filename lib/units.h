// Unit conversion constants, used only at the edges (reports, importers,
// exported configs); everything inside the libraries is SI (signal units, s).
// Conventions for the conventional figures (IEEE Std 952-1997, Annex C):
//  * ARW/VRW N is the sqrt of the TWO-sided PSD (AV = N^2/tau); a one-sided
//    density is sqrt(2) N. Reports say which they print.
//  * deg/sqrt(h) = 60 x deg/sqrt(s): sqrt(3600 s/h).
#pragma once

#include <numbers>
#include <optional>
#include <string>
#include <string_view>

namespace sn {

/// What a signal's unit string measures, and its factor to SI.
enum class Quantity { kAngularRate, kAcceleration, kOther };
struct UnitScale {
  Quantity quantity = Quantity::kOther;
  double to_si = 1.0;  ///< value [stored unit] * to_si = value [rad/s or m/s^2]
};

/// The one unit classifier of the project (report, exports, classical figures):
/// rad/s, mrad/s, rad/h, deg/s (dps, °/s), deg/h (°/h), m/s^2 (m/s2, m/s², m/s/s),
/// g, mg, ug (µg); case and spaces ignored. Anything else is kOther: callers
/// print SI only or refuse, never guess.
UnitScale ClassifyUnits(std::string_view units);

/// A quantity as a user types it on the command line: a finite number, then
/// optional spaces, then its unit text ("3h", "90 min", "10%", "0.3deg/sqrt(h)").
struct NumberWithUnit {
  double value = 0.0;
  std::string unit;  ///< what follows the number, leading spaces removed; may be empty
};
/// Empty when the text does not start with a finite number.
std::optional<NumberWithUnit> SplitNumberAndUnit(std::string_view text);

}  // namespace sn

namespace sn::units {

inline constexpr double kDegPerRad = 180.0 / std::numbers::pi;  ///< [deg/rad]
inline constexpr double kRadPerDeg = std::numbers::pi / 180.0;  ///< [rad/deg]
inline constexpr double kSecondsPerHour = 3600.0;               ///< [s/h]
inline constexpr double kSqrtSecondsPerHour = 60.0;             ///< sqrt(3600) [sqrt(s)/sqrt(h)]
inline constexpr double kStandardGravity = 9.80665;             ///< g [m/s^2], CGPM 1901
inline constexpr double kMicroG = 1e-6 * kStandardGravity;      ///< ug [m/s^2]

/// Gyro white noise N [rad/s/sqrt(Hz)] = [rad/sqrt(s)] -> ARW [deg/sqrt(h)].
constexpr double RadPerSqrtSToDegPerSqrtH(double n) { return n * kDegPerRad * kSqrtSecondsPerHour; }
/// Rate [rad/s] -> [deg/h] (bias instability, biases).
constexpr double RadPerSToDegPerH(double b) { return b * kDegPerRad * kSecondsPerHour; }
/// Gyro rate random walk K [rad/s/sqrt(s)] -> [deg/h/sqrt(h)] = 3600 * 60 deg/s/sqrt(s) per rad.
constexpr double RadPerS15ToDegPerH15(double k) { return k * kDegPerRad * kSecondsPerHour * kSqrtSecondsPerHour; }
/// Accel white noise N [m/s^2/sqrt(Hz)] = [m/s/sqrt(s)] -> VRW [m/s/sqrt(h)].
constexpr double MPerS15ToMPerSPerSqrtH(double n) { return n * kSqrtSecondsPerHour; }
/// Accel [m/s^2] -> [ug].
constexpr double MPerS2ToMicroG(double a) { return a / kMicroG; }
/// Accel white noise N [m/s^2/sqrt(Hz)] -> [ug/sqrt(Hz)] (same two-sided convention as N).
constexpr double MPerS2PerSqrtHzToMicroGPerSqrtHz(double n) { return n / kMicroG; }
/// Accel random walk K [m/s^2/sqrt(s)] -> [m/s/h/sqrt(h)]: 1 m/s^2.5 = 3600^1.5 (m/s)/h^1.5.
constexpr double MPerS25ToMPerSPerHPerSqrtH(double k) { return k * kSecondsPerHour * kSqrtSecondsPerHour; }

}  // namespace sn::units
