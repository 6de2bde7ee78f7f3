#include "fitters/noise_fit.h"

#include "lib/message_text.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "fitters/bootstrap.h"
#include "fitters/likelihood_fit.h"
#include "fitters/model_selection.h"
#include "lib/noise_theory.h"

namespace sn {

namespace {

// Sort GM terms by correlation time (the fit's order is arbitrary) and keep the
// raw fit's parameter order in step.
void SortGaussMarkov(SpecFit& fit) {
  const ParameterLayout layout = ParameterLayout::For(fit.spec);
  const std::size_t g = layout.gm_time.size();
  if (g < 2) return;
  std::vector<std::size_t> order(g);
  for (std::size_t i = 0; i < g; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return fit.log_params[layout.gm_time[a]] < fit.log_params[layout.gm_time[b]];
  });
  std::vector<int> perm(static_cast<std::size_t>(layout.size));
  for (int i = 0; i < layout.size; ++i) perm[i] = i;
  for (std::size_t i = 0; i < g; ++i) {
    perm[layout.gm_sigma[i]] = layout.gm_sigma[order[i]];
    perm[layout.gm_time[i]] = layout.gm_time[order[i]];
  }
  std::vector<double> p(fit.log_params.size());
  for (int i = 0; i < layout.size; ++i) p[i] = fit.log_params[perm[i]];
  if (!fit.log_covariance.empty()) {
    std::vector<double> c(fit.log_covariance.size());
    for (int i = 0; i < layout.size; ++i)
      for (int j = 0; j < layout.size; ++j)
        c[i * layout.size + j] = fit.log_covariance[perm[i] * layout.size + perm[j]];
    fit.log_covariance = c;
  }
  std::vector<GaussMarkovTerm> gm(g);
  for (std::size_t i = 0; i < g; ++i) gm[i] = fit.model.gauss_markov[order[i]];
  fit.model.gauss_markov = gm;
  fit.log_params = p;
  // The names of the parameters at a bound follow their terms.
  std::vector<int> moved_to(static_cast<std::size_t>(layout.size));
  for (int i = 0; i < layout.size; ++i) moved_to[perm[i]] = i;
  for (auto* names : {&fit.at_lower_bound, &fit.at_upper_bound})
    for (std::string& name : *names)
      for (int i = 0; i < layout.size; ++i)
        if (name == layout.Name(i)) {
          name = layout.Name(moved_to[i]);
          break;
        }
}

double Quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t i = static_cast<std::size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1.0 - f) + v[i + 1] * f : v[i];
}

}  // namespace

Status FitOptions::Validate() const {
  if (!auto_select && spec.ParameterCount() == 0)
    return UsageError("FitOptions::spec names no term and auto_select = false; give a spec or use auto");
  if (max_gauss_markov < 0 || max_gauss_markov > 3)
    return UsageError("FitOptions::max_gauss_markov = " + std::to_string(max_gauss_markov) + "; required in [0, 3]");
  if (max_sinusoids < 0 || max_sinusoids > 4)
    return UsageError("FitOptions::max_sinusoids = " + std::to_string(max_sinusoids) + "; required in [0, 4]");
  if (reweight_passes < 1)
    return UsageError("FitOptions::reweight_passes = " + std::to_string(reweight_passes) + "; required >= 1");
  if (max_iterations < 1)
    return UsageError("FitOptions::max_iterations = " + std::to_string(max_iterations) + "; required >= 1");
  if (bootstrap < 0 || bootstrap == 1)
    return UsageError("FitOptions::bootstrap = " + std::to_string(bootstrap) + "; required 0 (off) or >= 2");
  if (bootstrap_threads < 1)
    return UsageError("FitOptions::bootstrap_threads = " + std::to_string(bootstrap_threads) + "; required >= 1");
  if (!(agreement_z > 0.0))
    return UsageError("FitOptions::agreement_z = " + FormatNumber(agreement_z) + "; required > 0");
  if (!(identifiable_max_fraction > 0.0) || identifiable_max_fraction > 1.0)
    return UsageError("FitOptions::identifiable_max_fraction = " + FormatNumber(identifiable_max_fraction) +
                      "; required in (0, 1]");
  if (!(white_like_samples >= 0.0))
    return UsageError("FitOptions::white_like_samples = " + FormatNumber(white_like_samples) + "; required >= 0");
  return {};
}

Expected<FitResult> FitNoiseModel(const AllanCurve& allan, const PsdEstimate* psd, const FitOptions& options,
                                  std::span<const SpectralLine> lines) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  auto data = PrepareAllanFitData(allan);
  if (!data) return std::unexpected(data.error());

  FitResult result;
  SpecFit fit;
  if (options.auto_select) {
    auto selected = SelectNoiseModel(allan, *data, psd, options, lines);
    if (!selected) return std::unexpected(selected.error());
    fit = std::move(selected->fit);
    result.candidates = std::move(selected->candidates);
    result.selection_reason = std::move(selected->reason);
  } else {
    auto fixed = FitAllanSpec(*data, options.spec, DefaultStarts(*data, options.spec), SpecFitOptions(options));
    if (!fixed) return std::unexpected(fixed.error());
    fit = std::move(*fixed);
  }
  SortGaussMarkov(fit);

  const ParameterLayout layout = ParameterLayout::For(fit.spec);
  result.spec = fit.spec;
  result.model = fit.model;
  result.termination = fit.termination;
  result.iterations = fit.iterations;
  result.objective = fit.objective;
  result.effective_points = fit.effective_points;
  result.discrepancy = fit.discrepancy;
  result.usable = fit.converged && fit.at_lower_bound.empty();
  std::string notes = fit.message;
  for (const auto& name : fit.at_lower_bound)
    notes += "; " + name + " ended at its lower bound (term not supported by the data)";
  for (const auto& name : fit.at_upper_bound) {
    bool is_time = false;
    for (int idx : layout.gm_time) is_time = is_time || name == layout.Name(idx);
    if (is_time) {
      notes += "; " + name + " ended at the record length: random-walk-like, only K_eq is determined";
    } else {
      notes += "; " + name + " ended at its upper bound";
      result.usable = false;
    }
  }

  // Identifiability of each GM (docs/theory.md, "Likelihood refinement and achievable accuracy").
  const double record = data->RecordLengthS();
  for (std::size_t i = 0; i < result.model.gauss_markov.size(); ++i) {
    GaussMarkovTerm& gm = result.model.gauss_markov[i];
    GaussMarkovDiagnostics d;
    const double s = gm.sigma.value, t = gm.correlation_time_s.value;
    d.random_walk_like = t > options.identifiable_max_fraction * record;
    d.white_like = t < options.white_like_samples * data->tau0_s;
    gm.identifiable = !d.random_walk_like && !d.white_like;
    d.random_walk_equivalent.value = s * std::sqrt(2.0 / t);
    d.white_equivalent.value = std::sqrt(WhiteEquivalentSquared(gm, data->tau0_s));
    if (!fit.log_covariance.empty()) {
      const int a = layout.gm_sigma[i], b = layout.gm_time[i], P = layout.size;
      const double vs = fit.log_covariance[a * P + a], vt = fit.log_covariance[b * P + b],
                   c = fit.log_covariance[a * P + b];
      // ln K = ln sigma - ln T / 2 + const; ln N = ln sigma + ln T / 2 + const.
      d.random_walk_equivalent.stderr_ = d.random_walk_equivalent.value * std::sqrt(std::max(0.0, vs + 0.25 * vt - c));
      d.white_equivalent.stderr_ = d.white_equivalent.value * std::sqrt(std::max(0.0, vs + 0.25 * vt + c));
    }
    if (d.random_walk_like)
      notes += "; gauss_markov[" + std::to_string(i) +
               "]: T > L/3, sigma and T not identifiable, K_eq = " + FormatNumber(d.random_walk_equivalent.value);
    if (d.white_like)
      notes += "; gauss_markov[" + std::to_string(i) +
               "]: T of a few samples, white-like, N_eq = " + FormatNumber(d.white_equivalent.value);
    result.gauss_markov.push_back(d);
  }

  result.classical = ReadClassicalFigures(allan);

  if (psd != nullptr && options.fit_psd) {
    auto pdata = PreparePsdFitData(*psd);
    ModelSpec psd_spec = fit.spec;
    psd_spec.rate_ramp = false;
    psd_spec.sinusoid_count = 0;  // a line has no density; the Welch ordinates near it are few
    if (pdata && psd_spec.ParameterCount() > 0) {
      AllanFitOptions po = SpecFitOptions(options);
      SpecFit no_tones = fit;
      no_tones.spec.sinusoid_count = 0;
      no_tones.model.sinusoids.clear();
      auto pfit = FitPsdSpec(*pdata, no_tones.spec, no_tones.model, po);
      if (pfit) {
        result.psd = CompareFits(fit, *pfit, options.agreement_z,
                                 psd->binned_freq_hz.empty() ? 0.0 : psd->binned_freq_hz.front());
      } else {
        result.psd.summary = "PSD fit failed: " + pfit.error().message;
      }
    } else if (!pdata) {
      result.psd.summary = "PSD not fitted: " + pdata.error().message;
    }
    if (result.psd.performed && !result.psd.agree) notes += "; " + result.psd.summary;
  }

  if (options.bootstrap > 0) {
    BootstrapOptions bo;
    bo.replicates = options.bootstrap;
    bo.seed = options.bootstrap_seed;
    bo.fit = SpecFitOptions(options);
    bo.threads = options.bootstrap_threads;
    auto reps = RunBootstrap(fit, data->samples, data->tau0_s, data->m, bo);
    if (!reps) return std::unexpected(reps.error());
    for (int i = 0; i < layout.size; ++i) {
      std::vector<double> v;
      for (const auto& r : reps->log_params) v.push_back(std::exp(r[i]));
      BootstrapInterval bi;
      bi.name = layout.Name(i);
      bi.value = std::exp(fit.log_params[i]);
      bi.replicates = static_cast<int>(v.size());
      double mean = 0.0;
      for (double x : v) mean += x;
      mean /= static_cast<double>(v.size());
      double var = 0.0;
      for (double x : v) var += (x - mean) * (x - mean);
      bi.stddev = v.size() > 1 ? std::sqrt(var / static_cast<double>(v.size() - 1)) : 0.0;
      bi.low = Quantile(v, 0.025);
      bi.high = Quantile(v, 0.975);
      result.bootstrap.push_back(bi);
    }
    if (reps->failed > 0)
      notes += "; bootstrap: " + std::to_string(reps->failed) + " replicates failed and were left out";
  }

  result.message = notes;
  result.allan_fit = std::move(fit);
  result.quality = AssessFitQuality(allan, result.model);
  return result;
}

}  // namespace sn

namespace sn {
namespace {

// The GM terms of `model` put at correlation times spaced evenly in log between
// 100 tau0 and L/20, each sigma set so that its Allan hump (at tau = T,
// sigma^2 (4/e - 1/e^2 - 1) = 0.336 sigma^2) carries an equal share of what the
// model's AV at T holds above white; at least a hump at the white level there.
// The other terms keep their values.
NoiseModel GmLadderStart(NoiseModel model, double sample_rate_hz, std::size_t samples) {
  const double tau0 = 1.0 / sample_rate_hz;
  const double record = static_cast<double>(samples) * tau0;
  const std::size_t k = model.gauss_markov.size();
  const double lo = 100.0 * tau0, hi = std::max(10.0 * lo, record / 20.0);
  const NoiseModel reference = model;
  const double n2 = model.white ? model.white->value * model.white->value : 0.0;
  for (std::size_t i = 0; i < k; ++i) {
    // One term: the middle of the span (log scale), not its fast end, where a
    // start stays among the fast optima it is meant to leave.
    const double step = k > 1 ? static_cast<double>(i) / static_cast<double>(k - 1) : 0.5;
    const double t = lo * std::pow(hi / lo, step);
    const long long m = std::max(1LL, std::llround(t / tau0));
    const double above = theory::ModelAllanVariance(reference, m, tau0) - n2 / (static_cast<double>(m) * tau0);
    const double s2 = std::max(n2 / t, above / (0.336 * static_cast<double>(k)));
    model.gauss_markov[i].correlation_time_s = Parameter{t};
    model.gauss_markov[i].sigma = Parameter{std::sqrt(s2)};
  }
  return model;
}

// True when every front-end GM of the fit has its T at the Allan fit's lower
// bound: a term the fit collapsed (one GM of white + GM + random walk lands
// there when its hump barely shows), not a front end the curve shows.
bool FrontEndIsACollapsedTerm(const FitResult& result, double tau0) {
  if (result.spec.gauss_markov_count < 1 || !result.allan_fit.converged) return false;
  const auto& bound = result.allan_fit.at_lower_bound;
  for (std::size_t i = 0; i < result.model.gauss_markov.size(); ++i) {
    if (!IsFrontEnd(result.model.gauss_markov[i], tau0)) continue;
    const std::string name = "gauss_markov[" + std::to_string(i) + "].tau_c_s";
    if (std::find(bound.begin(), bound.end(), name) == bound.end()) return false;
  }
  return true;
}

}  // namespace

Expected<bool> ApplyLikelihoodRefinement(std::span<const double> samples, double sample_rate_hz, FitResult& result,
                                         bool force) {
  if (!SupportsLikelihoodRefinement(result.spec)) return false;
  if (!force && !ShouldRefineByLikelihood(result.model)) return false;
  // The exact likelihood is exact only for data from the model family: with a
  // front-end term or a model discrepancy above the Allan curve's resolution
  // (a real sensor), it would trade the fit to the curve for the tau0-scale
  // structure the closed-form terms do not describe.
  // A front-end term the Allan fit made by collapsing one of two or more GM
  // terms onto its lower bound of T is no front end the curve shows: the
  // likelihood starts instead from the terms spread across the record
  // (GmLadderStart), and its result is kept only without a front-end term.
  std::optional<NoiseModel> ladder;
  // The one GM of its spec at a front end's T: the hump it was meant for may
  // be one the Allan fit missed (white + GM + random walk over 3 h, on ~1
  // record in 100, docs/theory.md). The likelihood starts from the middle of
  // the record's span and its result is kept only when the block means hold
  // the slower term: a higher likelihood than the Allan model's on them.
  const bool lone_front_end = !force && result.spec.gauss_markov_count == 1 && result.model.gauss_markov.size() == 1 &&
                              IsFrontEnd(result.model.gauss_markov[0], 1.0 / sample_rate_hz);
  if (!force && HasFrontEnd(result.model, 1.0 / sample_rate_hz)) {
    if (!lone_front_end && !FrontEndIsACollapsedTerm(result, 1.0 / sample_rate_hz)) {
      result.message += "; not refined by the likelihood: the model has a front-end term (the Allan fit is kept)";
      return false;
    }
    ladder = GmLadderStart(result.model, sample_rate_hz, samples.size());
  }
  if (!force && result.discrepancy > kLikelihoodMaxDiscrepancy) {
    result.message += "; not refined by the likelihood: model discrepancy " + FormatNumber(result.discrepancy) +
                      " (the Allan fit is kept)";
    return false;
  }
  const NoiseModel& first_start = ladder ? *ladder : result.model;
  // One pass over the samples for every likelihood below (both starts and the
  // Allan model's), at the block size the first start asks for.
  const BlockMeans data =
      BlockMeans::Of(samples, LikelihoodBlockSize(first_start, sample_rate_hz, static_cast<long long>(samples.size())));
  LikelihoodFitOptions shared;
  shared.block_size = data.block_size;
  shared.block_means = &data;
  auto ml = RefineByLikelihood(samples, sample_rate_hz, first_start, shared);
  if (!ml) return std::unexpected(ml.error().WithContext("likelihood refinement"));
  // One GM from its Allan fit can end in a fast local optimum (T a few tens
  // of samples, sigma several times the truth, on ~1 record in 100 of white +
  // GM + random walk over 3 h, docs/theory.md): it is refined again from the
  // middle of the record's span on the same block means, and the higher
  // likelihood without a front-end term is kept.
  bool second_start = false;
  if (!ladder && result.spec.gauss_markov_count == 1) {
    auto again = RefineByLikelihood(samples, sample_rate_hz,
                                    GmLadderStart(result.model, sample_rate_hz, samples.size()), shared);
    if (again && again->usable && !HasFrontEnd(again->model, 1.0 / sample_rate_hz) &&
        (!ml->usable || again->neg2_log_likelihood < ml->neg2_log_likelihood)) {
      ml = std::move(again);
      second_start = true;
    }
  }
  if (!ml->usable) {
    result.message += "; likelihood refinement not used (" + ml->termination + ": " + ml->message + ")";
    return false;
  }
  if (ladder && HasFrontEnd(ml->model, 1.0 / sample_rate_hz)) {
    result.message +=
        "; not refined by the likelihood: from GM terms spread across the record it found a front-end term too (the "
        "Allan fit is kept)";
    return false;
  }
  if (ladder && lone_front_end) {
    const auto allan = GaussMarkovNeg2LogLikelihood(samples, sample_rate_hz, result.model, ml->block_size, &data);
    if (!allan || !(ml->neg2_log_likelihood < *allan)) {
      result.message +=
          "; not refined by the likelihood: a slower GM in place of the front-end term does not raise the likelihood "
          "of the block means (the Allan fit is kept)";
      return false;
    }
  }
  result.model.white = ml->model.white;
  if (result.spec.random_walk) result.model.random_walk = ml->model.random_walk;
  for (std::size_t i = 0; i < result.model.gauss_markov.size(); ++i) {
    const bool identifiable = result.model.gauss_markov[i].identifiable;
    result.model.gauss_markov[i] = ml->model.gauss_markov[i];
    result.model.gauss_markov[i].identifiable = identifiable;
    const double s = ml->model.gauss_markov[i].sigma.value, t = ml->model.gauss_markov[i].correlation_time_s.value;
    result.gauss_markov[i].random_walk_equivalent.value = s * std::sqrt(2.0 / t);
    result.gauss_markov[i].white_equivalent.value =
        std::sqrt(WhiteEquivalentSquared(result.model.gauss_markov[i], 1.0 / sample_rate_hz));
  }
  result.message +=
      "; refined by the exact likelihood (docs/theory.md, \"Likelihood refinement and achievable accuracy\")";
  if (ml->block_size > 1)
    result.message += " of the means of blocks of " + std::to_string(ml->block_size) +
                      " samples, N from the spread within the blocks";
  if (ladder)
    result.message += lone_front_end ? ", started from a GM in the middle of the record's span (the Allan fit had put "
                                       "the only one at a front end's T, and the block means hold a slower one)"
                                     : ", started from GM terms spread across the record (the Allan fit had collapsed "
                                       "one onto its lower bound of T)";
  if (second_start)
    result.message +=
        ", from a second start in the middle of the record's span (a higher likelihood than from the Allan fit)";
  return true;
}

}  // namespace sn
