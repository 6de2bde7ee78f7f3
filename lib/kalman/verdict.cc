#include "lib/kalman/verdict.h"

#include <functional>
#include "lib/message_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lib/chi_square.h"

namespace sn {
namespace {

std::string Num(double v, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Expected AV of the normalised innovations at m (see verdict.h).
double ExpectedInnovationAv(double q, long long m) {
  const double md = static_cast<double>(m);
  return (1.0 - q) / md + 1.5 * q / (md * md);
}

AdevComparison Compare(const std::string& name, const AllanCurve& curve, double scale_av, double q, double level,
                       double floor, double judge_from_tau_s) {
  AdevComparison out;
  out.name = name;
  for (std::size_t j = 0; j < curve.size(); ++j) {
    AdevBandPoint p;
    p.tau_s = curve.tau_s[j];
    p.m =
        j < curve.m.size() ? curve.m[j] : static_cast<long long>(std::llround(curve.tau_s[j] / curve.sample_period_s));
    p.observed = curve.deviation[j];
    p.expected = std::sqrt(scale_av * ExpectedInnovationAv(q, p.m));
    p.ratio = p.observed / p.expected;
    p.edf = WhiteFmEdf(curve.samples, p.m);
    p.apart = p.tau_s < judge_from_tau_s;
    p.tested = p.edf >= 2.0 && std::isfinite(p.ratio) && !p.apart;
    if (p.edf >= 2.0 && std::isfinite(p.ratio)) {  // the band is shown for the points judged apart too
      // edf * AV_hat / AV ~ chi^2_edf  =>  ratio^2 in [chi2_{a/2}, chi2_{1-a/2}] / edf.
      const double lo = std::sqrt(ChiSquareQuantileOrNaN(0.5 * level, p.edf) / p.edf);
      const double hi = std::sqrt(ChiSquareQuantileOrNaN(1.0 - 0.5 * level, p.edf) / p.edf);
      p.low = std::min(lo, 1.0 - floor);
      p.high = std::max(hi, 1.0 + floor);
      out.above += p.above() ? 1 : 0;
      out.below += p.below() ? 1 : 0;
    }
    out.points.push_back(p);
  }
  return out;
}

int CountTested(const AllanCurve& curve, double judge_from_tau_s) {
  int n = 0;
  for (std::size_t j = 0; j < curve.size(); ++j) {
    if (curve.tau_s[j] < judge_from_tau_s) continue;
    const long long m =
        j < curve.m.size() ? curve.m[j] : static_cast<long long>(std::llround(curve.tau_s[j] / curve.sample_period_s));
    n += WhiteFmEdf(curve.samples, m) >= 2.0 ? 1 : 0;
  }
  return n;
}

// One sentence on the ADEV points outside their band, in one direction.
std::string DescribeAdev(const AdevComparison& c, bool above, const std::string& line) {
  const AdevBandPoint* worst = nullptr;
  double first = 0.0, last = 0.0;
  int count = 0;
  for (const AdevBandPoint& p : c.points) {
    if (!(above ? p.above() : p.below())) continue;
    if (count == 0) first = p.tau_s;
    last = p.tau_s;
    ++count;
    const double badness = above ? p.ratio / p.high : p.low / p.ratio;
    if (!worst || badness > (above ? worst->ratio / worst->high : worst->low / worst->ratio)) worst = &p;
  }
  std::string s = "Allan deviation of the " + c.name + " is " + (above ? "above" : "below") + " its band at " +
                  std::to_string(count) + " tau" + (count > 1 ? "s" : "") + " (" +
                  (count > 1 ? "tau = " + Num(first) + " to " + Num(last) + " s" : "tau = " + Num(first) + " s") +
                  "; worst " + Num(worst->ratio) + "x the " + line + " at tau = " + Num(worst->tau_s) +
                  " s, accepted " + Num(worst->low) + "x to " + Num(worst->high) + "x at EDF " + Num(worst->edf) +
                  "): ";
  if (above)
    s += "a bump above the band means the model misses low-frequency power at these time scales (a "
         "Gauss-Markov or random-walk term too small, its correlation time too short, or a term left "
         "out), so the filter does not follow the bias";
  else
    s += "a dip below the band means the filter is over-tuned: the model's bias process noise is larger "
         "than the sensor's (a Gauss-Markov sigma too large or correlation time too short), so the "
         "filter follows the noise and removes power the bias does not have";
  return s;
}

// One sentence for a curve that is outside its band in both directions: what
// the pattern means, with both ranges.
std::string DescribeBothWays(const AdevComparison& c, const std::string& line) {
  double above_lo = 1e300, above_hi = 0.0, below_lo = 1e300, below_hi = 0.0;
  for (const AdevBandPoint& p : c.points) {
    if (p.above()) above_lo = std::min(above_lo, p.tau_s), above_hi = std::max(above_hi, p.tau_s);
    if (p.below()) below_lo = std::min(below_lo, p.tau_s), below_hi = std::max(below_hi, p.tau_s);
  }
  std::string s = "Allan deviation of the " + c.name + " is above its band (the " + line +
                  ") at tau = " + Num(above_lo) + " to " + Num(above_hi) + " s and below it at tau = " + Num(below_lo) +
                  " to " + Num(below_hi) + " s: ";
  if (above_hi < below_lo)
    s += "the model gives too little noise to the short time scales and too much to the bias at long ones, so "
         "the filter follows noise the bias does not have (white noise too small, bias terms too large or too fast)";
  else if (below_hi < above_lo)
    s += "the model gives too much noise to the short time scales and too little to the bias at long ones, so "
         "the filter does not follow the bias (white noise too large, bias terms too small or too slow)";
  else
    s += "the misfit alternates across time scales: the model's terms have the wrong shape for this sensor "
         "(a term missing, or a tone or resonance the model does not hold)";
  return s;
}

}  // namespace

Status ValidationOptions::Validate() const {
  auto in01 = [](double v) { return v > 0.0 && v < 1.0; };
  if (!in01(family_wise_level))
    return UsageError("ValidationOptions::family_wise_level = " + FormatNumber(family_wise_level) +
                      "; required in (0, 1)");
  if (!in01(display_confidence))
    return UsageError("ValidationOptions::display_confidence = " + FormatNumber(display_confidence) +
                      "; required in (0, 1)");
  if (!(nis_floor >= 0.0) || !(adev_floor >= 0.0) || !(autocorrelation_floor >= 0.0) || !(nees_floor >= 0.0))
    return UsageError("ValidationOptions: the floors must be >= 0");
  return whiteness.Validate();
}

namespace {

// The innovations as the verdict reads them: their count, the NIS and the
// whiteness (from the samples, or from a streamed record's lagged sums).
struct InnovationAccess {
  long long samples = 0;
  std::function<Expected<NisResult>(double confidence)> nis;
  std::function<Expected<WhitenessResult>(const WhitenessOptions&)> whiteness;
};

Expected<ValidationResult> Judge(const KalmanBiasModel& model, const InnovationAccess& nu,
                                 const AllanCurve& corrected_adev, const AllanCurve& innovation_adev,
                                 const std::optional<TruthComparison>& truth, const ValidationOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  for (const AllanCurve* c : {&corrected_adev, &innovation_adev})
    if (c->size() == 0 || c->deviation.size() != c->size() || c->samples < 2 || !(c->sample_period_s > 0.0))
      return InputError("validation: an Allan curve is empty or inconsistent");
  auto steady = SolveSteadyState(model);
  if (!steady) return std::unexpected(steady.error());
  ValidationResult out;
  out.options = options;
  out.steady_state = *steady;
  const double s = steady->s;
  const double k = steady->bias_gain;
  const double q = model.r_quantization / s;
  out.expected_lag1 = q > 0.0 ? -0.5 * q : 0.0;  // not -0 in the report when there is no quantization

  const bool judge_nees = truth.has_value() && options.judge_nees && !model.flicker.has_value();
  if (truth && !judge_nees)
    out.notes.push_back(model.flicker ? "NEES reported, not judged: the bias-instability approximation cannot "
                                        "follow the shortest 1/f components the simulated truth contains"
                                      : "NEES reported, not judged (ValidationOptions::judge_nees = false)");
  if (model.flicker)
    out.notes.push_back("bias instability approximated by " + std::to_string(model.flicker->sigma.size()) +
                        " Gauss-Markov states over tau = " + Num(model.flicker->tau_min_s) + " to " +
                        Num(model.flicker->tau_max_s) + " s; worst Allan-variance error " +
                        Num(100.0 * model.flicker->worst_relative_error, 2) +
                        " % at tau = " + Num(model.flicker->worst_error_tau_s) + " s");
  // The range the filter does not describe sample by sample (front end, tones):
  // its statistics are reported and judged apart, not by the verdict.
  const double apart = model.unmodelled_below_tau_s > model.dt_s ? model.unmodelled_below_tau_s : 0.0;
  out.judged_from_tau_s = apart;
  if (apart > 0.0) {
    out.expected_nis = 1.0 + (model.front_end_sample_variance - model.r_front_end + model.tone_power) / s;
    out.notes.push_back(
        "judged apart, tau < " + Num(apart) + " s (lags < " + std::to_string(std::llround(apart / model.dt_s)) +
        " samples): the model's front end (a fast Gauss-Markov term that colours the white noise) and tones are "
        "measurement noise the bias filter does not model sample by sample; the NIS (expected " +
        Num(out.expected_nis, 3) +
        " from the model), the autocorrelation at those lags, the Ljung-Box test and the "
        "ADEV points there are reported, not judged. The verdict rests on the taus where the bias matters");
  }
  if (model.r_quantization > 0.0)
    out.notes.push_back("quantization enters R as 2 Q^2/dt^2 (" + Num(100.0 * q, 2) +
                        " % of the innovation variance); its lag-1 correlation " + Num(out.expected_lag1) +
                        " is expected and subtracted");

  // Bonferroni over every individual test.
  // A short record keeps the lags it can estimate (fewer than half its length)
  // and a shorter portmanteau: the whiteness degrades, it does not fail.
  WhitenessOptions wo = options.whiteness;
  {
    const long long n_nu = nu.samples;
    std::vector<long long> usable;
    for (long long lag : wo.lags)
      if (2 * lag < n_nu) usable.push_back(lag);
    if (usable.size() < wo.lags.size())
      out.notes.push_back("whiteness: " + std::to_string(wo.lags.size() - usable.size()) +
                          " lags left out (a record of " + std::to_string(n_nu) +
                          " innovations estimates lags below half its length)");
    wo.lags = usable;
    wo.ljung_box_lags = static_cast<int>(std::min<long long>(wo.ljung_box_lags, std::max<long long>(1, n_nu / 4)));
  }
  int judged_lags = 0;
  for (long long lag : wo.lags) judged_lags += static_cast<double>(lag) * model.dt_s >= apart ? 1 : 0;
  const bool judge_short = apart == 0.0;  // NIS and Ljung-Box are statistics of the first lags
  out.tests = CountTested(corrected_adev, apart) + CountTested(innovation_adev, apart) + (judge_short ? 2 : 0) +
              judged_lags + (judge_nees ? 1 : 0);
  out.test_level = options.family_wise_level / out.tests;
  const double level = out.test_level;

  // NIS.
  auto nis = nu.nis(options.display_confidence);
  if (!nis) return std::unexpected(nis.error());
  out.nis = *nis;
  const ChiSquareInterval nis_band = MeanChiSquareInterval(static_cast<double>(nis->samples), 1.0 - level);
  out.nis_accept_low = std::min(nis_band.lower, 1.0 - options.nis_floor);
  out.nis_accept_high = std::max(nis_band.upper, 1.0 + options.nis_floor);
  if (judge_short && (nis->mean < out.nis_accept_low || nis->mean > out.nis_accept_high)) {
    const bool high = nis->mean > out.nis_accept_high;
    out.reasons.push_back("NIS mean " + Num(nis->mean, 4) + " is outside its accepted range [" +
                          Num(out.nis_accept_low, 4) + ", " + Num(out.nis_accept_high, 4) + "] (chi-square bound for " +
                          std::to_string(nis->samples) + " innovations at the test level " + Num(level, 2) +
                          ", widened to the practical floor +/-" + Num(options.nis_floor) + "): the innovations are " +
                          (high ? "larger" : "smaller") + " than the model predicts, i.e. the model " +
                          (high ? "under" : "over") + "states the white noise N or the bias variation");
  }

  // Whiteness.
  wo.confidence = options.display_confidence;
  wo.expected_lag1 = out.expected_lag1;
  auto white = nu.whiteness(wo);
  if (!white) return std::unexpected(white.error());
  out.whiteness = *white;
  const double n = static_cast<double>(white->samples);
  // A tone of power A^2/2 adds (A^2/2)/S cos(2 pi f0 k dt) to the lag-k
  // correlation at every lag, a narrow band nearly so: up to its power share.
  out.autocorrelation_limit =
      std::max({NormalQuantile(1.0 - 0.5 * level) / std::sqrt(n), options.autocorrelation_floor, model.tone_power / s});
  if (model.tone_power > 0.0)
    out.notes.push_back("the autocorrelation limit includes the tones' power share " + Num(model.tone_power / s) +
                        " (a tone correlates the innovations at every lag by up to its share)");
  {
    int bad = 0;
    std::size_t worst = 0;
    double worst_dev = 0.0;
    for (std::size_t i = 0; i < white->lags.size(); ++i) {
      if (static_cast<double>(white->lags[i]) * model.dt_s < apart) continue;
      const double dev = white->autocorrelation[i] - (white->lags[i] == 1 ? out.expected_lag1 : 0.0);
      if (std::abs(dev) > out.autocorrelation_limit) {
        ++bad;
        if (std::abs(dev) > worst_dev) {
          worst_dev = std::abs(dev);
          worst = i;
        }
      }
    }
    if (bad > 0) {
      const double rho = white->autocorrelation[worst];
      out.reasons.push_back(
          "the innovations are not white: their autocorrelation exceeds +/-" + Num(out.autocorrelation_limit) + " at " +
          std::to_string(bad) + " of " + std::to_string(white->lags.size()) + " lags (worst " + Num(rho) + " at lag " +
          std::to_string(white->lags[worst]) + " = " + Num(static_cast<double>(white->lags[worst]) * model.dt_s) +
          " s): " +
          (rho > 0.0 ? "positive correlation means slowly varying error the model does not describe "
                       "(missing low-frequency power)"
                     : "negative correlation means the filter over-corrects (over-tuned) or high-frequency "
                       "noise such as quantization is not modelled"));
    }
    const double lb_threshold = ChiSquareQuantileOrNaN(1.0 - level, white->ljung_box_lags);
    if (judge_short && white->ljung_box > lb_threshold && white->ljung_box_rms > options.autocorrelation_floor) {
      out.reasons.push_back("Ljung-Box statistic Q = " + Num(white->ljung_box, 4) + " over lags 1.." +
                            std::to_string(white->ljung_box_lags) + " exceeds its chi-square limit " +
                            Num(lb_threshold, 4) + " (p = " + Num(white->ljung_box_p_value, 2) +
                            ", rms autocorrelation " + Num(white->ljung_box_rms) +
                            "): the innovations are correlated over short lags, the model is incomplete");
    }
  }

  // ADEV of the normalised innovations and of the corrected signal.
  out.innovation_adev = Compare("normalised innovations", innovation_adev, 1.0, q, level, options.adev_floor, apart);
  out.corrected_adev =
      Compare("corrected signal", corrected_adev, (1.0 - k) * (1.0 - k) * s, q, level, options.adev_floor, apart);
  for (const AdevComparison* c : {&out.innovation_adev, &out.corrected_adev}) {
    const std::string line =
        c == &out.innovation_adev ? "white line sqrt(tau0/tau)" : "white line N sqrt(1-K)/sqrt(tau)";
    if (c->above > 0 && c->below > 0) {
      out.reasons.push_back(DescribeBothWays(*c, line));
      continue;
    }
    if (c->above > 0) out.reasons.push_back(DescribeAdev(*c, true, line));
    if (c->below > 0) out.reasons.push_back(DescribeAdev(*c, false, line));
  }

  // NEES with truth.
  if (truth) {
    out.truth = truth;
    const ChiSquareInterval band = MeanChiSquareInterval(truth->effective_samples, 1.0 - level);
    out.nees_accept_low = std::min(band.lower, 1.0 - options.nees_floor);
    out.nees_accept_high = std::max(band.upper, 1.0 + options.nees_floor);
    if (judge_nees && (truth->nees_mean < out.nees_accept_low || truth->nees_mean > out.nees_accept_high)) {
      const bool high = truth->nees_mean > out.nees_accept_high;
      out.reasons.push_back("NEES mean " + Num(truth->nees_mean, 4) + " against the simulated truth is outside [" +
                            Num(out.nees_accept_low, 4) + ", " + Num(out.nees_accept_high, 4) +
                            "] (n_eff = " + Num(truth->effective_samples) + ", practical floor +/-" +
                            Num(options.nees_floor) + "): the actual bias error (RMSE " + Num(truth->bias_rmse) +
                            ") is " + (high ? "larger" : "smaller") + " than the filter's own sqrt(P) (" +
                            Num(truth->predicted_rms) + "), the filter is " +
                            (high ? "over-confident" : "under-confident"));
    }
  }
  out.pass = out.reasons.empty();
  return out;
}

}  // namespace

Expected<ValidationResult> JudgeFilterRun(const KalmanBiasModel& model, std::span<const double> nu,
                                          const AllanCurve& corrected_adev, const AllanCurve& innovation_adev,
                                          const std::optional<TruthComparison>& truth,
                                          const ValidationOptions& options) {
  InnovationAccess access;
  access.samples = static_cast<long long>(nu.size());
  access.nis = [nu](double confidence) { return ComputeNis(nu, confidence); };
  access.whiteness = [nu](const WhitenessOptions& o) { return ComputeWhiteness(nu, o); };
  return Judge(model, access, corrected_adev, innovation_adev, truth, options);
}

Expected<ValidationResult> JudgeFilterRun(const KalmanBiasModel& model, const LaggedSums& nu,
                                          const AllanCurve& corrected_adev, const AllanCurve& innovation_adev,
                                          const std::optional<TruthComparison>& truth,
                                          const ValidationOptions& options) {
  InnovationAccess access;
  access.samples = nu.samples;
  access.nis = [&nu](double confidence) { return NisFromSums(nu, confidence); };
  access.whiteness = [&nu](const WhitenessOptions& o) { return WhitenessFromSums(nu, o); };
  return Judge(model, access, corrected_adev, innovation_adev, truth, options);
}

}  // namespace sn
