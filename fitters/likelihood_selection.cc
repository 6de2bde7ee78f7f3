#include "fitters/likelihood_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fitters/parameter_layout.h"
#include "lib/chi_square.h"
#include "lib/message_text.h"

namespace sn {
namespace {

constexpr std::size_t kMinBlocks = 64;
// Most block means one candidate's likelihood reads (the cost of a long record
// without a visible correlated term, where the block-length rule gives m = 1).
constexpr long long kMaxBlocks = 50000;

std::vector<ModelSpec> Family(const FitResult& winner, const FitOptions& options) {
  const int most_gm = winner.spec.gauss_markov_count >= 3 ? 3 : std::min(2, options.max_gauss_markov);
  std::vector<ModelSpec> family;
  for (int g = 0; g <= most_gm; ++g)
    for (bool flicker : {false, true}) {
      if (flicker && g > 1) continue;
      for (bool walk : {false, true}) {
        // A flicker floor with a GM and a random walk: four slow terms that
        // few records separate, and the most costly likelihood of the family.
        if (flicker && g == 1 && walk) continue;
        family.push_back(
            ModelSpec{.white = true, .bias_instability = flicker, .gauss_markov_count = g, .random_walk = walk});
      }
    }
  return family;
}

// A start the likelihood can move from: every term at a value the record would
// just show, where the Allan fit left it at its bound (at ~0 the gradient in
// the log-parameter vanishes). "Just shows" is the white AV at a quarter of the
// record, N^2 / (L/4): a random walk with K^2 tau / 3 equal to it, a flicker
// plateau (2 ln2 / pi) B^2 equal to it.
NoiseModel VisibleStart(NoiseModel start, double white, double record_s, double tau0) {
  const double quarter = 0.25 * record_s;
  const double floor_av = white * white / quarter;
  if (start.random_walk && !(start.random_walk->value > 1e-6 * std::sqrt(3.0 * floor_av / quarter)))
    start.random_walk = Parameter{std::sqrt(3.0 * floor_av / quarter)};
  if (start.bias_instability &&
      !(start.bias_instability->value > 1e-6 * std::sqrt(floor_av * std::numbers::pi / (2.0 * std::log(2.0)))))
    start.bias_instability = Parameter{std::sqrt(floor_av * std::numbers::pi / (2.0 * std::log(2.0)))};
  for (GaussMarkovTerm& gm : start.gauss_markov) {
    double t = gm.correlation_time_s.value;
    if (!(t > 2.0 * tau0)) t = 2.0 * tau0;
    if (!(t < 10.0 * record_s)) t = 10.0 * record_s;
    gm.correlation_time_s = Parameter{t};
    const double visible = white / std::sqrt(t);  // its hump at the white level near tau = T
    if (!(gm.sigma.value > 1e-6 * visible)) gm.sigma = Parameter{visible};
  }
  start.white = Parameter{white};
  return start;
}

// True when `larger` is `smaller` with one more term.
bool OneTermLarger(const ModelSpec& larger, const ModelSpec& smaller) {
  const int gm = larger.gauss_markov_count - smaller.gauss_markov_count;
  const int rw = (larger.random_walk ? 1 : 0) - (smaller.random_walk ? 1 : 0);
  const int bi = (larger.bias_instability ? 1 : 0) - (smaller.bias_instability ? 1 : 0);
  return gm >= 0 && rw >= 0 && bi >= 0 && gm + rw + bi == 1;
}

// The price of a spec's slow terms (see the header): with J of them, each at
// the (1 - alpha / J) point of chi2(its parameter count), Bonferroni over the
// terms a J-term model could have added spuriously.
double Price(const ModelSpec& spec, const LikelihoodSelectionOptions& o) {
  const int one = (spec.random_walk ? 1 : 0) + (spec.bias_instability ? 1 : 0);
  const int terms = one + spec.gauss_markov_count;
  if (terms == 0) return 0.0;
  const double p = 1.0 - o.false_alarm / terms;
  return one * ChiSquareQuantileOrNaN(p, 1.0) + spec.gauss_markov_count * ChiSquareQuantileOrNaN(p, 2.0);
}

}  // namespace

Status LikelihoodSelectionOptions::Validate() const {
  if (!(false_alarm > 0.0 && false_alarm < 1.0))
    return UsageError("LikelihoodSelectionOptions::false_alarm = " + FormatNumber(false_alarm) +
                      "; required in (0, 1)");
  if (!(flicker_margin >= 0.0) || !std::isfinite(flicker_margin))
    return UsageError("LikelihoodSelectionOptions::flicker_margin = " + FormatNumber(flicker_margin) +
                      "; required finite and >= 0");
  if (!(ramp_z > 0.0) || !std::isfinite(ramp_z))
    return UsageError("LikelihoodSelectionOptions::ramp_z = " + FormatNumber(ramp_z) + "; required finite and > 0");
  return {};
}

Expected<LikelihoodSelection> SelectByLikelihood(std::span<const double> y, double sample_rate_hz,
                                                 const AllanCurve& allan, const FitResult& allan_winner,
                                                 const FitOptions& options,
                                                 const LikelihoodSelectionOptions& selection) {
  if (Status s = selection.Validate(); !s) return std::unexpected(s.error());
  LikelihoodSelection out;
  const double tau0 = 1.0 / sample_rate_hz;
  const long long n = static_cast<long long>(y.size());
  const double record_s = static_cast<double>(n) * tau0;
  if (!allan_winner.model.white || !(allan_winner.model.white->value > 0.0)) {
    out.reason = "not applicable: the Allan winner has no white noise";
    return out;
  }
  if (allan_winner.spec.quantization || allan_winner.spec.sinusoid_count > 0 || HasFrontEnd(allan_winner.model, tau0)) {
    out.reason = "not applicable: the Allan winner has a front-end term or tones, which the likelihood family lacks";
    return out;
  }
  if (allan_winner.discrepancy > kLikelihoodMaxDiscrepancy) {
    out.reason = "not applicable: model discrepancy " + FormatNumber(allan_winner.discrepancy) +
                 " (no closed-form family follows this curve exactly)";
    return out;
  }
  const double white = allan_winner.model.white->value;

  // The candidates' starts: each spec's Allan fit.
  FitOptions fixed = options;
  fixed.auto_select = false;
  fixed.fit_psd = false;
  fixed.bootstrap = 0;
  struct Start {
    ModelSpec spec;
    NoiseModel model;
    std::string note;
  };
  std::vector<Start> starts;
  for (const ModelSpec& spec : Family(allan_winner, options)) {
    Start s{spec, {}, {}};
    if (spec.ParameterCount() == 1) {
      s.model.white = Parameter{white};
    } else {
      fixed.spec = spec;
      auto fit = FitNoiseModel(allan, nullptr, fixed);
      if (!fit) {
        s.note = "no Allan fit to start from: " + fit.error().message;
      } else {
        s.model = fit->model;
        s.model.sinusoids.clear();
        s.model.rate_ramp.reset();
      }
    }
    if (s.note.empty()) s.model = VisibleStart(s.model, white, record_s, tau0);
    starts.push_back(std::move(s));
  }

  // One block length for all: the block-length rule of the Allan winner
  // (fitters/likelihood_fit.h: the correlated terms' PSD at most 1 % of the
  // white level at the block means' Nyquist frequency, blocks shorter than a
  // tenth of the shortest T), or of the white + random_walk candidate when the
  // winner is white alone; at most
  // kMaxBlocks blocks.
  long long m = LikelihoodBlockSize(allan_winner.model, sample_rate_hz, n);
  if (allan_winner.spec.gauss_markov_count == 0 && !allan_winner.spec.random_walk &&
      !allan_winner.spec.bias_instability)
    for (const Start& s : starts)
      if (s.note.empty() && s.spec == ModelSpec{.white = true, .random_walk = true})
        m = LikelihoodBlockSize(s.model, sample_rate_hz, n);
  m = std::max(m, (n + kMaxBlocks - 1) / kMaxBlocks);
  if (static_cast<std::size_t>(n / m) < kMinBlocks) {
    out.reason = "not applicable: " + std::to_string(n / m) + " block means of " + std::to_string(m) +
                 " samples; need >= " + std::to_string(kMinBlocks);
    return out;
  }
  out.block_size = m;

  // One pass over the samples for every member and start.
  const BlockMeans block_means = BlockMeans::Of(y, m);
  LikelihoodFitOptions lo;
  lo.block_size = m;
  lo.block_means = &block_means;
  const LikelihoodCandidate* best = nullptr;
  std::vector<NoiseModel> fitted(starts.size());
  out.candidates.reserve(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    const Start& s = starts[i];
    LikelihoodCandidate c;
    c.spec = s.spec.ToString();
    c.parameters = s.spec.ParameterCount() - (m > 1 ? 1 : 0);
    // Starts: the spec's own Allan fit, then each fitted candidate one term
    // smaller with that term added where it would just show, when the
    // likelihood there is already better than where the own start ended (a
    // larger model must not end below a smaller one; from its own Allan fit it
    // may land in another basin).
    auto refine_from = [&](const NoiseModel& start) {
      auto ml = RefineByLikelihood(y, sample_rate_hz, start, lo);
      if (!ml) {
        if (!c.usable && c.note.empty()) c.note = ml.error().message;
        return;
      }
      const bool first = !fitted[i].white.has_value();
      const bool better = first || (ml->usable && (!c.usable || ml->neg2_log_likelihood < c.neg2_log_likelihood));
      if (!better) return;
      c.neg2_log_likelihood = ml->neg2_log_likelihood;
      c.criterion = c.neg2_log_likelihood + Price(s.spec, selection);
      c.usable = ml->usable && std::isfinite(c.criterion);
      c.note = ml->usable ? "" : ml->termination + (ml->message.empty() ? "" : ": " + ml->message);
      fitted[i] = ml->model;
    };
    if (s.note.empty())
      refine_from(s.model);
    else
      c.note = s.note;
    for (std::size_t j = 0; j < i; ++j) {
      if (!out.candidates[j].usable || !OneTermLarger(s.spec, starts[j].spec)) continue;
      NoiseModel grown = fitted[j];
      if (s.spec.random_walk && !grown.random_walk) grown.random_walk = Parameter{0.0};
      if (s.spec.bias_instability && !grown.bias_instability) grown.bias_instability = Parameter{0.0};
      if (s.spec.gauss_markov_count > static_cast<int>(grown.gauss_markov.size()))
        grown.gauss_markov.push_back({Parameter{0.0}, Parameter{0.1 * record_s}, true});
      grown = VisibleStart(grown, white, record_s, tau0);
      auto at_start = GaussMarkovNeg2LogLikelihood(y, sample_rate_hz, grown, m, &block_means);
      if (fitted[i].white.has_value() && c.usable && at_start && *at_start >= c.neg2_log_likelihood) continue;
      refine_from(grown);
    }
    out.candidates.push_back(c);
  }
  // The best without bias instability, then the best with it, which must win by flicker_margin.
  std::size_t winner = 0;
  for (bool flicker : {false, true})
    for (std::size_t i = 0; i < out.candidates.size(); ++i) {
      const LikelihoodCandidate& c = out.candidates[i];
      if (!c.usable || starts[i].spec.bias_instability != flicker) continue;
      const bool against_markov = flicker && best != nullptr && !starts[winner].spec.bias_instability;
      const double margin = against_markov ? selection.flicker_margin : 0.0;
      if (best == nullptr || c.criterion + margin < best->criterion) {
        best = &c;
        winner = i;
      }
    }
  if (best == nullptr) {
    out.reason = "not applicable: no candidate's likelihood converged";
    return out;
  }
  out.applied = true;
  out.spec = starts[winner].spec;
  out.candidates[winner].note = "selected";

  // The rate ramp: tested under the winner's noise.
  auto ramp = TestRateRamp(y, sample_rate_hz, fitted[winner], m, &block_means);
  if (ramp) {
    out.ramp = *ramp;
    if (std::abs(ramp->z) > selection.ramp_z) out.spec.rate_ramp = true;
  }

  const LikelihoodCandidate* runner = nullptr;
  for (const LikelihoodCandidate& c : out.candidates)
    if (c.usable && &c != best && (runner == nullptr || c.criterion < runner->criterion)) runner = &c;
  out.reason = "'" + out.spec.ToString() + "' by the exact likelihood of " + std::to_string(n / m) +
               " block means of " + std::to_string(m) + " samples: lowest -2 ln L + the price of its terms";
  if (runner != nullptr)
    out.reason += " ('" + best->spec + "'; runner-up '" + runner->spec + "' at +" +
                  FormatNumber(runner->criterion - best->criterion) + ")";
  if (out.ramp)
    out.reason += "; rate-ramp slope z = " + FormatNumber(out.ramp->z) +
                  (out.spec.rate_ramp ? " (kept)" : " (not kept, |z| <= " + FormatNumber(selection.ramp_z) + ")");
  return out;
}

}  // namespace sn
