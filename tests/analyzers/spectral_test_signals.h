// Seeded test signals for the spectral tests (independent of the project's
// simulator, so a simulator bug cannot hide a PSD bug and vice versa):
// white, first-order Gauss-Markov (exact AR(1) discretisation,
// docs/theory.md, Conventions) and random walk, from std::mt19937_64 and
// std::normal_distribution (deterministic with libstdc++).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace sn::testing {

class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()() { return normal_(engine_); }

 private:
  std::mt19937_64 engine_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// White noise of coefficient N [u/sqrt(Hz)]: sample sd N sqrt(fs).
inline std::vector<double> WhiteNoise(long long n, double density, double fs, std::uint64_t seed) {
  Gaussian g(seed);
  std::vector<double> x(static_cast<std::size_t>(n));
  const double sd = density * std::sqrt(fs);
  for (double& v : x) v = sd * g();
  return x;
}

/// Stationary first-order GM, sigma [u], T [s]: x_{k+1} = phi x_k + sigma sqrt(1-phi^2) w_k.
inline std::vector<double> GaussMarkov(long long n, double sigma, double t_s, double fs, std::uint64_t seed) {
  Gaussian g(seed);
  const double phi = std::exp(-1.0 / (t_s * fs));
  const double q = sigma * std::sqrt(1.0 - phi * phi);
  std::vector<double> x(static_cast<std::size_t>(n));
  double state = sigma * g();
  for (double& v : x) {
    v = state;
    state = phi * state + q * g();
  }
  return x;
}

/// Random walk of coefficient K [u/sqrt(s)]: steps of sd K sqrt(tau0).
inline std::vector<double> RandomWalk(long long n, double k, double fs, std::uint64_t seed) {
  Gaussian g(seed);
  const double step = k / std::sqrt(fs);
  std::vector<double> x(static_cast<std::size_t>(n));
  double state = 0.0;
  for (double& v : x) {
    state += step * g();
    v = state;
  }
  return x;
}

}  // namespace sn::testing
