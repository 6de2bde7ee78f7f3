#include "workbench/result/fit_json.h"

#include <cmath>
#include <optional>

#include "lib/units.h"
#include "workbench/result/model_json.h"

namespace sn {
namespace {

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

// lib/units.h: the one classifier; the figures are converted from the signal's units to SI first.
SensorKind KindOf(const UnitScale& unit) {
  if (unit.quantity == Quantity::kAngularRate) return SensorKind::kGyro;
  if (unit.quantity == Quantity::kAcceleration) return SensorKind::kAccelerometer;
  return SensorKind::kOther;
}

std::optional<double> Scaled(std::optional<double> v, double factor) {
  if (v) *v *= factor;
  return v;
}

}  // namespace

nlohmann::json FitResultToJson(const FitResult& fit, double bias, const std::string& units) {
  NoiseModel model = fit.model;
  model.bias = Parameter{bias};
  nlohmann::json nm = NoiseModelToJson(model);
  for (std::size_t i = 0; i < fit.gauss_markov.size() && i < nm["gauss_markov"].size(); ++i) {
    const GaussMarkovDiagnostics& d = fit.gauss_markov[i];
    nlohmann::json& g = nm["gauss_markov"][i];
    if (d.random_walk_like) {
      g["note"] =
          "correlation time beyond a third of the record: not separable from a random walk; "
          "only the random-walk equivalent K = sigma sqrt(2/T) is determined";
      g["random_walk_equivalent"] = {{"density", Finite(d.random_walk_equivalent.value)},
                                     {"density_stderr", Finite(d.random_walk_equivalent.stderr_)}};
    }
    if (d.white_like) {
      g["note"] =
          "correlation time of a few samples: not separable from white noise; only the white "
          "equivalent N = sigma sqrt(2T) is determined";
      g["white_equivalent"] = {{"density", Finite(d.white_equivalent.value)},
                               {"density_stderr", Finite(d.white_equivalent.stderr_)}};
    }
  }
  nlohmann::json f;
  f["usable"] = fit.usable;
  f["spec"] = fit.spec.ToString();
  f["termination"] = fit.termination;
  f["message"] = fit.message;
  f["iterations"] = fit.iterations;
  f["objective"] = Finite(fit.objective);
  f["effective_points"] = Finite(fit.effective_points);
  f["discrepancy"] = Finite(fit.discrepancy);
  {
    const FitQuality& q = fit.quality;
    nlohmann::json adev = nlohmann::json::array();
    for (double v : q.model_adev) adev.push_back(Finite(v));
    f["model_adev"] = adev;
    nlohmann::json ratio = nlohmann::json::array(), lo = nlohmann::json::array(), hi = nlohmann::json::array(),
                   inside = nlohmann::json::array();
    for (std::size_t j = 0; j < q.ratio.size(); ++j) {
      ratio.push_back(Finite(q.ratio[j]));
      lo.push_back(Finite(q.low[j]));
      hi.push_back(Finite(q.high[j]));
      inside.push_back(q.judged[j] ? nlohmann::json(static_cast<bool>(q.inside[j])) : nlohmann::json(nullptr));
    }
    f["quality"] = {{"ratio", ratio},
                    {"accept_low", lo},
                    {"accept_high", hi},
                    {"inside", inside},
                    {"confidence", q.confidence},
                    {"floor", q.floor},
                    {"judged", q.judged_count},
                    {"outside", q.outside_count},
                    {"worst_ratio", Finite(q.worst_ratio)},
                    {"worst_tau_s", Finite(q.worst_tau_s)}};
  }
  f["method"] =
      "weighted least squares of the overlapping Allan variance in linear space, weights from the "
      "EDF at the current model, iteratively re-weighted";
  if (!fit.candidates.empty()) {
    nlohmann::json cands = nlohmann::json::array();
    for (const Candidate& c : fit.candidates)
      cands.push_back({{"spec", c.spec},
                       {"parameters", c.parameters},
                       {"objective", Finite(c.objective)},
                       {"criterion", Finite(c.criterion)},
                       {"clean", c.clean},
                       {"note", c.note}});
    f["candidates"] = cands;
    f["selection_reason"] = fit.selection_reason;
  }
  if (fit.psd.performed) {
    nlohmann::json p;
    p["usable"] = fit.psd.usable;
    p["termination"] = fit.psd.termination;
    p["agree"] = fit.psd.agree;
    p["threshold_z"] = fit.psd.threshold_z;
    p["summary"] = fit.psd.summary;
    p["noise_model"] = NoiseModelToJson(fit.psd.model);
    nlohmann::json params = nlohmann::json::array();
    for (const ParameterAgreement& a : fit.psd.parameters)
      params.push_back({{"name", a.name},
                        {"allan", Finite(a.allan)},
                        {"psd", Finite(a.psd)},
                        {"z", Finite(a.z)},
                        {"agree", a.agree},
                        {"identifiable_from_psd", a.identifiable}});
    p["parameters"] = params;
    f["psd_fit"] = p;
  }
  if (fit.precision) {
    const PrecisionSummary& pr = *fit.precision;
    nlohmann::json params = nlohmann::json::array();
    for (const ParameterBound& b : pr.parameters)
      params.push_back({{"name", b.name},
                        {"symbol", b.symbol},
                        {"value", Finite(b.value)},
                        {"crb", Finite(b.crb)},
                        {"relative", Finite(b.relative())},
                        {"determined", b.determined()},
                        {"length_for_advised_s", Finite(b.length_for_advised_s)}});
    f["precision"] = {{"method", pr.method},
                      {"record_length_s", pr.record_length_s},
                      {"sample_rate_hz", pr.sample_rate_hz},
                      {"samples", pr.samples},
                      {"segments", pr.segments},
                      {"determined_limit", kDeterminedRelativeBound},
                      {"advised", kAdvisedRelativeBound},
                      {"parameters", params}};
  }
  if (!fit.bootstrap.empty()) {
    nlohmann::json b = nlohmann::json::array();
    for (const BootstrapInterval& i : fit.bootstrap)
      b.push_back({{"name", i.name},
                   {"value", Finite(i.value)},
                   {"stddev", Finite(i.stddev)},
                   {"low_2.5", Finite(i.low)},
                   {"high_97.5", Finite(i.high)},
                   {"replicates", i.replicates}});
    f["bootstrap"] = b;
  }
  const ClassicalFigures& c = fit.classical;
  nlohmann::json cl = nlohmann::json::object();
  cl["method"] =
      "IEEE 952 read-off: N from the -1/2 line at tau = 1 s, B = ADEV minimum / 0.664, K from the +1/2 "
      "line at tau = 3 s";
  if (c.white_density) cl["N"] = *c.white_density, cl["N_tau_s"] = c.white_tau_s;
  if (c.bias_instability) cl["B"] = *c.bias_instability, cl["B_tau_s"] = c.bias_instability_tau_s;
  if (c.random_walk) cl["K"] = *c.random_walk, cl["K_tau_s"] = c.random_walk_tau_s;
  const UnitScale unit = ClassifyUnits(units);
  const SensorKind kind = KindOf(unit);
  if (kind != SensorKind::kOther) {
    nlohmann::json conv = nlohmann::json::array();
    const double si = unit.to_si;
    for (const ConventionalFigure& fig : ToConventionalUnits(
             Scaled(c.white_density, si), Scaled(c.bias_instability, si), Scaled(c.random_walk, si), kind))
      conv.push_back(
          {{"name", fig.name}, {"value", Finite(fig.value)}, {"unit", fig.unit}, {"convention", fig.convention}});
    cl["conventional"] = conv;
  }
  return {{"noise_model", nm}, {"fit", f}, {"classical", cl}};
}

}  // namespace sn
