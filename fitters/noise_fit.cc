#include "fitters/noise_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "fitters/bootstrap.h"
#include "fitters/likelihood_fit.h"

namespace sn {
namespace {

AllanFitOptions SpecOptions(const FitOptions& o) {
  AllanFitOptions a;
  a.reweight_passes = o.reweight_passes;
  a.max_iterations = o.max_iterations;
  a.start_passes = std::min(2, o.reweight_passes);
  a.correlated = o.correlated_weights;
  return a;
}

// BIC_w (see noise_fit.h); `samples` is the record's sample count.
double Criterion(const SpecFit& fit, const FitOptions& options, long long samples) {
  double per_parameter = std::log(std::max(2.0, static_cast<double>(samples)));
  if (options.penalty == SelectionPenalty::kHalfLogSamples) per_parameter *= 0.5;
  if (options.penalty == SelectionPenalty::kLogOctaves) per_parameter = std::log(std::max(2.0, fit.effective_points));
  return fit.objective + fit.log_det + fit.spec.ParameterCount() * per_parameter;
}

// Why a fit cannot be a selection winner; empty when clean.
std::string Unclean(const SpecFit& fit, const ParameterLayout& layout) {
  if (!fit.converged) return "solver: " + fit.termination;
  if (!fit.at_lower_bound.empty()) return fit.at_lower_bound.front() + " at its lower bound (term not supported)";
  for (std::size_t i = 0; i < layout.gm_time.size(); ++i)
    for (const auto& name : fit.at_upper_bound)
      if (name == layout.Name(layout.gm_time[i])) return name + " at the record length (random-walk-like)";
  if (!fit.at_upper_bound.empty()) return fit.at_upper_bound.front() + " at its upper bound";
  return {};
}

ModelSpec Add(ModelSpec s, int term) {
  switch (term) {
    case 0: s.quantization = true; break;
    case 1: s.white = true; break;
    case 2: s.bias_instability = true; break;
    case 3: ++s.gauss_markov_count; break;
    case 4: s.random_walk = true; break;
    default: s.rate_ramp = true; break;
  }
  return s;
}

bool Has(const ModelSpec& s, int term) {
  switch (term) {
    case 0: return s.quantization;
    case 1: return s.white;
    case 2: return s.bias_instability;
    case 3: return s.gauss_markov_count > 0;
    case 4: return s.random_walk;
    default: return s.rate_ramp;
  }
}

ModelSpec Remove(ModelSpec s, int term) {
  switch (term) {
    case 0: s.quantization = false; break;
    case 1: s.white = false; break;
    case 2: s.bias_instability = false; break;
    case 3: --s.gauss_markov_count; break;
    case 4: s.random_walk = false; break;
    default: s.rate_ramp = false; break;
  }
  return s;
}

// Starts for `spec` built from a fitted smaller model plus the tangent guess of the new terms.
std::vector<NoiseModel> StartsFrom(const AllanFitData& data, const ModelSpec& spec, const NoiseModel* base) {
  std::vector<NoiseModel> starts;
  if (base != nullptr) {
    const NoiseModel tangent = TangentStart(data, spec, {});
    auto pick = [](const std::optional<Parameter>& b, const std::optional<Parameter>& t, bool want) {
      std::optional<Parameter> out;
      if (want) out = b ? Parameter{b->value} : Parameter{0.3 * t->value};  // a new term starts small
      return out;
    };
    NoiseModel m;
    m.quantization = pick(base->quantization, tangent.quantization, spec.quantization);
    m.white = pick(base->white, tangent.white, spec.white);
    m.bias_instability = pick(base->bias_instability, tangent.bias_instability, spec.bias_instability);
    m.random_walk = pick(base->random_walk, tangent.random_walk, spec.random_walk);
    m.rate_ramp = pick(base->rate_ramp, tangent.rate_ramp, spec.rate_ramp);
    const int kept = std::min<int>(static_cast<int>(base->gauss_markov.size()), spec.gauss_markov_count);
    for (int i = 0; i < kept; ++i)
      m.gauss_markov.push_back({Parameter{base->gauss_markov[i].sigma.value},
                                Parameter{base->gauss_markov[i].correlation_time_s.value}, true});
    if (spec.gauss_markov_count > kept) {
      // A new GM at each of several correlation times across the curve.
      const ModelSpec one{.gauss_markov_count = 1};
      for (const NoiseModel& g : DefaultStarts(data, one, 6)) {
        NoiseModel with = m;
        for (int i = kept; i < spec.gauss_markov_count; ++i)
          with.gauss_markov.push_back({Parameter{0.5 * g.gauss_markov[0].sigma.value},
                                       Parameter{g.gauss_markov[0].correlation_time_s.value}, true});
        starts.push_back(with);
      }
    } else {
      starts.push_back(m);
    }
  }
  std::vector<NoiseModel> fresh = DefaultStarts(data, spec, base != nullptr ? 3 : 10);
  starts.insert(starts.end(), fresh.begin(), fresh.end());
  return starts;
}

struct Selected {
  SpecFit fit;
  std::vector<Candidate> candidates;
  std::string reason;
};

Expected<Selected> SelectModel(const AllanFitData& data, const FitOptions& options) {
  Selected out;
  const AllanFitOptions fo = SpecOptions(options);
  std::optional<SpecFit> current;
  double current_criterion = std::numeric_limits<double>::infinity();
  std::vector<std::pair<std::string, std::optional<SpecFit>>> cache;
  auto evaluate = [&](const ModelSpec& spec, const NoiseModel* base) -> std::optional<SpecFit> {
    for (const auto& [key, value] : cache)
      if (key == spec.ToString()) return value;
    auto fit = FitAllanSpec(data, spec, StartsFrom(data, spec, base), fo);
    Candidate c;
    c.spec = spec.ToString();
    c.parameters = spec.ParameterCount();
    if (!fit) {
      c.note = "fit failed: " + fit.error().message;
      c.criterion = std::numeric_limits<double>::max();
      out.candidates.push_back(c);
      return std::nullopt;
    }
    c.objective = fit->objective;
    c.criterion = Criterion(*fit, options, data.samples);
    c.note = Unclean(*fit, ParameterLayout::For(spec));
    c.clean = c.note.empty();
    out.candidates.push_back(c);
    if (!c.clean) {
      cache.emplace_back(spec.ToString(), std::nullopt);
      return std::nullopt;
    }
    cache.emplace_back(spec.ToString(), *fit);
    return *fit;
  };
  // A candidate whose only defect is terms at their lower bound is refitted
  // without them ("pruned"): the data say those terms are absent.
  auto evaluate_pruned = [&](const ModelSpec& spec, const NoiseModel* base) -> std::optional<SpecFit> {
    const std::size_t before = out.candidates.size();
    if (auto fit = evaluate(spec, base)) return fit;
    if (out.candidates.size() == before) return std::nullopt;  // cached: already handled
    const Candidate& last = out.candidates.back();
    if (last.note.find("at its lower bound") == std::string::npos) return std::nullopt;
    auto again = FitAllanSpec(data, spec, StartsFrom(data, spec, base), fo);
    if (!again) return std::nullopt;
    ModelSpec pruned = spec;
    const ParameterLayout layout = ParameterLayout::For(spec);
    for (const std::string& name : again->at_lower_bound) {
      if (name == "quantization.q") pruned.quantization = false;
      else if (name == "white.density") pruned.white = false;
      else if (name == "bias_instability.b") pruned.bias_instability = false;
      else if (name == "random_walk.density") pruned.random_walk = false;
      else if (name == "rate_ramp.r") pruned.rate_ramp = false;
    }
    // GM terms at a bound: drop one GM per offending term.
    int gm_bad = 0;
    for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i)
      for (const std::string& name : again->at_lower_bound)
        if (name == layout.Name(layout.gm_sigma[i]) || name == layout.Name(layout.gm_time[i])) { ++gm_bad; break; }
    pruned.gauss_markov_count -= gm_bad;
    if (pruned == spec || pruned.ParameterCount() == 0) return std::nullopt;
    for (const Candidate& c : out.candidates)
      if (c.spec == pruned.ToString()) return std::nullopt;  // already considered
    return evaluate(pruned, nullptr);
  };

  // Beam search over the terms: each level adds one term to each of the
  // kBeam best specs of the previous level (a greedy single path gets stuck
  // when a cheaper proxy term, e.g. bias instability for a GM hump plus a
  // random-walk rise, wins an early step). Levels continue while the best
  // criterion improves, and always up to three terms.
  constexpr int kBeam = 3;
  std::vector<SpecFit> beam;
  for (int level = 1; level <= 8; ++level) {
    std::vector<SpecFit> next;
    std::vector<std::string> seen;
    const std::vector<SpecFit> parents = level == 1 ? std::vector<SpecFit>(1) : beam;
    for (const SpecFit& parent : parents) {
      const ModelSpec base = level == 1 ? ModelSpec{} : parent.spec;
      for (int term = 0; term < 6; ++term) {
        if (term == 3 ? base.gauss_markov_count >= options.max_gauss_markov : Has(base, term)) continue;
        const ModelSpec spec = Add(base, term);
        if (std::find(seen.begin(), seen.end(), spec.ToString()) != seen.end()) continue;
        seen.push_back(spec.ToString());
        auto fit = evaluate_pruned(spec, level == 1 ? nullptr : &parent.model);
        if (!fit) continue;
        bool duplicate = false;
        for (const SpecFit& f : next) duplicate = duplicate || f.spec == fit->spec;
        if (!duplicate) next.push_back(std::move(*fit));
      }
    }
    if (next.empty()) break;
    std::sort(next.begin(), next.end(),
              [&](const SpecFit& a, const SpecFit& b) { return Criterion(a, options, data.samples) < Criterion(b, options, data.samples); });
    const double level_best = Criterion(next.front(), options, data.samples);
    const bool improved = level_best < current_criterion;
    if (improved) {
      current = next.front();
      current_criterion = level_best;
    }
    if (!improved && level >= 3) break;
    if (next.size() > kBeam) next.resize(kBeam);
    beam = std::move(next);
  }
  if (!current) return NumericalError("model selection: no candidate model gave a clean fit");

  // Backward sweep.
  bool improved = true;
  while (improved && current->spec.ParameterCount() > 1) {
    improved = false;
    for (int term = 0; term < 6 && !improved; ++term) {
      if (!Has(current->spec, term)) continue;
      const ModelSpec spec = Remove(current->spec, term);
      if (spec.ParameterCount() == 0) continue;
      auto fit = evaluate(spec, nullptr);
      if (fit && Criterion(*fit, options, data.samples) < current_criterion) {
        current = std::move(fit);
        current_criterion = Criterion(*current, options, data.samples);
        improved = true;
      }
    }
  }
  // The same spec can appear several times in the list (refits from other
  // parents); the winner is the spec of the best one.

  // Reason: the winner against the best other clean candidate.
  const std::string winner = current->spec.ToString();
  const Candidate* runner = nullptr;
  for (const Candidate& c : out.candidates)
    if (c.clean && c.spec != winner && (runner == nullptr || c.criterion < runner->criterion)) runner = &c;
  for (Candidate& c : out.candidates)
    if (c.spec == winner && c.clean) c.note = "selected";
  out.reason = "'" + winner + "' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = " + std::to_string(current_criterion) +
               " among the clean candidates";
  if (runner != nullptr)
    out.reason += "; runner-up '" + runner->spec + "' at +" + std::to_string(runner->criterion - current_criterion);
  out.fit = std::move(*current);
  return out;
}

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
      for (int j = 0; j < layout.size; ++j) c[i * layout.size + j] = fit.log_covariance[perm[i] * layout.size + perm[j]];
    fit.log_covariance = c;
  }
  std::vector<GaussMarkovTerm> gm(g);
  for (std::size_t i = 0; i < g; ++i) gm[i] = fit.model.gauss_markov[order[i]];
  fit.model.gauss_markov = gm;
  fit.log_params = p;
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
  if (reweight_passes < 1)
    return UsageError("FitOptions::reweight_passes = " + std::to_string(reweight_passes) + "; required >= 1");
  if (max_iterations < 1)
    return UsageError("FitOptions::max_iterations = " + std::to_string(max_iterations) + "; required >= 1");
  if (bootstrap < 0 || bootstrap == 1)
    return UsageError("FitOptions::bootstrap = " + std::to_string(bootstrap) + "; required 0 (off) or >= 2");
  if (bootstrap_threads < 1)
    return UsageError("FitOptions::bootstrap_threads = " + std::to_string(bootstrap_threads) + "; required >= 1");
  if (!(agreement_z > 0.0))
    return UsageError("FitOptions::agreement_z = " + std::to_string(agreement_z) + "; required > 0");
  if (!(identifiable_max_fraction > 0.0) || identifiable_max_fraction > 1.0)
    return UsageError("FitOptions::identifiable_max_fraction = " + std::to_string(identifiable_max_fraction) +
                      "; required in (0, 1]");
  if (!(white_like_samples >= 0.0))
    return UsageError("FitOptions::white_like_samples = " + std::to_string(white_like_samples) + "; required >= 0");
  return {};
}

Expected<FitResult> FitNoiseModel(const AllanCurve& allan, const PsdEstimate* psd, const FitOptions& options) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  auto data = PrepareAllanFitData(allan);
  if (!data) return std::unexpected(data.error());

  FitResult result;
  SpecFit fit;
  if (options.auto_select) {
    auto selected = SelectModel(*data, options);
    if (!selected) return std::unexpected(selected.error());
    fit = std::move(selected->fit);
    result.candidates = std::move(selected->candidates);
    result.selection_reason = std::move(selected->reason);
  } else {
    auto fixed = FitAllanSpec(*data, options.spec, DefaultStarts(*data, options.spec), SpecOptions(options));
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
  result.usable = fit.converged && fit.at_lower_bound.empty();
  std::string notes = fit.message;
  for (const auto& name : fit.at_lower_bound) notes += "; " + name + " ended at its lower bound (term not supported by the data)";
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

  // Identifiability of each GM (noise-models.md 8.1).
  const double record = data->RecordLengthS();
  for (std::size_t i = 0; i < result.model.gauss_markov.size(); ++i) {
    GaussMarkovTerm& gm = result.model.gauss_markov[i];
    GaussMarkovDiagnostics d;
    const double s = gm.sigma.value, t = gm.correlation_time_s.value;
    d.random_walk_like = t > options.identifiable_max_fraction * record;
    d.white_like = t < options.white_like_samples * data->tau0_s;
    gm.identifiable = !d.random_walk_like && !d.white_like;
    d.random_walk_equivalent.value = s * std::sqrt(2.0 / t);
    d.white_equivalent.value = s * std::sqrt(2.0 * t);
    if (!fit.log_covariance.empty()) {
      const int a = layout.gm_sigma[i], b = layout.gm_time[i], P = layout.size;
      const double vs = fit.log_covariance[a * P + a], vt = fit.log_covariance[b * P + b],
                   c = fit.log_covariance[a * P + b];
      // ln K = ln sigma - ln T / 2 + const; ln N = ln sigma + ln T / 2 + const.
      d.random_walk_equivalent.stderr_ = d.random_walk_equivalent.value * std::sqrt(std::max(0.0, vs + 0.25 * vt - c));
      d.white_equivalent.stderr_ = d.white_equivalent.value * std::sqrt(std::max(0.0, vs + 0.25 * vt + c));
    }
    if (d.random_walk_like)
      notes += "; gauss_markov[" + std::to_string(i) + "]: T > L/3, sigma and T not identifiable, K_eq = " +
               std::to_string(d.random_walk_equivalent.value);
    if (d.white_like)
      notes += "; gauss_markov[" + std::to_string(i) + "]: T of a few samples, white-like, N_eq = " +
               std::to_string(d.white_equivalent.value);
    result.gauss_markov.push_back(d);
  }

  result.classical = ReadClassicalFigures(allan);

  if (psd != nullptr && options.fit_psd) {
    auto pdata = PreparePsdFitData(*psd);
    ModelSpec psd_spec = fit.spec;
    psd_spec.rate_ramp = false;
    if (pdata && psd_spec.ParameterCount() > 0) {
      AllanFitOptions po = SpecOptions(options);
      auto pfit = FitPsdSpec(*pdata, fit.spec, fit.model, po);
      if (pfit) {
        result.psd = CompareFits(fit, *pfit, options.agreement_z);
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
    bo.fit = SpecOptions(options);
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
    if (reps->failed > 0) notes += "; bootstrap: " + std::to_string(reps->failed) + " replicates failed and were left out";
  }

  result.message = notes;
  result.allan_fit = std::move(fit);
  return result;
}

}  // namespace sn

namespace sn {

Expected<bool> ApplyLikelihoodRefinement(std::span<const double> samples, double sample_rate_hz, FitResult& result,
                                         bool force) {
  const double record = static_cast<double>(samples.size()) / sample_rate_hz;
  if (!SupportsLikelihoodRefinement(result.spec)) return false;
  if (!force && !ShouldRefineByLikelihood(result.model, record)) return false;
  auto ml = RefineByLikelihood(samples, sample_rate_hz, result.model);
  if (!ml) return std::unexpected(ml.error().WithContext("likelihood refinement"));
  if (!ml->usable) {
    result.message += "; likelihood refinement not used (" + ml->termination + ": " + ml->message + ")";
    return false;
  }
  result.model.white = ml->model.white;
  if (result.spec.random_walk) result.model.random_walk = ml->model.random_walk;
  for (std::size_t i = 0; i < result.model.gauss_markov.size(); ++i) {
    const bool identifiable = result.model.gauss_markov[i].identifiable;
    result.model.gauss_markov[i] = ml->model.gauss_markov[i];
    result.model.gauss_markov[i].identifiable = identifiable;
    const double s = ml->model.gauss_markov[i].sigma.value, t = ml->model.gauss_markov[i].correlation_time_s.value;
    result.gauss_markov[i].random_walk_equivalent.value = s * std::sqrt(2.0 / t);
    result.gauss_markov[i].white_equivalent.value = s * std::sqrt(2.0 * t);
  }
  result.message += "; refined by the exact likelihood (record < 300 T; noise-models.md 8)";
  if (ml->block_size > 1)
    result.message += " of the means of blocks of " + std::to_string(ml->block_size) + " samples, N kept from the Allan fit";
  return true;
}

}  // namespace sn
