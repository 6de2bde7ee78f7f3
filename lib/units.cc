#include "lib/units.h"

#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sn {
namespace {

std::string Normalised(std::string_view units) {
  std::string s;
  for (char c : units) {
    if (c == ' ') continue;
    s += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  // "m/s²" (UTF-8 superscript two) and "m/s2" -> "m/s^2".
  const std::string sup2 = "\xc2\xb2";
  if (const auto at = s.find(sup2); at != std::string::npos) s.replace(at, sup2.size(), "^2");
  if (s == "m/s2" || s == "m/s/s" || s == "m*s^-2" || s == "ms^-2") s = "m/s^2";
  return s;
}

}  // namespace

UnitScale ClassifyUnits(std::string_view units) {
  const std::string u = Normalised(units);
  using namespace sn::units;
  if (u == "rad/s") return {Quantity::kAngularRate, 1.0};
  if (u == "mrad/s") return {Quantity::kAngularRate, 1e-3};
  if (u == "rad/h") return {Quantity::kAngularRate, 1.0 / kSecondsPerHour};
  if (u == "deg/s" || u == "dps" || u == "\xc2\xb0/s") return {Quantity::kAngularRate, kRadPerDeg};
  if (u == "deg/h" || u == "\xc2\xb0/h") return {Quantity::kAngularRate, kRadPerDeg / kSecondsPerHour};
  if (u == "m/s^2") return {Quantity::kAcceleration, 1.0};
  if (u == "g") return {Quantity::kAcceleration, kStandardGravity};
  if (u == "mg") return {Quantity::kAcceleration, 1e-3 * kStandardGravity};
  if (u == "ug" || u == "\xc2\xb5g") return {Quantity::kAcceleration, kMicroG};
  return {Quantity::kOther, 1.0};
}

std::optional<NumberWithUnit> SplitNumberAndUnit(std::string_view text) {
  const std::string s(text);
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(s, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used == 0 || !std::isfinite(value)) return std::nullopt;
  NumberWithUnit out{value, s.substr(used)};
  while (!out.unit.empty() && out.unit.front() == ' ') out.unit.erase(0, 1);
  return out;
}

}  // namespace sn
