#include "workbench/validation_json.h"

#include <cmath>

#include "workbench/results_json.h"

namespace sn {
namespace {

nlohmann::json Finite(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json Band(const AdevComparison& c) {
  nlohmann::json tau = nlohmann::json::array(), observed = nlohmann::json::array(), expected = nlohmann::json::array(),
                 low = nlohmann::json::array(), high = nlohmann::json::array(), tested = nlohmann::json::array(),
                 apart = nlohmann::json::array();
  for (const AdevBandPoint& p : c.points) {
    tau.push_back(p.tau_s);
    observed.push_back(Finite(p.observed));
    expected.push_back(Finite(p.expected));
    low.push_back(Finite(p.low * p.expected));
    high.push_back(Finite(p.high * p.expected));
    tested.push_back(p.tested);
    apart.push_back(p.apart);
  }
  return {{"name", c.name},      {"tau_s", tau},     {"adev", observed}, {"expected", expected}, {"accept_low", low},
          {"accept_high", high}, {"tested", tested}, {"apart", apart},   {"above", c.above},     {"below", c.below}};
}

}  // namespace

nlohmann::json ValidationToJson(const ChannelValidation& v) {
  const ValidationResult& r = v.result;
  nlohmann::json out;
  out["verdict"] = r.pass ? "pass" : "fail";
  out["reasons"] = r.reasons;
  out["notes"] = r.notes;
  out["judged_from_tau_s"] = r.judged_from_tau_s;
  if (r.judged_from_tau_s > 0.0) out["expected_nis"] = Finite(r.expected_nis);
  out["nis_mean"] = Finite(r.nis.mean);
  out["nis_low"] = Finite(r.nis.interval.lower);
  out["nis_high"] = Finite(r.nis.interval.upper);
  out["nis_confidence"] = r.nis.interval.confidence;
  out["nis_accept"] = {Finite(r.nis_accept_low), Finite(r.nis_accept_high)};
  out["tests"] = r.tests;
  // The verdict's levels and practical floors (docs/results.md: stated in the results).
  out["levels"] = {{"family_wise_level", r.options.family_wise_level},
                   {"nis_floor", r.options.nis_floor},
                   {"adev_floor", r.options.adev_floor},
                   {"autocorrelation_floor", r.options.autocorrelation_floor},
                   {"rule",
                    "a true model fails a record with probability at most family_wise_level (Bonferroni over "
                    "every tau, lag and statistic); a deviation smaller than its floor never fails"}};
  out["test_level"] = Finite(r.test_level);
  out["steady_state"] = {{"bias_gain", Finite(r.steady_state.bias_gain)},
                         {"innovation_variance", Finite(r.steady_state.s)},
                         {"time_constant_s", Finite(r.steady_state.time_constant_s)}};
  AllanCurve after = v.corrected_adev;
  nlohmann::json allan_after = AllanCurveToJson(after);
  out["allan_after"] = allan_after;
  nlohmann::json predicted = {{"tau_s", nlohmann::json::array()}, {"adev", nlohmann::json::array()}};
  for (const AdevBandPoint& p : r.corrected_adev.points) {
    predicted["tau_s"].push_back(p.tau_s);
    predicted["adev"].push_back(Finite(p.expected));
  }
  out["predicted_white"] = predicted;
  out["corrected_band"] = Band(r.corrected_adev);
  out["innovation_band"] = Band(r.innovation_adev);
  const WhitenessResult& w = r.whiteness;
  out["whiteness"] = {{"lags", w.lags},
                      {"autocorrelation", w.autocorrelation},
                      {"bound", Finite(w.bound)},
                      {"limit", Finite(r.autocorrelation_limit)},
                      {"expected_lag1", Finite(r.expected_lag1)},
                      {"outside", w.outside},
                      {"ljung_box", Finite(w.ljung_box)},
                      {"ljung_box_lags", w.ljung_box_lags},
                      {"ljung_box_p_value", Finite(w.ljung_box_p_value)}};
  if (r.truth) {
    const TruthComparison& t = *r.truth;
    out["truth"] = {{"bias_rmse", Finite(t.bias_rmse)},      {"predicted_rms", Finite(t.predicted_rms)},
                    {"nees_mean", Finite(t.nees_mean)},      {"nees_low", Finite(t.interval.lower)},
                    {"nees_high", Finite(t.interval.upper)}, {"effective_samples", Finite(t.effective_samples)}};
  }
  if (v.smoothed_truth) {
    out["smoother_truth"] = {{"bias_rmse", Finite(v.smoothed_truth->bias_rmse)},
                             {"predicted_rms", Finite(v.smoothed_truth->predicted_rms)}};
  }
  out["final_bias"] = {{"value", Finite(v.final_bias)}, {"std", Finite(v.final_bias_std)}};
  if (v.model.flicker) {
    out["bias_instability_approximation"] = {{"gm_terms", v.model.flicker->sigma.size()},
                                             {"tau_min_s", v.model.flicker->tau_min_s},
                                             {"tau_max_s", v.model.flicker->tau_max_s},
                                             {"worst_relative_error", Finite(v.model.flicker->worst_relative_error)},
                                             {"worst_error_tau_s", Finite(v.model.flicker->worst_error_tau_s)}};
  }
  return out;
}

}  // namespace sn
