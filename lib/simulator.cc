#include "lib/simulator.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "lib/interrupt.h"
#include "lib/random.h"

namespace sn {
namespace {

// Terms draw from streams of their own, so each term's sequence depends only on
// (seed, stream_index, term) and not on the chunk sizes or on the other terms.
constexpr std::uint64_t kTermStreams = 64;  // stream id = channel * 64 + term slot

// A first-order Gauss-Markov (AR(1)) state with the exact discretisation of seed
// eq. (1) / docs/theory.md, Conventions: x' = phi x + sqrt(sigma^2 (1 - phi^2)) w.
struct Ar1 {
  double phi = 0.0;
  double drive = 0.0;  // sqrt(Qd)
  double state = 0.0;
  NormalStream normals;
  Ar1(double sigma, double correlation_time_s, double dt, std::uint64_t seed, std::uint64_t stream)
      : phi(std::exp(-dt / correlation_time_s)),
        drive(sigma * std::sqrt(-std::expm1(-2.0 * dt / correlation_time_s))),
        normals(seed, stream) {
    state = sigma * normals.Next();  // start in the stationary distribution
  }
};

Status CheckPositive(const char* what, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    return InputError(std::string("noise model: ") + what + " = " + std::to_string(value) +
                      "; required finite and > 0");
  return {};
}

}  // namespace

Status SimulatorOptions::Validate() const {
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0)
    return InputError("SimulatorOptions::sample_rate_hz = " + std::to_string(sample_rate_hz) + "; required > 0");
  if (!std::isfinite(flicker_max_time_s) || flicker_max_time_s <= 1.0 / sample_rate_hz)
    return InputError("SimulatorOptions::flicker_max_time_s = " + std::to_string(flicker_max_time_s) +
                      "; required > one sample period");
  return {};
}

struct ChannelSimulator::State {
  double dt = 0.0;
  double bias = 0.0;
  double ramp = 0.0;           // R [units/s]
  long long sample_index = 0;  // for the ramp's time base

  double white_std = 0.0;  // N sqrt(fs)
  std::optional<NormalStream> white;

  double quantization_half_step = 0.0;  // uniform angle error in [-q/2, q/2), Q = q / sqrt(12)
  double previous_angle_error = 0.0;
  std::optional<Xoshiro256> quantization;

  std::vector<Ar1> gauss_markov;

  double random_walk_step = 0.0;  // K sqrt(dt)
  double random_walk_state = 0.0;
  std::optional<NormalStream> random_walk;

  // 1/f noise as a sum of AR(1) processes with log-spaced correlation times
  // (Keshner, "1/f noise", Proc. IEEE 70(3), 1982), two per decade from one
  // sample period to SimulatorOptions::flicker_max_time_s, each of variance
  // c = B^2 ln(10) / (2 pi): the one-sided PSD is then B^2/(pi f)
  // (docs/theory.md, Conventions) between about 1/(2 pi T_max) and fs/(2 pi), and
  // flat below 1/(2 pi T_max), the low-frequency limit. In the Allan domain the
  // floor (2 ln2/pi) B^2 holds within 2 % from tau = 30 tau0 to T_max/10 (the
  // sampled-AR(1) AV sum gives 0.982 at m = 30, 0.9995 at 1000, 0.9975 at
  // T_max/100); below 30 tau0 it is lower (0.87 at m = 1).
  std::vector<Ar1> flicker;

  std::vector<double> scratch;
};

ChannelSimulator::ChannelSimulator(std::unique_ptr<State> state) : state_(std::move(state)) {}
ChannelSimulator::ChannelSimulator(ChannelSimulator&&) noexcept = default;
ChannelSimulator& ChannelSimulator::operator=(ChannelSimulator&&) noexcept = default;
ChannelSimulator::~ChannelSimulator() = default;

Expected<ChannelSimulator> ChannelSimulator::Create(const NoiseModel& model, const SimulatorOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  auto state = std::make_unique<State>();
  const double dt = 1.0 / options.sample_rate_hz;
  const std::uint64_t seed = options.seed;
  const std::uint64_t base = options.stream_index * kTermStreams;
  state->dt = dt;
  if (!std::isfinite(model.bias.value)) return InputError("noise model: bias is not finite");
  state->bias = model.bias.value;
  if (model.rate_ramp) {
    if (!std::isfinite(model.rate_ramp->value)) return InputError("noise model: rate_ramp r is not finite");
    state->ramp = model.rate_ramp->value;
  }
  if (model.white) {
    if (auto ok = CheckPositive("white density", model.white->value); !ok) return std::unexpected(ok.error());
    state->white_std = model.white->value * std::sqrt(options.sample_rate_hz);
    state->white.emplace(seed, base + 0);
  }
  if (model.quantization) {
    if (auto ok = CheckPositive("quantization q", model.quantization->value); !ok) return std::unexpected(ok.error());
    state->quantization_half_step = 0.5 * model.quantization->value * std::sqrt(12.0);
    state->quantization.emplace(seed, base + 1);
    state->previous_angle_error = (2.0 * state->quantization->Uniform() - 1.0) * state->quantization_half_step;
  }
  if (model.random_walk) {
    if (auto ok = CheckPositive("random_walk density", model.random_walk->value); !ok)
      return std::unexpected(ok.error());
    state->random_walk_step = model.random_walk->value * std::sqrt(dt);
    state->random_walk.emplace(seed, base + 2);
  }
  std::uint64_t slot = 3;
  for (const GaussMarkovTerm& gm : model.gauss_markov) {
    if (auto ok = CheckPositive("gauss_markov sigma", gm.sigma.value); !ok) return std::unexpected(ok.error());
    if (auto ok = CheckPositive("gauss_markov tau_c_s", gm.correlation_time_s.value); !ok)
      return std::unexpected(ok.error());
    if (slot >= kTermStreams / 2) return InputError("noise model: too many gauss_markov terms (at most 29)");
    state->gauss_markov.emplace_back(gm.sigma.value, gm.correlation_time_s.value, dt, seed, base + slot++);
  }
  if (model.bias_instability) {
    if (auto ok = CheckPositive("bias_instability b", model.bias_instability->value); !ok)
      return std::unexpected(ok.error());
    const double b = model.bias_instability->value;
    constexpr double kPerDecade = 2.0;
    const double spacing = std::numbers::ln10 / kPerDecade;  // in ln T
    // Equal variance per term: sum_j 4 c T_j/(1+(2 pi f T_j)^2) ~ c/(spacing f) = B^2/(pi f).
    const double sigma = std::sqrt(b * b * spacing / std::numbers::pi);
    std::uint64_t fslot = kTermStreams / 2;
    for (double t = dt; t <= options.flicker_max_time_s * 1.0000001; t *= std::exp(spacing)) {
      if (fslot >= kTermStreams) break;
      state->flicker.emplace_back(sigma, t, dt, seed, base + fslot++);
    }
  }
  return ChannelSimulator(std::move(state));
}

void ChannelSimulator::Generate(std::span<double> out, std::span<double> bias_variation) {
  ThrowIfInterrupted();
  State& s = *state_;
  const std::size_t n = out.size();
  const bool want_truth = !bias_variation.empty();
  // Slowly varying bias first (into the truth buffer when asked, else scratch).
  std::span<double> variation = bias_variation;
  if (!want_truth) {
    if (s.scratch.size() < n) s.scratch.resize(n);
    variation = std::span<double>(s.scratch.data(), n);
  }
  for (std::size_t i = 0; i < n; ++i) variation[i] = 0.0;
  auto run_ar1 = [&](Ar1& p) {
    double x = p.state;
    for (std::size_t i = 0; i < n; ++i) {
      variation[i] += x;
      x = p.phi * x + p.drive * p.normals.Next();
    }
    p.state = x;
  };
  for (Ar1& gm : s.gauss_markov) run_ar1(gm);
  for (Ar1& f : s.flicker) run_ar1(f);
  if (s.random_walk) {
    double b = s.random_walk_state;
    for (std::size_t i = 0; i < n; ++i) {
      variation[i] += b;
      b += s.random_walk_step * s.random_walk->Next();
    }
    s.random_walk_state = b;
  }
  for (std::size_t i = 0; i < n; ++i) out[i] = s.bias + variation[i];
  if (s.ramp != 0.0) {
    for (std::size_t i = 0; i < n; ++i)
      out[i] += s.ramp * static_cast<double>(s.sample_index + static_cast<long long>(i)) * s.dt;
  }
  if (s.white) {
    for (std::size_t i = 0; i < n; ++i) out[i] += s.white_std * s.white->Next();
  }
  if (s.quantization) {
    // Rate error of a white angle error e: (e_{k+1} - e_k)/dt, so AV = 3 Q^2/tau^2
    // (white PM, docs/theory.md, Conventions).
    double previous = s.previous_angle_error;
    for (std::size_t i = 0; i < n; ++i) {
      const double e = (2.0 * s.quantization->Uniform() - 1.0) * s.quantization_half_step;
      out[i] += (e - previous) / s.dt;
      previous = e;
    }
    s.previous_angle_error = previous;
  }
  s.sample_index += static_cast<long long>(n);
}

}  // namespace sn
