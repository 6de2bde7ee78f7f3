// The documented ranges of the autopilot parameters the export writes, so a
// value the ground station or the EKF would clamp or refuse is said out loud.
// PX4: the parameter reference (EKF2 group); ArduPilot: the @Range of
// AP_NavEKF3's parameter table (ArduPilot 4.x parameter documentation).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace sn {

struct AutopilotParameterRange {
  std::string_view name;
  double min = 0.0;
  double max = 0.0;
  double default_value = 0.0;
  std::string_view units;
};

/// The range of a parameter `name` the export writes; nullopt for other names.
std::optional<AutopilotParameterRange> FindAutopilotRange(std::string_view name);

/// One line when `value` lies outside the documented range of `name`, else nullopt.
std::optional<std::string> AutopilotRangeWarning(std::string_view name, double value);

}  // namespace sn
