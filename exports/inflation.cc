#include "exports/inflation.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <utility>

#include "exports/export_text.h"
#include "lib/chi_square.h"
#include "lib/drift.h"
#include "lib/message_text.h"

namespace sn {
namespace {

std::string Num(double v) { return export_text::Number(v); }

Expected<double> ParseSeconds(std::string_view t) {
  const std::optional<double> v = ParsePositiveNumber(t);
  if (!v) return UsageError("--horizon " + Quote(t) + ": expected a positive number of seconds");
  return *v;
}

}  // namespace

Status InflationOptions::Validate() const {
  if (!(std::isfinite(horizon_from_s) && horizon_from_s > 0.0 && std::isfinite(horizon_to_s) &&
        horizon_to_s > horizon_from_s))
    return UsageError("horizons " + Num(horizon_from_s) + " to " + Num(horizon_to_s) +
                      " s; required 0 < from < to, both finite");
  if (!(confidence > 0.5 && confidence < 1.0))
    return UsageError("inflation confidence = " + Num(confidence) + "; required in (0.5, 1)");
  if (per_decade < 1 || per_decade > 100)
    return UsageError("inflation horizons per decade = " + std::to_string(per_decade) + "; required 1 to 100");
  return {};
}

Status ParseHorizon(std::string_view text, InflationOptions& options) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos) return UsageError("--horizon " + Quote(text) + ": expected FROM:TO in seconds");
  auto from = ParseSeconds(text.substr(0, colon));
  if (!from) return std::unexpected(from.error());
  auto to = ParseSeconds(text.substr(colon + 1));
  if (!to) return std::unexpected(to.error());
  if (!(*to > *from)) return UsageError("--horizon " + Quote(text) + ": FROM must be below TO");
  options.horizon_from_s = *from;
  options.horizon_to_s = *to;
  return {};
}

namespace {

// Var[t] of one model at each point, additive over independent terms.
using VarianceOf = std::function<Expected<std::vector<double>>(const NoiseModel&)>;

// The one-sided `confidence` upper bound of Var (see the header): the delta
// method on ln Var over the log parameters. The terms are independent, so
// Var = sum_k V_k; an amplitude a_k enters as V_k ∝ a_k^2 (d ln Var/d ln a_k
// = 2 V_k/Var), a GM's T through V_k alone, taken by a central difference in
// ln T (V_k is smooth in T: powers and exponentials of t/T, or a/(a + L);
// h = 1e-4 leaves an error ~h^2).
Expected<std::vector<double>> UpperVariance(const NoiseModel& model, const VarianceOf& variance_of, double confidence,
                                            std::vector<std::string>* without_stderr) {
  auto base = variance_of(model);
  if (!base) return base;
  const std::vector<double>& var = *base;
  const std::size_t n = var.size();
  std::vector<double> sd2(n, 0.0);
  constexpr double kStep = 1e-4;
  auto add = [&](const std::string& name, const Parameter& p, const std::vector<double>& gradient) {
    if (!(p.value > 0.0)) return;
    if (!p.has_stderr()) {
      if (without_stderr != nullptr) without_stderr->push_back(name);
      return;
    }
    const double rel = p.stderr_ / p.value;
    const double s2 = std::log1p(rel * rel);
    for (std::size_t j = 0; j < n; ++j) sd2[j] += gradient[j] * gradient[j] * s2;
  };
  auto share = [&](const std::vector<double>& v) {
    std::vector<double> g(n);
    for (std::size_t j = 0; j < n; ++j) g[j] = var[j] > 0.0 ? 2.0 * v[j] / var[j] : 0.0;
    return g;
  };
  for (auto [name, slot] :
       {std::pair{"white.density", &NoiseModel::white}, std::pair{"quantization.q", &NoiseModel::quantization},
        std::pair{"bias_instability.b", &NoiseModel::bias_instability},
        std::pair{"random_walk.density", &NoiseModel::random_walk}}) {
    const std::optional<Parameter>& p = model.*slot;
    if (!p || !(p->value > 0.0)) continue;
    NoiseModel single;
    single.*slot = *p;
    auto v = variance_of(single);
    if (!v) return v;
    add(name, *p, share(*v));
  }
  for (std::size_t i = 0; i < model.gauss_markov.size(); ++i) {
    const GaussMarkovTerm& gm = model.gauss_markov[i];
    if (!(gm.sigma.value > 0.0)) continue;
    const std::string prefix = "gauss_markov[" + std::to_string(i) + "]";
    NoiseModel single;
    single.gauss_markov = {gm};
    auto v = variance_of(single);
    single.gauss_markov[0].correlation_time_s.value = gm.correlation_time_s.value * std::exp(kStep);
    auto up = variance_of(single);
    single.gauss_markov[0].correlation_time_s.value = gm.correlation_time_s.value * std::exp(-kStep);
    auto down = variance_of(single);
    if (!v || !up || !down) return !v ? v : !up ? up : down;
    std::vector<double> gt(n);
    for (std::size_t j = 0; j < n; ++j) gt[j] = var[j] > 0.0 ? ((*up)[j] - (*down)[j]) / (2.0 * kStep * var[j]) : 0.0;
    add(prefix + ".sigma", gm.sigma, share(*v));
    add(prefix + ".tau_c_s", gm.correlation_time_s, gt);
  }
  const double z = NormalQuantile(confidence);
  std::vector<double> out(n);
  for (std::size_t j = 0; j < n; ++j) out[j] = var[j] * std::exp(z * std::sqrt(sd2[j]));
  return out;
}

VarianceOf DriftVariance(double fs, std::span<const double> horizons, int order) {
  return [fs, horizons, order](const NoiseModel& m) -> Expected<std::vector<double>> {
    auto d = PredictDrift(m, fs, horizons, order);
    if (!d) return std::unexpected(d.error());
    std::vector<double> v(d->sigma.size());
    for (std::size_t j = 0; j < v.size(); ++j) v[j] = d->sigma[j] * d->sigma[j];
    return v;
  };
}

}  // namespace

Expected<std::vector<double>> UpperDrift(const NoiseModel& model, double fs, std::span<const double> horizons,
                                         int order, double confidence, std::vector<std::string>* without_stderr) {
  if (!(confidence > 0.0 && confidence < 1.0))
    return UsageError("UpperDrift: confidence = " + Num(confidence) + "; required in (0, 1)");
  auto v = UpperVariance(model, DriftVariance(fs, horizons, order), confidence, without_stderr);
  if (!v) return v;
  for (double& x : *v) x = std::sqrt(x);
  return v;
}

Expected<double> BiasErrorVariance(const NoiseModel& m, double gain, double fs, double flicker_max_time_s,
                                   double white_like_samples) {
  if (!(gain > 0.0 && std::isfinite(gain))) return UsageError("BiasErrorVariance: gain must be finite and > 0");
  if (!(fs > 0.0 && std::isfinite(fs))) return UsageError("BiasErrorVariance: sample rate must be finite and > 0");
  const double tau0 = 1.0 / fs;
  double v = 0.0;
  // White (and quantization, as the white of the same per-sample variance):
  // the low-pass's noise bandwidth, N^2 L / 2.
  double n2 = 0.0;
  if (m.white) n2 += m.white->value * m.white->value;
  if (m.quantization) n2 += 2.0 * m.quantization->value * m.quantization->value * fs;
  v += n2 * gain / 2.0;
  // A random walk through the high-pass: K^2 / (2 L).
  if (m.random_walk) v += m.random_walk->value * m.random_walk->value / (2.0 * gain);
  // A GM (a = 1/T) through the high-pass: sigma^2 a / (a + L). One faster
  // than white_like_samples sample periods (a front end) is what the consumer
  // holds as white (filter_export.h): measurement noise to the filter, not
  // bias, so it enters as white of its zero-frequency level, N_eq^2 L / 2.
  for (const GaussMarkovTerm& gm : m.gauss_markov) {
    if (gm.correlation_time_s.value * fs < white_like_samples) {
      v += WhiteEquivalentSquared(gm, tau0) * gain / 2.0;
      continue;
    }
    const double a = 1.0 / gm.correlation_time_s.value;
    v += gm.sigma.value * gm.sigma.value * a / (a + gain);
  }
  // Bias instability, one-sided PSD B^2/(pi f) (the AV floor (2 ln2/pi) B^2 =
  // 2 ln2 h_-1, IEEE Std 952-1997 Annex C; docs/theory.md, Conventions), through
  // the high-pass w^2/(w^2 + L^2) from f_lo = 1/flicker_max_time_s up to the
  // Nyquist frequency fs/2:
  //   (B^2/pi) int w^2/(w^2 + L^2) df/f = (B^2/(2 pi)) ln((w_hi^2 + L^2)/(w_lo^2 + L^2)).
  // The flicker above the filter's bandwidth is an error it cannot follow:
  // that share grows with ln(pi fs/L), which no GM sum fitted to the Allan
  // floor at tau >= 1/fs pins down, hence the closed form. Taking the floor up
  // to Nyquist is the conservative end: a sensor whose flicker rolls off
  // earlier (the simulator's ends at fs/(2 pi)) makes a smaller error.
  if (m.bias_instability && m.bias_instability->value > 0.0) {
    const double b = m.bias_instability->value;
    const double w_hi = std::numbers::pi * fs;
    const double w_lo = 2.0 * std::numbers::pi / std::max(flicker_max_time_s, 2.0 * tau0);
    const double l2 = gain * gain;
    v += b * b / (2.0 * std::numbers::pi) * std::log((w_hi * w_hi + l2) / (w_lo * w_lo + l2));
  }
  return v;
}

Expected<Inflation> InflationFor(const NoiseModel& fitted, std::span<const AlternativeModel> alternatives,
                                 const NoiseModel& consumer, double fs, std::span<const int> orders,
                                 std::span<const std::string> quantities, const InflationOptions& o) {
  if (auto ok = o.Validate(); !ok) return std::unexpected(ok.error());
  if (orders.empty() || orders.size() != quantities.size())
    return UsageError("InflationFor: one quantity name per integral order is required");
  const std::vector<double> horizons = DriftHorizons(o.horizon_from_s, o.horizon_to_s, o.per_decade);
  const std::string level = Num(100.0 * o.confidence) + " %";
  // What must be bounded: the fitted model at its upper bound, and each close
  // alternative as fitted (at confidence 0.5, z = 0: its value).
  struct Target {
    std::string what;
    const NoiseModel* model;
  };
  std::vector<Target> targets{{"the fitted model at its " + level + " upper bound", &fitted}};
  for (const AlternativeModel& a : alternatives)
    targets.push_back(
        {"the alternative '" + EscapeControl(a.spec) + "' (criterion +" + Num(a.delta_criterion) + ")", &a.model});
  Inflation out;
  out.binding_horizon_s = horizons.front();
  out.binding_quantity = quantities[0];
  out.binding = targets[0].what;
  auto consider = [&](double ratio, double horizon, const std::string& quantity, const std::string& what) {
    if (ratio > out.factor) {
      out.factor = ratio;
      out.binding_horizon_s = horizon;
      out.binding_quantity = quantity;
      out.binding = what;
    }
  };
  for (std::size_t q = 0; q < orders.size(); ++q) {
    auto given = PredictDrift(consumer, fs, horizons, orders[q]);
    if (!given) return std::unexpected(given.error());
    for (double g : given->sigma)
      if (!(g > 0.0))
        return InputError("the consumer's model predicts no " + quantities[q] + " drift; nothing to inflate");
    for (std::size_t k = 0; k < targets.size(); ++k) {
      // The fitted model at its upper bound; an alternative as it was fitted
      // (it stands for the selection's uncertainty, the bound for the fit's).
      auto upper = UpperDrift(*targets[k].model, fs, horizons, orders[q], k == 0 ? o.confidence : 0.5,
                              k == 0 && q == 0 ? &out.without_stderr : nullptr);
      if (!upper) {
        if (k == 0) return std::unexpected(upper.error());
        continue;  // an alternative whose drift cannot be predicted bounds nothing
      }
      for (std::size_t j = 0; j < horizons.size(); ++j)
        consider((*upper)[j] / given->sigma[j], horizons[j], quantities[q], targets[k].what);
    }
  }
  // A filter that estimates the bias as a random walk in white noise (every
  // consumer but a simulator's GM) has the steady-state gain L = K/N and
  // covariance P = K N (continuous Riccati; L << fs). Its actual bias-error
  // variance under a model, BiasErrorVariance, must not exceed a^2 P: the
  // NEES of the bias state then stays at or below 1.
  const bool filter = consumer.random_walk && consumer.random_walk->value > 0.0 && consumer.white &&
                      consumer.white->value > 0.0 && consumer.gauss_markov.empty();
  if (filter) {
    const double n = consumer.white->value, k = consumer.random_walk->value;
    const double gain = k / n, p = k * n;
    auto bias_variance = [&](const NoiseModel& m) -> Expected<std::vector<double>> {
      auto v = BiasErrorVariance(m, gain, fs, o.horizon_to_s, o.white_like_samples);
      if (!v) return std::unexpected(v.error());
      return std::vector<double>{*v};
    };
    for (std::size_t t = 0; t < targets.size(); ++t) {
      auto upper = UpperVariance(*targets[t].model, bias_variance, t == 0 ? o.confidence : 0.5, nullptr);
      if (!upper) {
        if (t == 0) return std::unexpected(upper.error());
        continue;
      }
      consider(std::sqrt((*upper)[0] / p), 1.0 / gain, "bias", targets[t].what);
    }
  }
  std::string names;
  for (std::size_t q = 0; q < quantities.size(); ++q) names += (q == 0 ? "" : " and ") + quantities[q];
  const std::string criteria = "the " + names + " drift they predict bound that of the fitted model at its " + level +
                               " upper bound and of every close alternative (as fitted) at every horizon from " +
                               Num(o.horizon_from_s) + " to " + Num(o.horizon_to_s) + " s" +
                               (filter ? ", and the bias covariance of the filter they configure (K N) bound its "
                                         "actual bias error under those models"
                                       : "");
  if (out.factor > 1.0) {
    const std::string where =
        out.binding_quantity == "bias"
            ? "the bias covariance, filter time constant N/K = " + Num(out.binding_horizon_s) + " s"
            : Num(out.binding_horizon_s) + " s (" + out.binding_quantity + ")";
    out.reasoning = "x" + Num(out.factor) +
                    " on the noise density and the random walk: the smallest factor for which " + criteria +
                    "; tight for " + out.binding + " at " + where;
  } else {
    out.factor = 1.0;
    out.reasoning = "x1: the values already hold: " + criteria;
  }
  if (!out.without_stderr.empty()) {
    std::string list;
    for (const std::string& p : out.without_stderr) list += (list.empty() ? "" : ", ") + p;
    out.reasoning += "; taken at their values (no standard error): " + list;
  }
  return out;
}

}  // namespace sn
