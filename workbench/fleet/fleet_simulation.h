// A simulated fleet (`simulate --fleet N --spread P`): N units of one sensor
// type whose parameters scatter around a model (a preset or a model file) as a
// production batch does, each unit recorded with its own seeded noise stream and
// carrying its own truth (/truth, docs/formats.md), so a fleet run and a spec
// screening can be checked against what each unit really was.
#pragma once

#include <cstdint>
#include <string>

#include "lib/error.h"
#include "workbench/params_yaml.h"

namespace sn {

/// Unit `unit` (0-based) of a fleet: every positive noise coefficient of every
/// channel (N, Q, B, K, R, GM sigma and T, tone amplitudes) multiplied by
/// exp(spread * Z), Z standard normal (a log-normal scatter whose median is the
/// nominal value and whose log-sd is `spread`); the constant bias is kept (a
/// preset's accelerometer bias holds gravity). Z comes from the stream (seed, unit), so a unit's
/// draw does not depend on N. spread = 0 gives the nominal model.
ModelFile DrawFleetUnit(const ModelFile& nominal, double spread, std::uint64_t seed, int unit);

/// The recording seed of unit `unit`: unrelated streams for every unit of a seed.
std::uint64_t FleetUnitSeed(std::uint64_t seed, int unit);

/// "unit-007.h5" for unit 6 of a fleet of up to 999 units (the digits grow with N).
std::string FleetUnitFileName(int unit, int units);

}  // namespace sn
