// The conventional IEEE-952 read-off figures of an Allan curve, reported beside
// the model fit (they are what datasheets quote, and what the ROS tools print),
// and their conversion to conventional units (only at this edge).
//
// References: IEEE Std 952-1997, Annex C (slope lines C.1-C.5, Fig. C.2);
// docs/theory.md, Conventions (the 0.664 factor, the one-/two-sided convention).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "lib/allan_curve.h"

namespace sn {

/// Read-off values in SI (signal units, seconds). A figure is absent when the
/// curve has no segment of the needed slope (then no line can be drawn).
struct ClassicalFigures {
  /// N [units/sqrt(Hz)]: the -1/2 line through the curve segment whose log-log
  /// slope is closest to -1/2, read at tau = 1 s (ADEV(1 s) of the line).
  std::optional<double> white_density;
  double white_tau_s = 0.0;  ///< tau where the -1/2 line touches the curve
  /// B [units] = ADEV_min / 0.664 (flicker plateau, sqrt(2 ln2 / pi) = 0.6643).
  std::optional<double> bias_instability;
  double bias_instability_tau_s = 0.0;  ///< tau of the ADEV minimum
  /// K [units/sqrt(s)]: the +1/2 line through the segment closest to slope +1/2,
  /// read at tau = 3 s (AV = K^2 tau / 3).
  std::optional<double> random_walk;
  double random_walk_tau_s = 0.0;
};

/// Reads the figures off an Allan deviation curve (any statistic of the Allan
/// family; the IEEE lines are defined for the AV). A slope is accepted as
/// "the -1/2 segment" within +/-0.15 of -1/2 (likewise +1/2); B needs an
/// interior minimum (not the first or last point). Never NaN: a figure that
/// cannot be read is absent.
ClassicalFigures ReadClassicalFigures(const AllanCurve& curve);

/// Kind of sensor, to choose conventional units.
enum class SensorKind { kGyro, kAccelerometer, kOther };

/// One figure in conventional units, with its convention stated.
struct ConventionalFigure {
  std::string name;  ///< "ARW", "bias instability", "RRW", "VRW", "noise density", ...
  double value = 0.0;
  std::string unit;        ///< "deg/sqrt(h)", "deg/h", "deg/h/sqrt(h)", "m/s/sqrt(h)", "ug", "ug/sqrt(Hz)", ...
  std::string convention;  ///< e.g. "two-sided (IEEE N; one-sided density is sqrt(2) x)"
};

/// Conventional-unit versions of white density N, bias instability B and
/// random walk K given in SI (rad/s for gyros, m/s^2 for accelerometers):
/// gyro: ARW deg/sqrt(h), B deg/h, RRW deg/h/sqrt(h); accelerometer: VRW
/// m/s/sqrt(h), N ug/sqrt(Hz), B ug, K m/s/h/sqrt(h). kOther returns an empty list.
/// Constants from lib/units.h only.
std::vector<ConventionalFigure> ToConventionalUnits(std::optional<double> white_density,
                                                    std::optional<double> bias_instability,
                                                    std::optional<double> random_walk, SensorKind kind);

}  // namespace sn
