// The report's unit presentation: SI unit strings of each noise parameter
// derived from the signal's units, and the conventional datasheet figures
// (IEEE Std 952-1997 Annex C; deg/sqrt(h), deg/h, deg/h/sqrt(h) for gyros;
// m/s/sqrt(h), ug, ug/sqrt(Hz) for accelerometers). Conversion constants come
// from lib/units.h only.
//
// Convention stated in every report: the white-noise coefficient N is the sqrt
// of the TWO-sided PSD (AV = N^2 / tau, docs/theory.md, Conventions); the
// one-sided PSD level is 2 N^2.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "lib/units.h"

namespace sn::report {

/// The signal's quantity and factor to SI: lib/units.h ClassifyUnits.
using SensorKind = Quantity;
using UnitFamily = UnitScale;
using sn::ClassifyUnits;

/// What a noise-model parameter measures, which fixes its units.
enum class ParameterKind {
  kWhite,         ///< N [u/sqrt(Hz)]
  kRate,          ///< B, GM sigma, bias [u]
  kRandomWalk,    ///< K [u/sqrt(s)]
  kQuantization,  ///< Q [u*s]
  kRamp,          ///< R [u/s]
  kTime,          ///< T [s]
};

/// The parameter's unit in the signal's own units, e.g. "rad/s/√Hz".
std::string SiUnit(ParameterKind kind, std::string_view units);

/// One conventional rendering of a value: the scale to multiply by and its unit.
struct Conventional {
  double scale = 1.0;  ///< value [stored] * scale = value [unit]
  std::string unit;
};

/// The conventional figures of a parameter (possibly several, e.g. a white
/// accelerometer density as m/s/√h and µg/√Hz); empty when the unit is unknown
/// or the parameter has no conventional form (times).
std::vector<Conventional> ConventionalUnits(ParameterKind kind, const UnitFamily& family);

}  // namespace sn::report
