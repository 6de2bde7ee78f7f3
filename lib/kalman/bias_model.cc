#include "lib/kalman/bias_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Dense>

#include "lib/message_text.h"
#include "lib/noise_theory.h"

namespace sn {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Status CheckPositive(const std::string& what, double value) {
  if (!std::isfinite(value) || value <= 0.0)
    return InputError("noise model: " + what + " = " + FormatNumber(value) + "; required finite and > 0");
  return {};
}

// Range of the bias-instability approximation: the taus of [tau0, L/2] where
// the flicker plateau is at least 1 % of the rest of the model's AV (below
// that the approximation's error cannot be seen); the whole [tau0, L/2] when
// there is no such tau.
std::pair<double, double> FlickerRange(const NoiseModel& model, double tau0, double duration) {
  NoiseModel rest = model;
  rest.bias_instability.reset();
  rest.rate_ramp.reset();
  const double plateau = theory::BiasInstabilityPlateauAllanVariance(model.bias_instability->value);
  const double m_max = std::max(2.0, std::floor(0.5 * duration / tau0));
  double lo = kInf, hi = 0.0;
  const int points = std::max(2, static_cast<int>(std::ceil(20.0 * std::log10(m_max)))) + 1;
  for (int j = 0; j < points; ++j) {
    const auto m = static_cast<long long>(std::llround(std::pow(m_max, j / (points - 1.0))));
    if (plateau >= 0.01 * theory::ModelAllanVariance(rest, m, tau0)) {
      lo = std::min(lo, static_cast<double>(m) * tau0);
      hi = std::max(hi, static_cast<double>(m) * tau0);
    }
  }
  if (!(hi > lo)) return {tau0, m_max * tau0};
  return {lo, hi};
}

}  // namespace

const char* BiasStateKindName(BiasStateKind kind) {
  switch (kind) {
    case BiasStateKind::kGaussMarkov:
      return "gauss_markov";
    case BiasStateKind::kFlickerGaussMarkov:
      return "bias_instability_gm";
    case BiasStateKind::kRandomWalk:
      return "random_walk";
    case BiasStateKind::kConstant:
      return "constant";
    case BiasStateKind::kRampSlope:
      return "ramp_slope";
  }
  return "unknown";
}

int KalmanBiasModel::diffuse_count() const {
  int n = 0;
  for (const BiasStateInfo& s : states) n += s.diffuse ? 1 : 0;
  return n;
}

Status KalmanModelOptions::Validate() const {
  // The rate and the duration come from a recording or a params file: input
  // errors. The prior scale is the program's own choice.
  if (!std::isfinite(sample_rate_hz) || sample_rate_hz <= 0.0)
    return InputError("sample rate = " + FormatNumber(sample_rate_hz) + " Hz; required finite and > 0");
  if (!std::isfinite(diffuse_prior_scale) || diffuse_prior_scale < 1.0)
    return UsageError("KalmanModelOptions::diffuse_prior_scale = " + FormatNumber(diffuse_prior_scale) +
                      "; required >= 1");
  if (!std::isfinite(record_duration_s) || record_duration_s < 0.0)
    return InputError("record duration = " + FormatNumber(record_duration_s) + " s; required finite and >= 0");
  return flicker.Validate();
}

Expected<KalmanBiasModel> BuildKalmanBiasModel(const NoiseModel& model, const KalmanModelOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  KalmanBiasModel out;
  const double dt = 1.0 / options.sample_rate_hz;
  out.dt_s = dt;

  // Measurement noise.
  if (model.white) {
    if (auto ok = CheckPositive("white density", model.white->value); !ok) return std::unexpected(ok.error());
    out.r_white = model.white->value * model.white->value / dt;
  }
  if (model.quantization) {
    if (auto ok = CheckPositive("quantization q", model.quantization->value); !ok) return std::unexpected(ok.error());
    out.r_quantization = 2.0 * model.quantization->value * model.quantization->value / (dt * dt);
  }
  // Front-end GM terms (lib/noise_model.h IsFrontEnd) are measurement noise, not
  // bias: their zero-frequency level N_eq^2 joins R, so the filter weighs the
  // slow states against the white level the bias sees (docs/theory.md, "Front end").
  for (const GaussMarkovTerm& gm : model.gauss_markov) {
    if (!IsFrontEnd(gm, dt)) continue;
    if (auto ok = CheckPositive("front-end gauss_markov sigma", gm.sigma.value); !ok)
      return std::unexpected(ok.error());
    if (auto ok = CheckPositive("front-end gauss_markov tau_c_s", gm.correlation_time_s.value); !ok)
      return std::unexpected(ok.error());
    out.r_front_end += WhiteEquivalentSquared(gm, dt) / dt;
    out.front_end_sample_variance += gm.sigma.value * gm.sigma.value;
  }
  out.r = out.r_white + out.r_front_end + out.r_quantization;
  for (const GaussMarkovTerm& gm : model.gauss_markov)
    if (IsFrontEnd(gm, dt))
      out.unmodelled_below_tau_s =
          std::max(out.unmodelled_below_tau_s, 20.0 * std::max(gm.correlation_time_s.value, dt));
  for (const SinusoidTerm& tone : model.sinusoids) {
    if (auto ok = CheckPositive("sinusoid amplitude", tone.amplitude.value); !ok) return std::unexpected(ok.error());
    if (auto ok = CheckPositive("sinusoid frequency_hz", tone.frequency_hz); !ok) return std::unexpected(ok.error());
    out.tones.push_back(tone);
    out.tone_power += 0.5 * tone.amplitude.value * tone.amplitude.value;
    out.unmodelled_below_tau_s = std::max(out.unmodelled_below_tau_s, 3.0 / tone.frequency_hz);
  }
  if (!(out.r > 0.0))
    return InputError("noise model has neither white, front-end nor quantization noise: the bias filter needs R > 0");
  out.r_continuous = out.r * dt;

  // Stochastic states: (sigma, T) for GMs; the random walk as (K, inf).
  struct Gm {
    double sigma, t;
    BiasStateKind kind;
    std::string label;
  };
  std::vector<Gm> gms;
  for (std::size_t i = 0; i < model.gauss_markov.size(); ++i) {
    const GaussMarkovTerm& gm = model.gauss_markov[i];
    if (IsFrontEnd(gm, dt)) continue;
    const std::string label = "gauss_markov[" + std::to_string(i) + "]";
    if (auto ok = CheckPositive(label + " sigma", gm.sigma.value); !ok) return std::unexpected(ok.error());
    if (auto ok = CheckPositive(label + " tau_c_s", gm.correlation_time_s.value); !ok)
      return std::unexpected(ok.error());
    gms.push_back({gm.sigma.value, gm.correlation_time_s.value, BiasStateKind::kGaussMarkov, label});
  }
  if (model.bias_instability) {
    if (auto ok = CheckPositive("bias_instability b", model.bias_instability->value); !ok)
      return std::unexpected(ok.error());
    if (!(options.record_duration_s > 2.0 * dt))
      return InputError("record duration = " + FormatNumber(options.record_duration_s) +
                        " s; required > 2 sample periods when the model has bias_instability "
                        "(it sets the tau range of the GM approximation)");
    const auto [lo, hi] = FlickerRange(model, dt, options.record_duration_s);
    auto fit = FitFlickerWithGaussMarkov(model.bias_instability->value, dt, lo, hi, options.flicker);
    if (!fit) return std::unexpected(fit.error().WithContext("bias_instability"));
    for (std::size_t i = 0; i < fit->sigma.size(); ++i)
      gms.push_back({fit->sigma[i], fit->correlation_time_s[i], BiasStateKind::kFlickerGaussMarkov,
                     "bias_instability_gm[" + std::to_string(i) + "]"});
    out.flicker = *std::move(fit);
  }
  // With a random walk, the walk's diffuse start IS the constant bias (the same
  // distribution): one state fewer, and the filter reaches a steady state (a
  // diffuse constant's gain keeps falling as 1/k, so the full recursion would
  // run for every sample). The ramp needs the constant it drives.
  const bool has_constant =
      (options.constant_bias_state && !model.random_walk.has_value()) || model.rate_ramp.has_value();
  if (model.random_walk) {
    if (auto ok = CheckPositive("random_walk density", model.random_walk->value); !ok)
      return std::unexpected(ok.error());
  }
  if (model.rate_ramp && !std::isfinite(model.rate_ramp->value))
    return InputError("noise model: rate_ramp r is not finite");

  for (const Gm& g : gms) out.states.push_back({g.kind, g.label, g.sigma, g.t, false, true});
  if (model.random_walk)
    out.states.push_back(
        {BiasStateKind::kRandomWalk, "random_walk", model.random_walk->value, kInf, !has_constant, true});
  if (has_constant) out.states.push_back({BiasStateKind::kConstant, "constant", 0.0, kInf, true, true});
  if (model.rate_ramp) out.states.push_back({BiasStateKind::kRampSlope, "ramp_slope", 0.0, kInf, true, false});
  if (out.states.empty())
    return InputError(
        "noise model has no bias term (no gauss_markov, bias_instability or random_walk) and "
        "the constant-bias state is off: there is nothing for the filter to estimate");

  const int n = out.size();
  out.F = Eigen::MatrixXd::Zero(n, n);
  out.G = Eigen::MatrixXd::Zero(n, n);
  out.Q = Eigen::MatrixXd::Zero(n, n);
  out.Phi = Eigen::MatrixXd::Zero(n, n);
  out.Qd = Eigen::MatrixXd::Zero(n, n);
  out.H = Eigen::RowVectorXd::Zero(n);
  out.x0 = Eigen::VectorXd::Zero(n);
  out.P0 = Eigen::MatrixXd::Zero(n, n);
  double stationary_sum = 0.0;
  for (const BiasStateInfo& s : out.states)
    if (s.kind == BiasStateKind::kGaussMarkov || s.kind == BiasStateKind::kFlickerGaussMarkov)
      stationary_sum += s.sigma * s.sigma;
  const double diffuse = options.diffuse_prior_scale * (out.r + stationary_sum);
  int constant_index = -1;
  for (int i = 0; i < n; ++i) {
    const BiasStateInfo& s = out.states[static_cast<std::size_t>(i)];
    out.H(i) = s.in_measurement ? 1.0 : 0.0;
    switch (s.kind) {
      case BiasStateKind::kGaussMarkov:
      case BiasStateKind::kFlickerGaussMarkov: {
        const double var = s.sigma * s.sigma;
        out.F(i, i) = -1.0 / s.correlation_time_s;
        out.G(i, i) = 1.0;
        out.Q(i, i) = 2.0 * var / s.correlation_time_s;        // seed eq. (3)
        out.Phi(i, i) = std::exp(-dt / s.correlation_time_s);  // seed eq. (1)
        out.Qd(i, i) = -var * std::expm1(-2.0 * dt / s.correlation_time_s);
        out.P0(i, i) = var;  // stationary prior
        break;
      }
      case BiasStateKind::kRandomWalk:
        out.G(i, i) = 1.0;
        out.Q(i, i) = s.sigma * s.sigma;
        out.Phi(i, i) = 1.0;
        out.Qd(i, i) = s.sigma * s.sigma * dt;
        out.P0(i, i) = s.diffuse ? diffuse : 0.0;  // with a constant state, the walk starts at 0
        break;
      case BiasStateKind::kConstant:
        constant_index = i;
        out.Phi(i, i) = 1.0;
        out.P0(i, i) = diffuse;
        break;
      case BiasStateKind::kRampSlope:
        // c' = c + dt s: F(c, s) = 1, Phi(c, s) = dt exactly (F is nilpotent).
        out.Phi(i, i) = 1.0;
        out.F(constant_index, i) = 1.0;
        out.Phi(constant_index, i) = dt;
        out.P0(i, i) = diffuse / (dt * dt);  // a slope that could move the bias by sqrt(diffuse) per step
        break;
    }
  }
  return out;
}

Expected<SteadyState> SolveSteadyState(const KalmanBiasModel& model) {
  const int n = model.size();
  std::vector<int> driven;
  for (int i = 0; i < n; ++i)
    if (model.Qd(i, i) > 0.0) driven.push_back(i);
  SteadyState out;
  out.p_prior = Eigen::MatrixXd::Zero(n, n);
  out.p_posterior = Eigen::MatrixXd::Zero(n, n);
  out.gain = Eigen::VectorXd::Zero(n);
  const double r = model.r;
  const int d = static_cast<int>(driven.size());
  if (d == 1) {
    const int i = driven[0];
    const double phi = model.Phi(i, i);
    const double qd = model.Qd(i, i);
    const double one_minus_phi2 =
        std::isfinite(model.states[static_cast<std::size_t>(i)].correlation_time_s)
            ? -std::expm1(-2.0 * model.dt_s / model.states[static_cast<std::size_t>(i)].correlation_time_s)
            : 0.0;
    const double beta = qd - one_minus_phi2 * r;
    // (beta + sqrt(beta^2 + 4 Qd R)) / 2, in the form without cancellation for beta < 0.
    const double root = std::sqrt(beta * beta + 4.0 * qd * r);
    out.p_prior(i, i) = beta >= 0.0 ? 0.5 * (beta + root) : 2.0 * qd * r / (root - beta);
    (void)phi;
  } else if (d > 1) {
    Eigen::MatrixXd a(d, d), q(d, d);
    Eigen::RowVectorXd h(d);
    for (int p = 0; p < d; ++p) {
      h(p) = model.H(driven[static_cast<std::size_t>(p)]);
      for (int c = 0; c < d; ++c) {
        a(p, c) = model.Phi(driven[static_cast<std::size_t>(c)], driven[static_cast<std::size_t>(p)]);  // Phi^T
        q(p, c) = model.Qd(driven[static_cast<std::size_t>(p)], driven[static_cast<std::size_t>(c)]);
      }
    }
    Eigen::MatrixXd g = h.transpose() * h / r;
    const Eigen::MatrixXd eye = Eigen::MatrixXd::Identity(d, d);
    bool converged = false;
    for (int it = 0; it < 100 && !converged; ++it) {
      const Eigen::PartialPivLU<Eigen::MatrixXd> w(eye + g * q);
      const Eigen::MatrixXd wa = w.solve(a);
      const Eigen::MatrixXd wg = w.solve(g);
      const Eigen::MatrixXd q_next = q + a.transpose() * q * wa;
      const Eigen::MatrixXd g_next = g + a * wg * a.transpose();
      const Eigen::MatrixXd a_next = a * wa;
      converged = (q_next - q).norm() <= 1e-15 * q_next.norm();
      q = 0.5 * (q_next + q_next.transpose());
      g = 0.5 * (g_next + g_next.transpose());
      a = a_next;
      out.iterations = it + 1;
    }
    if (!converged || !q.allFinite())
      return NumericalError("Riccati steady state: doubling did not converge in 100 steps");
    for (int p = 0; p < d; ++p)
      for (int c = 0; c < d; ++c)
        out.p_prior(driven[static_cast<std::size_t>(p)], driven[static_cast<std::size_t>(c)]) = q(p, c);
  }
  out.s = (model.H * out.p_prior * model.H.transpose())(0, 0) + r;
  out.gain = out.p_prior * model.H.transpose() / out.s;
  out.p_posterior = out.p_prior - out.gain * out.s * out.gain.transpose();
  out.bias_gain = (model.H * out.gain)(0, 0);
  out.bias_variance = (model.H * out.p_posterior * model.H.transpose())(0, 0);
  if (d == 1) {
    const int i = driven[0];
    out.time_constant_s = -model.dt_s / std::log(model.Phi(i, i) * (1.0 - out.gain(i)));
  } else if (d > 1) {
    out.time_constant_s = -model.dt_s / std::log1p(-out.bias_gain);
  } else {
    out.time_constant_s = std::numeric_limits<double>::infinity();
  }
  return out;
}

}  // namespace sn
