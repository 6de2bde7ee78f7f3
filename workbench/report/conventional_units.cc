#include "workbench/report/conventional_units.h"

#include <algorithm>

#include "lib/units.h"

namespace sn::report {
namespace {

// Arc-seconds per degree: the angle-quantization figure of IEEE 952 is in arcsec.
constexpr double kArcsecPerDeg = 3600.0;

}  // namespace

std::string SiUnit(ParameterKind kind, std::string_view units) {
  const std::string u(units);
  switch (kind) {
    case ParameterKind::kWhite:
      return u + "/√Hz";
    case ParameterKind::kRate:
      return u;
    case ParameterKind::kRandomWalk:
      return u + "/√s";
    case ParameterKind::kQuantization:
      return u + "·s";
    case ParameterKind::kRamp:
      return u + "/s";
    case ParameterKind::kTime:
      return "s";
  }
  return u;
}

std::vector<Conventional> ConventionalUnits(ParameterKind kind, const UnitFamily& family) {
  using namespace sn::units;
  const double f = family.to_si;
  if (family.quantity == SensorKind::kAngularRate) {
    switch (kind) {
      case ParameterKind::kWhite:
        return {{RadPerSqrtSToDegPerSqrtH(f), "°/√h"}};
      case ParameterKind::kRate:
        return {{RadPerSToDegPerH(f), "°/h"}};
      case ParameterKind::kRandomWalk:
        return {{RadPerS15ToDegPerH15(f), "°/h/√h"}};
      case ParameterKind::kQuantization:
        return {{f * kDegPerRad * kArcsecPerDeg, "arcsec"}};
      case ParameterKind::kRamp:
        return {{RadPerSToDegPerH(f) * kSecondsPerHour, "°/h²"}};
      case ParameterKind::kTime:
        return {};
    }
  }
  if (family.quantity == SensorKind::kAcceleration) {
    switch (kind) {
      case ParameterKind::kWhite:
        return {{MPerS15ToMPerSPerSqrtH(f), "m/s/√h"}, {MPerS2PerSqrtHzToMicroGPerSqrtHz(f), "µg/√Hz"}};
      case ParameterKind::kRate:
        return {{MPerS2ToMicroG(f), "µg"}};
      case ParameterKind::kRandomWalk:
        return {{MPerS25ToMPerSPerHPerSqrtH(f), "m/s/h/√h"}};
      case ParameterKind::kQuantization:
        return {};
      case ParameterKind::kRamp:
        return {{MPerS2ToMicroG(f) * kSecondsPerHour, "µg/h"}};
      case ParameterKind::kTime:
        return {};
    }
  }
  return {};
}

}  // namespace sn::report
