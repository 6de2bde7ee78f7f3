#include "lib/random.h"

#include <cmath>

namespace sn {
namespace {

std::uint64_t SplitMix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// Ziggurat tables for 128 layers (Marsaglia & Tsang 2000, section 3, with the
// scale factor m1 = 1): x = u * kW[i] for u in [0, 1), accepted at once when
// u < kK[i]; kF[i] = exp(-x_i^2/2) at the layer edges.
constexpr double kR = 3.442619855899;       // start of the tail
constexpr double kV = 9.91256303526217e-3;  // area of each layer
struct Tables {
  double k[128], w[128], f[128];
  Tables() {
    double dn = kR, tn = kR;
    const double q = kV / std::exp(-0.5 * dn * dn);
    k[0] = dn / q;
    k[1] = 0.0;
    w[0] = q;
    w[127] = dn;
    f[0] = 1.0;
    f[127] = std::exp(-0.5 * dn * dn);
    for (int i = 126; i >= 1; --i) {
      dn = std::sqrt(-2.0 * std::log(kV / dn + std::exp(-0.5 * dn * dn)));
      k[i + 1] = dn / tn;
      tn = dn;
      f[i] = std::exp(-0.5 * dn * dn);
      w[i] = dn;
    }
  }
};
const Tables& ZigguratTables() {
  static const Tables tables;
  return tables;
}

}  // namespace

Xoshiro256::Xoshiro256(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t x = seed ^ (0xd1342543de82ef95ULL * (stream + 1));
  for (auto& word : s_) word = SplitMix64(x);
}

double NormalStream::Next() {
  const Tables& t = ZigguratTables();
  const std::uint64_t bits = rng_.Next();
  const int layer = static_cast<int>(bits & 127);
  const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
  const double x = u * t.w[layer];
  if (u < t.k[layer]) return (bits & 128) ? -x : x;
  return Slow(bits, layer, u);
}

double NormalStream::Slow(std::uint64_t bits, int layer, double u) {
  const Tables& t = ZigguratTables();
  for (;;) {
    const bool negative = (bits & 128) != 0;
    double x = u * t.w[layer];
    if (layer == 0) {  // the tail beyond kR (Marsaglia 1964)
      double y;
      do {
        x = -std::log(1.0 - rng_.Uniform()) / kR;
        y = -std::log(1.0 - rng_.Uniform());
      } while (y + y < x * x);
      return negative ? -(kR + x) : kR + x;
    }
    if (t.f[layer] + rng_.Uniform() * (t.f[layer - 1] - t.f[layer]) < std::exp(-0.5 * x * x)) return negative ? -x : x;
    bits = rng_.Next();
    layer = static_cast<int>(bits & 127);
    u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    if (u < t.k[layer]) {
      const double v = u * t.w[layer];
      return (bits & 128) ? -v : v;
    }
  }
}

}  // namespace sn
