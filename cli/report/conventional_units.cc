#include "cli/report/conventional_units.h"

#include <algorithm>
#include <cctype>

#include "lib/units.h"

namespace sn::report {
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

// Arc-seconds per degree: the angle-quantization figure of IEEE 952 is in arcsec.
constexpr double kArcsecPerDeg = 3600.0;

}  // namespace

UnitFamily ClassifyUnits(std::string_view units) {
  const std::string u = Normalised(units);
  using namespace sn::units;
  if (u == "rad/s") return {SensorKind::kAngularRate, 1.0};
  if (u == "mrad/s") return {SensorKind::kAngularRate, 1e-3};
  if (u == "deg/s" || u == "dps" || u == "°/s") return {SensorKind::kAngularRate, kRadPerDeg};
  if (u == "deg/h" || u == "°/h") return {SensorKind::kAngularRate, kRadPerDeg / kSecondsPerHour};
  if (u == "m/s^2") return {SensorKind::kAcceleration, 1.0};
  if (u == "g") return {SensorKind::kAcceleration, kStandardGravity};
  if (u == "mg") return {SensorKind::kAcceleration, 1e-3 * kStandardGravity};
  if (u == "ug" || u == "µg") return {SensorKind::kAcceleration, kMicroG};
  return {SensorKind::kOther, 1.0};
}

std::string SiUnit(ParameterKind kind, std::string_view units) {
  const std::string u(units);
  switch (kind) {
    case ParameterKind::kWhite: return u + "/√Hz";
    case ParameterKind::kRate: return u;
    case ParameterKind::kRandomWalk: return u + "/√s";
    case ParameterKind::kQuantization: return u + "·s";
    case ParameterKind::kRamp: return u + "/s";
    case ParameterKind::kTime: return "s";
  }
  return u;
}

std::vector<Conventional> ConventionalUnits(ParameterKind kind, const UnitFamily& family) {
  using namespace sn::units;
  const double f = family.to_si;
  if (family.kind == SensorKind::kAngularRate) {
    switch (kind) {
      case ParameterKind::kWhite: return {{RadPerSqrtSToDegPerSqrtH(f), "°/√h"}};
      case ParameterKind::kRate: return {{RadPerSToDegPerH(f), "°/h"}};
      case ParameterKind::kRandomWalk: return {{RadPerS15ToDegPerH15(f), "°/h/√h"}};
      case ParameterKind::kQuantization: return {{f * kDegPerRad * kArcsecPerDeg, "arcsec"}};
      case ParameterKind::kRamp: return {{RadPerSToDegPerH(f) * kSecondsPerHour, "°/h²"}};
      case ParameterKind::kTime: return {};
    }
  }
  if (family.kind == SensorKind::kAcceleration) {
    switch (kind) {
      case ParameterKind::kWhite:
        return {{MPerS15ToMPerSPerSqrtH(f), "m/s/√h"}, {MPerS2PerSqrtHzToMicroGPerSqrtHz(f), "µg/√Hz"}};
      case ParameterKind::kRate: return {{MPerS2ToMicroG(f), "µg"}};
      case ParameterKind::kRandomWalk: return {{MPerS25ToMPerSPerHPerSqrtH(f), "m/s/h/√h"}};
      case ParameterKind::kQuantization: return {};
      case ParameterKind::kRamp: return {{MPerS2ToMicroG(f) * kSecondsPerHour, "µg/h"}};
      case ParameterKind::kTime: return {};
    }
  }
  return {};
}

}  // namespace sn::report
