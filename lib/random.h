// Fast, seeded pseudo-random streams for the simulator.
//
// xoshiro256++ (Blackman & Vigna, "Scrambled linear pseudorandom number
// generators", ACM TOMS 47(4), 2021) seeded through splitmix64, and standard
// normals by the ziggurat method (Marsaglia & Tsang, "The ziggurat method for
// generating random variables", J. Stat. Software 5(8), 2000) with 128 layers.
// The layer index and the value come from disjoint bits of one 64-bit word,
// which avoids the correlation Doornik (2005) found in the original code.
// std::normal_distribution is not used because it is 4-5x slower and its
// output is not specified bit-for-bit across standard libraries.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace sn {

class Xoshiro256 {
 public:
  /// Seeds the four state words from (seed, stream) with splitmix64, so that
  /// different streams of one seed are unrelated.
  Xoshiro256(std::uint64_t seed, std::uint64_t stream);
  std::uint64_t Next() {
    const std::uint64_t result = Rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t Rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::array<std::uint64_t, 4> s_{};
};

class NormalStream {
 public:
  NormalStream(std::uint64_t seed, std::uint64_t stream) : rng_(seed, stream) {}
  /// One standard normal deviate.
  double Next();
  /// Fills `out` with standard normal deviates.
  void Fill(std::span<double> out) {
    for (double& v : out) v = Next();
  }
  /// Uniform in [0, 1) from the same stream.
  double Uniform() { return rng_.Uniform(); }

 private:
  double Slow(std::uint64_t bits, int layer, double u);
  Xoshiro256 rng_;
};

}  // namespace sn
