// Model selection (`--model auto`): the beam search over the IEEE-952 terms,
// the tones from the FFT lines and PSD bands, and the tie-break on the fit
// quality. The method and its measured accuracy are in fitters/noise_fit.h.
#include "fitters/model_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "analyzers/psd_bands.h"
#include "fitters/fit_quality.h"
#include "lib/message_text.h"
#include "lib/noise_terms.h"
#include "lib/noise_theory.h"

namespace sn {
namespace {}  // namespace

AllanFitOptions SpecFitOptions(const FitOptions& o) {
  AllanFitOptions a;
  a.reweight_passes = o.reweight_passes;
  a.max_iterations = o.max_iterations;
  a.start_passes = std::min(2, o.reweight_passes);
  a.correlated = o.correlated_weights;
  a.estimate_discrepancy = o.model_discrepancy;
  return a;
}

namespace {

// BIC_w (see noise_fit.h); `samples` is the record's sample count.
// BIC_w (see noise_fit.h); `samples` is the n of the penalty, the same for
// every candidate of one selection.
double Criterion(const SpecFit& fit, const FitOptions& options, double samples) {
  double per_parameter = std::log(std::max(2.0, samples));
  if (options.penalty == SelectionPenalty::kHalfLogSamples) per_parameter *= 0.5;
  if (options.penalty == SelectionPenalty::kLogOctaves) per_parameter = std::log(std::max(2.0, fit.effective_points));
  return fit.objective + fit.log_det + fit.spec.ParameterCount() * per_parameter;
}

// Why a fit cannot be a selection winner; empty when clean.
std::string Unclean(const SpecFit& fit, const ParameterLayout& layout) {
  if (!fit.converged) return "solver: " + fit.termination;
  if (!fit.at_lower_bound.empty()) return fit.at_lower_bound.front() + " at its lower bound (term not supported)";
  // A GM whose T ends at the record length still describes the data (random-walk-
  // like, flagged as such); the criterion, not this rule, weighs its extra parameter.
  for (const auto& name : fit.at_upper_bound) {
    bool is_time = false;
    for (int idx : layout.gm_time) is_time = is_time || name == layout.Name(idx);
    if (!is_time) return name + " at its upper bound";
  }
  return {};
}

// The selection's terms, numbered in the order of lib/noise_terms.h with the
// Gauss-Markov term at its place: 0 quantization, 1 white, 2 bias instability,
// 3 GM, 4 random walk, 5 rate ramp.
constexpr int kGaussMarkovTerm = static_cast<int>(kScalarTermsBeforeGaussMarkov);
constexpr int kSelectionTerms = static_cast<int>(kScalarNoiseTerms.size()) + 1;

const ScalarNoiseTerm& ScalarTerm(int term) {
  return kScalarNoiseTerms[static_cast<std::size_t>(term < kGaussMarkovTerm ? term : term - 1)];
}

ModelSpec Add(ModelSpec s, int term) {
  if (term == kGaussMarkovTerm)
    ++s.gauss_markov_count;
  else
    s.*ScalarTerm(term).in_spec = true;
  return s;
}

bool Has(const ModelSpec& s, int term) {
  return term == kGaussMarkovTerm ? s.gauss_markov_count > 0 : s.*ScalarTerm(term).in_spec;
}

ModelSpec Remove(ModelSpec s, int term) {
  if (term == kGaussMarkovTerm)
    --s.gauss_markov_count;
  else
    s.*ScalarTerm(term).in_spec = false;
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
    m.sinusoids = base->sinusoids;
    for (const ScalarNoiseTerm& t : kScalarNoiseTerms)
      m.*t.in_model = pick(base->*t.in_model, tangent.*t.in_model, spec.*t.in_spec);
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
  ModelSpec without_tones = spec;
  without_tones.sinusoid_count = 0;
  std::vector<NoiseModel> fresh = DefaultStarts(data, without_tones, base != nullptr ? 3 : 10);
  starts.insert(starts.end(), fresh.begin(), fresh.end());
  return starts;
}

// The starts of a spec with the tones held: every start carries them (their
// amplitudes from `base` when it has them).
std::vector<NoiseModel> StartsWithTones(const AllanFitData& data, const ModelSpec& spec, const NoiseModel* base,
                                        const std::vector<SinusoidTerm>& tones) {
  ModelSpec without_tones = spec;
  without_tones.sinusoid_count = 0;
  std::vector<NoiseModel> starts = StartsFrom(data, without_tones, base);
  for (NoiseModel& s : starts)
    s.sinusoids = base != nullptr && base->sinusoids.size() == tones.size() ? base->sinusoids : tones;
  return starts;
}

struct Selected {
  SpecFit fit;
  std::vector<Candidate> candidates;
  std::string reason;
  std::vector<SpecFit> runners_up;  ///< the next best clean fits (at most 3), best first
};

// Criterion margin within which the fit quality decides between candidates.
constexpr double kSelectionTieBand = 6.0;

// Fits already made, by spec text, with their candidate record (shared by the
// passes of one channel's selection; a pass lists every spec it met).
struct CacheEntry {
  std::string key;
  std::optional<SpecFit> fit;  ///< empty when not clean
  Candidate candidate;
};
using FitCache = std::vector<CacheEntry>;

// One beam search with the tones held and the BIC's n = penalty_n.
Expected<Selected> SelectModel(const AllanFitData& data, const FitOptions& options,
                               const std::vector<SinusoidTerm>& tones, double penalty_n, FitCache& cache) {
  Selected out;
  const AllanFitOptions fo = SpecFitOptions(options);
  std::optional<SpecFit> current;
  double current_criterion = std::numeric_limits<double>::infinity();
  auto evaluate = [&](const ModelSpec& spec, const NoiseModel* base) -> std::optional<SpecFit> {
    // A spec met again from another parent is refitted from that parent: the
    // better of the two fits stands (one start path can end in a local minimum
    // that a nested model's parameters avoid).
    CacheEntry* entry = nullptr;
    for (CacheEntry& e : cache)
      if (e.key == spec.ToString()) entry = &e;
    if (entry != nullptr) {
      std::optional<SpecFit>& cached = entry->fit;
      if (base != nullptr && cached.has_value()) {
        auto again = FitAllanSpec(data, spec, StartsWithTones(data, spec, base, tones), fo);
        if (again && again->converged && again->at_lower_bound.empty() &&
            again->objective + again->log_det < cached->objective + cached->log_det - 1e-9 &&
            Unclean(*again, ParameterLayout::For(spec)).empty()) {
          cached = *again;
          entry->candidate.objective = again->objective;
          entry->candidate.model = again->model;
        }
      }
      Candidate c = entry->candidate;
      if (cached) c.criterion = Criterion(*cached, options, penalty_n);
      bool listed = false;
      for (Candidate& listed_c : out.candidates)
        if (listed_c.spec == c.spec) listed_c = c, listed = true;
      if (!listed) out.candidates.push_back(c);
      return cached;
    }
    auto fit = FitAllanSpec(data, spec, StartsWithTones(data, spec, base, tones), fo);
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
    c.model = fit->model;
    c.criterion = Criterion(*fit, options, penalty_n);
    c.note = Unclean(*fit, ParameterLayout::For(spec));
    c.clean = c.note.empty();
    out.candidates.push_back(c);
    if (!c.clean) {
      cache.push_back({spec.ToString(), std::nullopt, c});
      return std::nullopt;
    }
    cache.push_back({spec.ToString(), *fit, c});
    return *fit;
  };
  // A candidate whose only defect is terms at their lower bound is refitted
  // without them ("pruned"): the data say those terms are absent.
  auto evaluate_pruned = [&](const ModelSpec& spec, const NoiseModel* base) -> std::optional<SpecFit> {
    const std::size_t cached_before = cache.size();
    if (auto fit = evaluate(spec, base)) return fit;
    if (cache.size() == cached_before) return std::nullopt;  // cached: already handled
    const Candidate& last = out.candidates.back();
    if (last.note.find("at its lower bound") == std::string::npos) return std::nullopt;
    auto again = FitAllanSpec(data, spec, StartsWithTones(data, spec, base, tones), fo);
    if (!again) return std::nullopt;
    ModelSpec pruned = spec;
    const ParameterLayout layout = ParameterLayout::For(spec);
    // ParameterLayout names a scalar term's parameter "<term>.<parameter>" ("white.density").
    for (const std::string& name : again->at_lower_bound)
      for (const ScalarNoiseTerm& t : kScalarNoiseTerms)
        if (name == std::string(t.name) + "." + std::string(t.parameter)) pruned.*t.in_spec = false;
    // GM terms at a bound: drop one GM per offending term.
    int gm_bad = 0;
    for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i)
      for (const std::string& name : again->at_lower_bound)
        if (name == layout.Name(layout.gm_sigma[i]) || name == layout.Name(layout.gm_time[i])) {
          ++gm_bad;
          break;
        }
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
      const ModelSpec base = level == 1 ? ModelSpec{.sinusoid_count = static_cast<int>(tones.size())} : parent.spec;
      for (int term = 0; term < kSelectionTerms; ++term) {
        if (term == kGaussMarkovTerm ? base.gauss_markov_count >= options.max_gauss_markov : Has(base, term)) continue;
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
    std::sort(next.begin(), next.end(), [&](const SpecFit& a, const SpecFit& b) {
      return Criterion(a, options, penalty_n) < Criterion(b, options, penalty_n);
    });
    const double level_best = Criterion(next.front(), options, penalty_n);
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
    for (int term = 0; term < kSelectionTerms && !improved; ++term) {
      if (!Has(current->spec, term)) continue;
      const ModelSpec spec = Remove(current->spec, term);
      if (spec.ParameterCount() - spec.sinusoid_count == 0) continue;
      const NoiseModel from = current->model;
      auto fit = evaluate(spec, &from);
      if (fit && Criterion(*fit, options, penalty_n) < current_criterion) {
        current = std::move(fit);
        current_criterion = Criterion(*current, options, penalty_n);
        improved = true;
      }
    }
  }
  // Descent from the best larger models: each spec one term smaller is refitted
  // from the larger model's parameters (the better fit stands), so a nested model
  // that ended in a local minimum on its own path (white+gm at 4x the objective
  // of white+gm+random_walk) is reconsidered from where the data put it.
  {
    std::vector<SpecFit> larger;
    for (const CacheEntry& e : cache)
      if (e.fit && e.fit->spec.ParameterCount() > current->spec.ParameterCount()) larger.push_back(*e.fit);
    std::sort(larger.begin(), larger.end(), [&](const SpecFit& a, const SpecFit& b) {
      return Criterion(a, options, penalty_n) < Criterion(b, options, penalty_n);
    });
    if (larger.size() > 3) larger.resize(3);
    for (const SpecFit& big : larger) {
      for (int term = 0; term < kSelectionTerms; ++term) {
        if (!Has(big.spec, term)) continue;
        const ModelSpec spec = Remove(big.spec, term);
        if (spec.ParameterCount() - spec.sinusoid_count == 0) continue;
        auto fit = evaluate(spec, &big.model);
        if (fit && Criterion(*fit, options, penalty_n) < current_criterion) {
          current = std::move(fit);
          current_criterion = Criterion(*current, options, penalty_n);
        }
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
  out.reason = "'" + winner +
               "' has the lowest BIC_w = chi2_w + ln det Sigma + k ln(n) = " + FormatNumber(current_criterion) +
               " among the clean candidates";
  if (runner != nullptr)
    out.reason += "; runner-up '" + runner->spec + "' at +" + FormatNumber(runner->criterion - current_criterion);
  std::vector<SpecFit> clean;
  for (const CacheEntry& e : cache)
    if (e.fit && e.key != winner) clean.push_back(*e.fit);
  std::sort(clean.begin(), clean.end(), [&](const SpecFit& a, const SpecFit& b) {
    return Criterion(a, options, penalty_n) < Criterion(b, options, penalty_n);
  });
  if (clean.size() > 3) clean.resize(3);
  out.runners_up = std::move(clean);
  out.fit = std::move(*current);
  return out;
}

// Tones (IEEE-952 sinusoidal terms) from the FFT lines: greedily, strongest SNR
// first, a line whose tone would show on the curve's tau range is added to the
// winner's spec (amplitude fitted, frequency held) and kept when the criterion
// improves. A narrow band of excess noise gives a line too; its fitted
// amplitude then stands for the band's power at that frequency.
std::optional<SpecFit> AcceptTones(const AllanFitData& data, const std::vector<SpecFit>& bases,
                                   std::span<const SpectralLine> lines, const FitOptions& options, double penalty_n) {
  const SpecFit& winner = bases.front();
  std::vector<SpectralLine> ranked(lines.begin(), lines.end());
  // Tones only refine what the lines and bands say; they never replace the terms.
  std::sort(ranked.begin(), ranked.end(),
            [](const SpectralLine& a, const SpectralLine& b) { return a.snr_db > b.snr_db; });
  const double tau_min = static_cast<double>(data.m.front()) * data.tau0_s;
  const double tau_max = static_cast<double>(data.m.back()) * data.tau0_s;
  const double nyquist = 0.5 / data.tau0_s;
  std::vector<SinusoidTerm> tones;
  std::optional<SpecFit> improved;
  SpecFit best = winner;
  double best_criterion = Criterion(winner, options, penalty_n);
  int tried = 0;
  for (const SpectralLine& line : ranked) {
    if (static_cast<int>(tones.size()) >= options.max_sinusoids || tried >= 2 * options.max_sinusoids) break;
    // The tone's ADEV peaks at tau = 0.37 / f0; it must lie inside the curve.
    const double tau_peak = 0.371 / line.freq_hz;
    if (!(line.freq_hz > 0.0) || line.freq_hz >= nyquist || tau_peak > tau_max || tau_peak < 0.5 * tau_min) continue;
    bool near = false;  // one tone per lobe: the curve cannot tell two closer than a factor 1.5
    for (const SinusoidTerm& t : tones)
      near = near || std::abs(std::log(t.frequency_hz / line.freq_hz)) < std::log(1.5);
    if (near) continue;
    ++tried;
    // Two amplitudes: the line's own, and one that lifts the curve at its peak by a third.
    std::size_t j_peak = 0;
    for (std::size_t j = 0; j < data.m.size(); ++j)
      if (std::abs(std::log(static_cast<double>(data.m[j]) * data.tau0_s / tau_peak)) <
          std::abs(std::log(static_cast<double>(data.m[j_peak]) * data.tau0_s / tau_peak)))
        j_peak = j;
    const double unit = theory::SinusoidAllanVariance(1.0, line.freq_hz, data.m[j_peak], data.tau0_s);
    // The tone on the current best model and, until one is accepted, on the
    // runners-up: a tone can make a model that lost to a simpler one the better.
    std::vector<const SpecFit*> on{&best};
    if (tones.empty())
      for (std::size_t b = 1; b < bases.size(); ++b) on.push_back(&bases[b]);
    std::optional<SpecFit> accepted;
    for (const SpecFit* base : on) {
      ModelSpec spec = base->spec;
      ++spec.sinusoid_count;
      std::vector<NoiseModel> starts;
      for (double a : {line.amplitude, unit > 0.0 ? std::sqrt(0.33 * data.av[j_peak] / unit) : line.amplitude}) {
        NoiseModel s = base->model;
        s.sinusoids.push_back(SinusoidTerm{Parameter{std::max(a, 1e-300)}, line.freq_hz});
        starts.push_back(s);
      }
      auto fit = FitAllanSpec(data, spec, starts, SpecFitOptions(options));
      if (!fit || !Unclean(*fit, ParameterLayout::For(spec)).empty()) continue;
      const double c = Criterion(*fit, options, penalty_n);
      if (c < best_criterion) best_criterion = c, accepted = *fit;
    }
    if (accepted) {
      best = *accepted;
      tones = best.model.sinusoids;
      improved = best;
    }
  }
  return improved;
}

}  // namespace

Expected<ModelSelection> SelectNoiseModel(const AllanCurve& allan, const AllanFitData& data, const PsdEstimate* psd,
                                          const FitOptions& options, std::span<const SpectralLine> lines) {
  FitCache cache;
  double penalty_n = static_cast<double>(data.samples);
  auto selected = SelectModel(data, options, {}, penalty_n, cache);
  if (!selected) return std::unexpected(selected.error());
  // When the winner's model discrepancy limits the information the curve
  // carries (a real sensor), the BIC's n is that information, the same for
  // every candidate, and the selection runs again with it (from the fits made).
  if (selected->fit.information_samples < 0.5 * penalty_n) {
    penalty_n = selected->fit.information_samples;
    auto again = SelectModel(data, options, {}, penalty_n, cache);
    if (!again) return std::unexpected(again.error());
    selected = std::move(again);
  }
  std::vector<SpecFit> bases{selected->fit};
  bases.insert(bases.end(), selected->runners_up.begin(), selected->runners_up.end());
  std::vector<SpectralLine> seeds(lines.begin(), lines.end());
  if (psd != nullptr) {
    const std::vector<SpectralLine> bands = FindPsdBands(*psd);
    seeds.insert(seeds.end(), bands.begin(), bands.end());
  }
  if (auto toned = AcceptTones(data, bases, seeds, options, penalty_n)) {
    // The tones change what the other terms must describe: select again with them held,
    // and keep the best of that selection and the toned model found.
    const std::vector<SinusoidTerm> tones = toned->model.sinusoids;
    auto with = SelectModel(data, options, tones, penalty_n, cache);
    if (!with || Criterion(toned.value(), options, penalty_n) < Criterion(with->fit, options, penalty_n)) {
      Candidate c;
      c.spec = toned->spec.ToString();
      c.parameters = toned->spec.ParameterCount();
      c.objective = toned->objective;
      c.model = toned->model;
      c.criterion = Criterion(*toned, options, penalty_n);
      c.clean = true;
      c.note = "selected";
      Selected s;
      s.fit = *toned;
      s.candidates = with ? with->candidates : std::vector<Candidate>{};
      s.candidates.push_back(c);
      s.reason = "'" + c.spec +
                 "': the best model with tones from the FFT lines and PSD bands, BIC_w = " + FormatNumber(c.criterion);
      with = std::move(s);
    } else {
      with->reason += "; with " + std::to_string(tones.size()) + " tone(s) from the FFT lines and PSD bands held";
    }
    if (Criterion(with->fit, options, penalty_n) < Criterion(selected->fit, options, penalty_n)) {
      for (Candidate& c : selected->candidates)
        if (c.note == "selected") c.note = "best without the tones";
      with->candidates.insert(with->candidates.begin(), selected->candidates.begin(), selected->candidates.end());
      selected = std::move(with);
    }
  }
  if (penalty_n < static_cast<double>(data.samples))
    selected->reason += "; BIC n = " + std::to_string(static_cast<long long>(penalty_n)) +
                        " (the information the curve carries at the model discrepancy " +
                        FormatNumber(selected->fit.discrepancy) + ")";
  // Among the models the criterion cannot tell apart (within 6: less than
  // "strong" evidence on the Kass-Raftery scale), the one that misses the
  // measured curve outside its band (fitters/fit_quality.h) at fewer taus is the
  // better description of the data.
  {
    const double best_criterion = Criterion(selected->fit, options, penalty_n);
    const int first_outside = AssessFitQuality(allan, selected->fit.model).outside_count;
    int best_outside = first_outside;
    const SpecFit* better = nullptr;
    for (const SpecFit& r : selected->runners_up) {
      if (best_outside == 0) break;
      if (Criterion(r, options, penalty_n) - best_criterion > kSelectionTieBand) continue;
      const int outside = AssessFitQuality(allan, r.model).outside_count;
      if (outside < best_outside) best_outside = outside, better = &r;
    }
    if (better != nullptr) {
      const std::string was = selected->fit.spec.ToString(), now = better->spec.ToString();
      for (Candidate& c : selected->candidates) {
        if (c.spec == was && c.note == "selected")
          c.note = "lowest criterion, but outside the curve's band at " + std::to_string(first_outside) + " taus";
        if (c.spec == now && c.clean) c.note = "selected";
      }
      selected->reason = "'" + now + "' is within " + FormatNumber(kSelectionTieBand) + " of the lowest BIC_w ('" +
                         was + "', +" + FormatNumber(Criterion(*better, options, penalty_n) - best_criterion) +
                         ") and follows the measured curve at more taus (" + std::to_string(best_outside) + " vs " +
                         std::to_string(first_outside) + " outside the band); " + selected->reason;
      selected->fit = *better;
    }
  }
  return ModelSelection{std::move(selected->fit), std::move(selected->candidates), std::move(selected->reason)};
}

}  // namespace sn
