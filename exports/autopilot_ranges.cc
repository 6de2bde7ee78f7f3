#include "exports/autopilot_ranges.h"

#include <array>

#include "exports/export_text.h"

namespace sn {
namespace {

constexpr std::array<AutopilotParameterRange, 8> kRanges{{
    // PX4 parameter reference, EKF2: min > max, default, units.
    {"EKF2_GYR_NOISE", 0.0001, 0.1, 0.015, "rad/s"},
    {"EKF2_ACC_NOISE", 0.01, 1.0, 0.35, "m/s^2"},
    {"EKF2_GYR_B_NOISE", 0.0, 0.01, 0.001, "rad/s^2"},
    {"EKF2_ACC_B_NOISE", 0.0, 0.01, 0.003, "m/s^3"},
    // ArduPilot AP_NavEKF3 @Range, defaults GYRO_P_NSE_DEFAULT etc.
    {"EK3_GYRO_P_NSE", 0.0001, 0.1, 0.03, "rad/s"},
    {"EK3_ACC_P_NSE", 0.01, 1.0, 0.35, "m/s^2"},
    {"EK3_GBIAS_P_NSE", 0.00001, 0.001, 0.001, "rad/s^2"},
    {"EK3_ABIAS_P_NSE", 0.00001, 0.02, 0.003, "m/s^3"},
}};

}  // namespace

std::optional<AutopilotParameterRange> FindAutopilotRange(std::string_view name) {
  for (const AutopilotParameterRange& r : kRanges)
    if (r.name == name) return r;
  return std::nullopt;
}

std::optional<std::string> AutopilotRangeWarning(std::string_view name, double value) {
  const auto range = FindAutopilotRange(name);
  if (!range || (value >= range->min && value <= range->max)) return std::nullopt;
  using export_text::Number;
  return std::string(name) + " = " + Number(value) + " " + std::string(range->units) + " is " +
         (value < range->min ? "below the documented minimum " + Number(range->min)
                             : "above the documented maximum " + Number(range->max)) +
         " (range " + Number(range->min) + " .. " + Number(range->max) + "): the ground station or the EKF may " +
         "clamp or refuse it";
}

}  // namespace sn
