#include "workbench/fleet/fleet_simulation.h"

#include <cmath>

#include <fmt/format.h>

#include "lib/noise_terms.h"
#include "lib/random.h"

namespace sn {
namespace {

// Streams of the parameter draws, apart from the noise streams of the simulator.
constexpr std::uint64_t kDrawStream = 0x666c656574ull;  // "fleet"

void Scatter(Parameter& p, NormalStream& z, double spread) {
  const double draw = z.Next();  // drawn for every slot, so units stay aligned
  if (p.value > 0.0) p.value *= std::exp(spread * draw);
}

}  // namespace

ModelFile DrawFleetUnit(const ModelFile& nominal, double spread, std::uint64_t seed, int unit) {
  ModelFile out = nominal;
  NormalStream z(seed, kDrawStream + static_cast<std::uint64_t>(unit));
  for (ChannelModel& c : out.channels) {
    NoiseModel& m = c.model;
    for (const ScalarNoiseTerm& t : kScalarNoiseTerms)
      if (std::optional<Parameter>& p = m.*t.in_model) {
        Scatter(*p, z, spread);
      } else {
        z.Next();
      }
    for (GaussMarkovTerm& gm : m.gauss_markov) {
      Scatter(gm.sigma, z, spread);
      Scatter(gm.correlation_time_s, z, spread);
    }
    for (SinusoidTerm& s : m.sinusoids) Scatter(s.amplitude, z, spread);
  }
  return out;
}

std::uint64_t FleetUnitSeed(std::uint64_t seed, int unit) {
  // splitmix64 of (seed, unit): neighbouring units get unrelated seeds.
  std::uint64_t x = seed + 0x9e3779b97f4a7c15ull * (static_cast<std::uint64_t>(unit) + 1);
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::string FleetUnitFileName(int unit, int units) {
  const int digits = std::max(3, static_cast<int>(std::to_string(units).size()));
  return fmt::format("unit-{:0{}d}.h5", unit + 1, digits);
}

}  // namespace sn
