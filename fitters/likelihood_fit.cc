#include "fitters/likelihood_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

#include "analyzers/allan_kernels.h"
#include "fitters/parameter_layout.h"
#include "fitters/solver_interrupt.h"
#include "lib/flicker_fit.h"
#include "lib/message_text.h"

namespace sn {
namespace {

// Three GM terms, the random walk and up to six GM terms of the flicker
// approximation.
constexpr int kMaxStates = 10;
constexpr int kMaxParams = 8;
// Block length rule (see the header): the correlated part of the spectrum is at
// most this fraction of the white level at the block means' Nyquist frequency.
constexpr double kBlockWhiteFraction = 0.01;
constexpr long long kMinBlocks = 200;
// Curvature of -ln L in a log-parameter below which it is taken as flat.
constexpr double kFlatCurvature = 1e-3;
using Jet = ceres::Jet<double, kMaxParams>;

double Change(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), 1e-300); }
double Change(const Jet& a, const Jet& b) {
  double c = Change(a.a, b.a);
  const double scale = std::max(std::abs(a.a), 1e-300);
  for (int i = 0; i < kMaxParams; ++i) c = std::max(c, std::abs(a.v[i] - b.v[i]) / scale);
  return c;
}

// State-space form of the means of blocks of m samples (m = 1: the samples).
// Each correlated component (a GM, or the random walk with phi = 1) has one
// state, its value at the start of a block, s' = rho s + w, and contributes
// c s + eta to the block mean, eta correlated with w. For the per-sample
// recursion g_{k+1} = phi g_k + e_k, Var e = q (derivation: write the block's
// samples as phi^i s + sum_l phi^(i-l) e_l and sum):
//   rho = phi^m,  c = r_m / m,  Var w = q (1 - phi^2m)/(1 - phi^2) (GM: sigma^2 (1 - rho^2); RW: q m),
//   Var eta = q/m^2 sum_{j<m} r_j^2,  Cov(w, eta) = q/m sum_{j<m} phi^j r_j,
// with r_j = (1 - phi^j)/(1 - phi) = 1 + phi + ... + phi^(j-1) summed by the
// recurrence r_j = phi r_{j-1} + 1: positive terms only, no cancellation even for
// T / (m tau0) ~ 1e6. The block mean's white part has variance N^2 / (m tau0).
template <typename T>
struct BlockModel {
  int states = 0;
  T rho[kMaxStates], c[kMaxStates], qw[kMaxStates], cross[kMaxStates], p0[kMaxStates];
  T r;  // measurement-noise variance: white + every component's eta
};

template <typename T>
void AddComponent(BlockModel<T>& b, const T& phi, const T& q, const T& qw, const T& p0, long long m) {
  const int i = b.states++;
  T rj(0.0), sum_r2(0.0), sum_pr(0.0), phij(1.0);
  for (long long j = 1; j < m; ++j) {
    rj = phi * rj + 1.0;  // r_j
    phij = phij * phi;    // phi^j
    sum_r2 += rj * rj;
    sum_pr += phij * rj;
  }
  const T r_m = phi * rj + 1.0;
  const double md = static_cast<double>(m);
  b.rho[i] = phij * phi;
  b.c[i] = r_m / md;
  b.qw[i] = qw;
  b.cross[i] = q * sum_pr / md;
  b.r += q * sum_r2 / (md * md);
  b.p0[i] = p0;
}

// Bias instability as its GM-sum approximation (lib/flicker_fit.h) at
// B = 1: for held correlation times the variances scale with B^2, so B stays
// one free parameter.
struct FlickerBasis {
  std::vector<double> variance;  ///< sigma_i^2 at B = 1
  std::vector<double> correlation_time_s;
};

template <typename T>
void AddGaussMarkov(BlockModel<T>& b, const T& sigma2, const T& a, long long m) {
  using std::exp;
  using std::expm1;
  const T q = -sigma2 * expm1(-2.0 * a);
  const T qw = -sigma2 * expm1(-2.0 * static_cast<double>(m) * a);
  AddComponent(b, exp(-a), q, qw, sigma2, m);  // stationary start
}

template <typename T>
BlockModel<T> MakeBlockModel(const ParameterLayout& layout, const T* p, double tau0, long long m,
                             const FlickerBasis* flicker) {
  using std::exp;
  BlockModel<T> b;
  const T n_white = exp(p[layout.white]);
  b.r = n_white * n_white / (tau0 * static_cast<double>(m));
  for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i)
    AddGaussMarkov(b, exp(2.0 * p[layout.gm_sigma[i]]), tau0 / exp(p[layout.gm_time[i]]), m);
  if (layout.bias_instability >= 0 && flicker != nullptr) {
    const T b2 = exp(2.0 * p[layout.bias_instability]);
    for (std::size_t i = 0; i < flicker->variance.size(); ++i)
      AddGaussMarkov(b, b2 * flicker->variance[i], T(tau0 / flicker->correlation_time_s[i]), m);
  }
  if (layout.random_walk >= 0) {
    const T k = exp(p[layout.random_walk]);
    const T q = k * k * tau0;
    AddComponent(b, T(1.0), q, q * static_cast<double>(m), T(0.0), m);  // started at 0
  }
  return b;
}

// The prediction-error decomposition of the block means y under the model b,
// run on y and on the regressors (the constant offset and, with `slope`, the
// block index): sum ln S_k and the S-weighted cross products W[a][c] =
// sum nu_a,k nu_c,k / S_k of the innovations of the sequences {y, 1, k}. One-step
// predictor with correlated process and measurement noise (Anderson & Moore
// 1979, 5.5): gain K = (F P H' + S) / (H P H' + R); the regressors' innovations
// use the same gain because the filter is linear in its input.
template <typename T>
struct InnovationSums {
  T log_s;
  T w[3][3];
};

template <typename T>
InnovationSums<T> FilterSums(std::span<const double> y, const BlockModel<T>& b, bool slope) {
  using std::log;
  const int s = b.states;
  const int seqs = slope ? 3 : 2;
  T P[kMaxStates][kMaxStates];
  for (int i = 0; i < kMaxStates; ++i)
    for (int j = 0; j < kMaxStates; ++j) P[i][j] = T(0.0);
  for (int i = 0; i < s; ++i) P[i][i] = b.p0[i];

  T x[3][kMaxStates], gain[kMaxStates], gain_prev[kMaxStates];
  for (int i = 0; i < kMaxStates; ++i) {
    gain[i] = gain_prev[i] = T(0.0);
    for (int a = 0; a < 3; ++a) x[a][i] = T(0.0);
  }
  InnovationSums<T> out;
  out.log_s = T(0.0);
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) out.w[a][c] = T(0.0);
  T S = b.r, log_s = log(b.r);
  bool steady = false;
  int stable_steps = 0;
  const std::size_t n = y.size();
  std::size_t k = 0;
  auto input = [&](int a, std::size_t step) {
    return a == 0 ? T(y[step]) : a == 1 ? T(1.0) : T(static_cast<double>(step));
  };
  T acc[3][3];
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) acc[a][c] = T(0.0);
  for (; k < n; ++k) {
    if (!steady) {
      // P holds P-_k. h = P H', innovation variance, predictor gain.
      T h[kMaxStates];
      S = b.r;
      for (int i = 0; i < s; ++i) {
        h[i] = T(0.0);
        for (int j = 0; j < s; ++j) h[i] += P[i][j] * b.c[j];
        S += b.c[i] * h[i];
      }
      for (int i = 0; i < s; ++i) gain[i] = (b.rho[i] * h[i] + b.cross[i]) / S;
      log_s = log(S);
    }
    T nu[3];
    for (int a = 0; a < seqs; ++a) {
      nu[a] = input(a, k);
      for (int i = 0; i < s; ++i) nu[a] -= b.c[i] * x[a][i];
    }
    out.log_s += log_s;
    if (steady) {
      // Steady state: fixed gain and S, the sums divided by S once at the end.
      for (int a = 0; a < seqs; ++a)
        for (int c = a; c < seqs; ++c) acc[a][c] += nu[a] * nu[c];
    } else {
      for (int a = 0; a < seqs; ++a)
        for (int c = a; c < seqs; ++c) out.w[a][c] += nu[a] * nu[c] / S;
    }
    for (int a = 0; a < seqs; ++a)
      for (int i = 0; i < s; ++i) x[a][i] = b.rho[i] * x[a][i] + gain[i] * nu[a];
    if (!steady) {
      // P-_{k+1} = F P- F' + Q - K S K'.
      for (int i = 0; i < s; ++i)
        for (int j = 0; j < s; ++j)
          P[i][j] = b.rho[i] * b.rho[j] * P[i][j] + (i == j ? b.qw[i] : T(0.0)) - gain[i] * gain[j] * S;
      double change = 0.0;
      for (int i = 0; i < s; ++i) change = std::max(change, Change(gain[i], gain_prev[i]));
      for (int i = 0; i < s; ++i) gain_prev[i] = gain[i];
      stable_steps = change < 1e-12 ? stable_steps + 1 : 0;
      steady = stable_steps >= 3;
    }
  }
  const T inv_s = 1.0 / S;
  for (int a = 0; a < seqs; ++a)
    for (int c = a; c < seqs; ++c) {
      out.w[a][c] += acc[a][c] * inv_s;
      out.w[c][a] = out.w[a][c];
    }
  return out;
}

// -2 ln L (restricted, constant offset profiled out) of the block means y; see
// the header.
template <typename T>
T Neg2LogLikelihood(std::span<const double> y, double tau0, long long m, const ParameterLayout& layout, const T* p,
                    const FlickerBasis* flicker) {
  using std::log;
  const InnovationSums<T> w = FilterSums(y, MakeBlockModel(layout, p, tau0, m, flicker), false);
  return w.log_s + w.w[0][0] - w.w[0][1] * w.w[0][1] / w.w[1][1] + log(w.w[1][1]);
}

// -ln L over the free log-parameters; with blocks (m > 1) the white density is
// held at its start value (the block means carry little of its information).
class LikelihoodFunction final : public ceres::FirstOrderFunction {
 public:
  LikelihoodFunction(std::vector<double> y, double tau0, long long m, ParameterLayout layout, std::vector<double> start,
                     std::vector<int> free, FlickerBasis flicker)
      : y_(std::move(y)),
        tau0_(tau0),
        m_(m),
        layout_(std::move(layout)),
        start_(std::move(start)),
        free_(std::move(free)),
        flicker_(std::move(flicker)) {
    record_s_ = tau0_ * static_cast<double>(m_) * static_cast<double>(y_.size());
  }
  bool Evaluate(const double* q, double* cost, double* gradient) const override {
    std::vector<double> p = start_;
    for (std::size_t i = 0; i < free_.size(); ++i) p[free_[i]] = q[i];
    // Keep the line search inside the physical range.
    for (int idx : layout_.gm_time)
      if (!(p[idx] > std::log(0.1 * tau0_)) || !(p[idx] < std::log(1e3 * record_s_))) return false;
    for (double v : p)
      if (!std::isfinite(v) || std::abs(v) > 700.0) return false;
    if (gradient == nullptr) {
      *cost = 0.5 * Neg2LogLikelihood<double>(y_, tau0_, m_, layout_, p.data(), &flicker_);
      return std::isfinite(*cost);
    }
    Jet pj[kMaxParams];
    for (int i = 0; i < layout_.size; ++i) pj[i] = Jet(p[i]);
    for (std::size_t i = 0; i < free_.size(); ++i) pj[free_[i]] = Jet(p[free_[i]], static_cast<int>(i));
    const Jet v = Neg2LogLikelihood<Jet>(y_, tau0_, m_, layout_, pj, &flicker_);
    *cost = 0.5 * v.a;
    bool ok = std::isfinite(*cost);
    for (std::size_t i = 0; i < free_.size(); ++i) {
      gradient[i] = 0.5 * v.v[i];
      ok = ok && std::isfinite(gradient[i]);
    }
    return ok;
  }
  int NumParameters() const override { return static_cast<int>(free_.size()); }
  [[nodiscard]] std::vector<double> Full(const double* q) const {
    std::vector<double> p = start_;
    for (std::size_t i = 0; i < free_.size(); ++i) p[free_[i]] = q[i];
    return p;
  }

 private:
  std::vector<double> y_;
  double tau0_;
  long long m_;
  ParameterLayout layout_;
  std::vector<double> start_;
  std::vector<int> free_;
  FlickerBasis flicker_;
  double record_s_;
};

// The flicker approximation over the taus the block means resolve, m tau0 to
// half the record; empty when the spec has no bias instability.
Expected<FlickerBasis> MakeFlickerBasis(const ModelSpec& spec, double tau0, long long m, std::size_t blocks) {
  FlickerBasis basis;
  if (!spec.bias_instability) return basis;
  const double tau_min = static_cast<double>(m) * tau0;
  const double tau_max = 0.5 * tau_min * static_cast<double>(blocks);
  // The filter's approximation (2-6 terms, 5 % in AV): with a few thousand
  // block means a coarser one (4 terms, 10 %) leaves a misfit that a spurious
  // extra term takes up.
  auto fit = FitFlickerWithGaussMarkov(1.0, tau0, tau_min, tau_max);
  if (!fit) return std::unexpected(fit.error().WithContext("likelihood: bias instability"));
  for (std::size_t i = 0; i < fit->sigma.size(); ++i) {
    if (!(fit->sigma[i] > 0.0)) continue;  // a term the plateau fit left at 0
    basis.variance.push_back(fit->sigma[i] * fit->sigma[i]);
    basis.correlation_time_s.push_back(fit->correlation_time_s[i]);
  }
  return basis;
}

// sum of (p[i] - c) over i < m in four interleaved partial sums: one running
// sum would wait on every addition's latency (these passes run over every
// sample, once per likelihood member).
double SumMinus(const double* p, long long m, double c) {
  double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
  long long i = 0;
  for (; i + 4 <= m; i += 4) {
    a0 += p[i] - c;
    a1 += p[i + 1] - c;
    a2 += p[i + 2] - c;
    a3 += p[i + 3] - c;
  }
  for (; i < m; ++i) a0 += p[i] - c;
  return (a0 + a1) + (a2 + a3);
}

// Means of consecutive blocks of m mean-removed samples (a trailing partial block
// is dropped). m = 1: the mean-removed samples.
std::vector<double> MeanRemovedBlockMeans(std::span<const double> y, long long m) {
  const double mean = AccurateMean(y);
  const std::size_t blocks = y.size() / static_cast<std::size_t>(m);
  std::vector<double> out(blocks);
  for (std::size_t b = 0; b < blocks; ++b) {
    if (b % 4096 == 0) ThrowIfInterrupted();
    out[b] = SumMinus(y.data() + b * static_cast<std::size_t>(m), m, mean) / static_cast<double>(m);
  }
  return out;
}

// Sum over full blocks of m samples of the squared deviations from each block's
// own mean: the white information the block means leave out.
struct WithinBlocks {
  long double sum_squares = 0.0L;
  long long blocks = 0;
};
WithinBlocks WithinBlockSumOfSquares(std::span<const double> y, long long m) {
  WithinBlocks w;
  w.blocks = static_cast<long long>(y.size()) / m;
  for (long long b = 0; b < w.blocks; ++b) {
    if (b % 4096 == 0) ThrowIfInterrupted();
    const double* p = y.data() + b * m;
    const double mean = SumMinus(p, m, 0.0) / static_cast<double>(m);
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    long long i = 0;
    for (; i + 4 <= m; i += 4) {
      const double d0 = p[i] - mean, d1 = p[i + 1] - mean, d2 = p[i + 2] - mean, d3 = p[i + 3] - mean;
      s0 += d0 * d0;
      s1 += d1 * d1;
      s2 += d2 * d2;
      s3 += d3 * d3;
    }
    for (; i < m; ++i) s0 += (p[i] - mean) * (p[i] - mean);
    w.sum_squares += (s0 + s1) + (s2 + s3);
  }
  return w;
}

// The block means of y at m: the caller's when they are of this record and
// block size, else taken now into `local`.
const BlockMeans& BlockMeansFor(std::span<const double> y, long long m, const BlockMeans* given, BlockMeans& local) {
  if (given != nullptr && given->block_size == m && given->samples == static_cast<long long>(y.size())) return *given;
  local = BlockMeans::Of(y, m);
  return local;
}

// E sum_i (g_i - g_mean)^2 over one block of m samples of a stationary GM of
// variance s2 and lag-1 correlation phi: m s2 - m Var(g_mean), with
// m^2 Var(g_mean) = s2 (m + 2 sum_{k=1}^{m-1} (m - k) phi^k).
double GaussMarkovWithinBlock(double s2, double phi, long long m) {
  double acc = 0.0, phik = 1.0;
  for (long long k = 1; k < m; ++k) {
    phik *= phi;
    acc += static_cast<double>(m - k) * phik;
  }
  const double md = static_cast<double>(m);
  return s2 * (md - (md + 2.0 * acc) / md);
}

// The white density from the within-block deviations: E SS_w = B ((m - 1) N^2 / tau0
// + C), C the correlated terms' own within-block spread at `model` (a GM by
// GaussMarkovWithinBlock; a random walk of step variance q = K^2 tau0 has
// E sum (x_i - x_mean)^2 = q (m^2 - 1) / 6). SS_w is chi-square with B (m - 1)
// degrees of freedom for white noise, so N's relative standard error is
// 1 / sqrt(2 B (m - 1)): the bound 1 / sqrt(2 n) times sqrt(m / (m - 1)).
// The block means hold N fixed (their white part is confounded with the slow
// terms at a block's resolution); this puts the information of the samples
// within the blocks back into N.
struct WhiteEstimate {
  double density = 0.0;
  double stderr_ = 0.0;
};
std::optional<WhiteEstimate> WhiteFromWithinBlocks(const WithinBlocks& w, long long m, double tau0,
                                                   const NoiseModel& model, const FlickerBasis& flicker) {
  if (w.blocks < 1 || m < 2) return std::nullopt;
  double c = 0.0;
  for (const auto& gm : model.gauss_markov)
    c += GaussMarkovWithinBlock(gm.sigma.value * gm.sigma.value, std::exp(-tau0 / gm.correlation_time_s.value), m);
  if (model.bias_instability) {
    const double b2 = model.bias_instability->value * model.bias_instability->value;
    for (std::size_t i = 0; i < flicker.variance.size(); ++i)
      c += GaussMarkovWithinBlock(b2 * flicker.variance[i], std::exp(-tau0 / flicker.correlation_time_s[i]), m);
  }
  if (model.random_walk) {
    const double q = model.random_walk->value * model.random_walk->value * tau0;
    const double md = static_cast<double>(m);
    c += q * (md * md - 1.0) / 6.0;
  }
  const double per_block = static_cast<double>(w.sum_squares / static_cast<long double>(w.blocks));
  const double n2 = tau0 * (per_block - c) / static_cast<double>(m - 1);
  if (!(n2 > 0.0) || !std::isfinite(n2)) return std::nullopt;
  WhiteEstimate e;
  e.density = std::sqrt(n2);
  e.stderr_ = e.density / std::sqrt(2.0 * static_cast<double>(w.blocks) * static_cast<double>(m - 1));
  return e;
}

}  // namespace

Status LikelihoodFitOptions::Validate() const {
  if (max_iterations < 1)
    return UsageError("LikelihoodFitOptions::max_iterations = " + std::to_string(max_iterations) + "; required >= 1");
  if (block_size < 0)
    return UsageError("LikelihoodFitOptions::block_size = " + std::to_string(block_size) + "; required >= 0");
  return {};
}

bool SupportsLikelihoodRefinement(const ModelSpec& spec) {
  return spec.white && (spec.gauss_markov_count >= 1 || spec.random_walk) && !spec.quantization &&
         !spec.bias_instability && !spec.rate_ramp && spec.sinusoid_count == 0 &&
         spec.gauss_markov_count + (spec.random_walk ? 1 : 0) <= 4 && spec.ParameterCount() <= kMaxParams;
}

bool SupportsLikelihood(const ModelSpec& spec) {
  return spec.white && !spec.quantization && !spec.rate_ramp && spec.sinusoid_count == 0 &&
         spec.gauss_markov_count <= 3 && spec.ParameterCount() <= kMaxParams;
}

namespace {
// Usage error naming `what` when the spec is outside the likelihood's family.
Status CheckFamily(const ModelSpec& spec, const char* what) {
  if (SupportsLikelihood(spec)) return {};
  return UsageError(std::string(what) + ": model '" + spec.ToString() +
                    "' is not white [+ bias_instability] [+ gm ...] [+ random_walk]");
}
}  // namespace

bool ShouldRefineByLikelihood(const NoiseModel& model) { return SupportsLikelihoodRefinement(ModelSpec::Of(model)); }

long long LikelihoodBlockSize(const NoiseModel& model, double sample_rate_hz, long long samples) {
  if (!model.white || !(model.white->value > 0.0) || !(sample_rate_hz > 0.0)) return 1;
  const double tau0 = 1.0 / sample_rate_hz;
  const double n2 = model.white->value * model.white->value;
  // K_tot^2: the f^-2 level of every correlated term, 2 sigma^2 / T per GM plus K^2.
  double k2 = 0.0, t_min = std::numeric_limits<double>::infinity();
  for (const auto& gm : model.gauss_markov) {
    k2 += 2.0 * gm.sigma.value * gm.sigma.value / gm.correlation_time_s.value;
    t_min = std::min(t_min, gm.correlation_time_s.value);
  }
  if (model.random_walk) k2 += model.random_walk->value * model.random_walk->value;
  const double b2 = model.bias_instability ? model.bias_instability->value * model.bias_instability->value : 0.0;
  if (!(k2 > 0.0) && !(b2 > 0.0)) return 1;
  // Two-sided PSDs: correlated K^2/(4 pi^2 f^2) against white N^2; at the block
  // means' Nyquist frequency 1/(2D) their ratio is K^2 D^2 / (pi^2 N^2) <= eps.
  // A flicker floor (one-sided B^2 / (pi f) against 2 N^2): B^2 D / (pi N^2) <= eps.
  double d = std::numeric_limits<double>::infinity();
  if (k2 > 0.0) d = std::numbers::pi * model.white->value * std::sqrt(kBlockWhiteFraction / k2);
  if (b2 > 0.0) d = std::min(d, kBlockWhiteFraction * std::numbers::pi * n2 / b2);
  d = std::min(d, 0.1 * t_min);  // the shortest GM's corner stays far inside the band
  const double m_max = static_cast<double>(samples / kMinBlocks);
  const double m = std::min(std::floor(d / tau0), m_max);
  return m >= 4.0 ? static_cast<long long>(m) : 1;
}

BlockMeans BlockMeans::Of(std::span<const double> y, long long block_size) {
  BlockMeans out;
  out.block_size = std::max(1LL, block_size);
  out.samples = static_cast<long long>(y.size());
  out.means = MeanRemovedBlockMeans(y, out.block_size);
  if (out.block_size > 1) {
    const WithinBlocks within = WithinBlockSumOfSquares(y, out.block_size);
    out.within_sum_squares = within.sum_squares;
    out.within_blocks = within.blocks;
  }
  return out;
}

Expected<double> GaussMarkovNeg2LogLikelihood(std::span<const double> y, double sample_rate_hz, const NoiseModel& model,
                                              long long block_size, const BlockMeans* block_means) {
  const ModelSpec spec = ModelSpec::Of(model);
  if (Status s = CheckFamily(spec, "likelihood"); !s) return std::unexpected(s.error());
  if (block_size < 1 || static_cast<std::size_t>(block_size) > y.size())
    return UsageError("likelihood: block size " + std::to_string(block_size) + " not in [1, samples]");
  const ParameterLayout layout = ParameterLayout::For(spec);
  const std::vector<double> p = layout.FromModel(model);
  BlockMeans local;
  const std::vector<double>& blocks = BlockMeansFor(y, block_size, block_means, local).means;
  auto flicker = MakeFlickerBasis(spec, 1.0 / sample_rate_hz, block_size, blocks.size());
  if (!flicker) return std::unexpected(flicker.error());
  return Neg2LogLikelihood<double>(blocks, 1.0 / sample_rate_hz, block_size, layout, p.data(), &*flicker);
}

Expected<LikelihoodFit> RefineByLikelihood(std::span<const double> y, double sample_rate_hz, const NoiseModel& start,
                                           const LikelihoodFitOptions& options) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  const ModelSpec spec = ModelSpec::Of(start);
  if (Status s = CheckFamily(spec, "likelihood refinement"); !s) return std::unexpected(s.error());
  // The samples and the rate are the recording's, the start model the Allan
  // fit's: their problems are input and numerical errors, not usage ones.
  if (y.size() < 16) return InputError("likelihood refinement: " + std::to_string(y.size()) + " samples; need >= 16");
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz))
    return InputError("likelihood refinement: sample rate " + FormatNumber(sample_rate_hz) +
                      " Hz; required finite and > 0");
  const ParameterLayout layout = ParameterLayout::For(spec);
  const double tau0 = 1.0 / sample_rate_hz;
  std::vector<double> p_start = layout.FromModel(start);
  for (double v : p_start)
    if (!std::isfinite(v)) return NumericalError("likelihood refinement: the start model has a non-positive parameter");
  const long long n = static_cast<long long>(y.size());
  const long long m = options.block_size > 0 ? std::min<long long>(options.block_size, n / 16)
                                             : LikelihoodBlockSize(start, sample_rate_hz, n);
  std::vector<int> free;
  for (int i = 0; i < layout.size; ++i)
    if (m == 1 || i != layout.white) free.push_back(i);
  std::vector<double> q;
  for (int i : free) q.push_back(p_start[i]);

  BlockMeans local;
  const BlockMeans& data = BlockMeansFor(y, std::max(1LL, m), options.block_means, local);
  std::vector<double> blocks = data.means;
  auto flicker = MakeFlickerBasis(spec, tau0, std::max(1LL, m), blocks.size());
  if (!flicker) return std::unexpected(flicker.error());
  // Over block means the white density is held: at the within-block estimate
  // under the start's correlated terms, then again under the refined ones.
  const WithinBlocks within = m > 1 ? WithinBlocks{data.within_sum_squares, data.within_blocks} : WithinBlocks{};
  std::optional<WhiteEstimate> white;
  if (m > 1) {
    white = WhiteFromWithinBlocks(within, m, tau0, start, *flicker);
    if (white) p_start[layout.white] = std::log(white->density);
  }
  if (free.empty()) {
    // White alone over block means: nothing to fit, the likelihood at the start.
    LikelihoodFit fit;
    fit.model = start;
    if (white) {
      fit.model.white->value = white->density;
      fit.model.white->stderr_ = white->stderr_;
    }
    fit.block_size = std::max(1LL, m);
    fit.neg2_log_likelihood =
        Neg2LogLikelihood<double>(blocks, tau0, fit.block_size, layout, p_start.data(), &*flicker);
    fit.usable = std::isfinite(fit.neg2_log_likelihood);
    fit.termination = "CONVERGENCE";
    fit.message = "no free parameter (the white density is held over block means)";
    return fit;
  }
  auto* function =
      new LikelihoodFunction(std::move(blocks), tau0, std::max(1LL, m), layout, p_start, free, std::move(*flicker));
  ceres::GradientProblem problem(function);
  ceres::GradientProblemSolver::Options so;
  so.line_search_direction_type = ceres::LBFGS;
  so.max_num_iterations = options.max_iterations;
  so.logging_type = ceres::SILENT;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-9;
  so.parameter_tolerance = 1e-10;
  SolverInterrupt stop;
  so.callbacks.push_back(&stop);
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(so, problem, q.data(), &summary);
  ThrowIfInterrupted();

  LikelihoodFit fit;
  fit.termination = ceres::TerminationTypeToString(summary.termination_type);
  fit.message = summary.message;
  fit.iterations = static_cast<int>(summary.iterations.size());
  fit.block_size = std::max(1LL, m);
  for (double v : q)
    if (!std::isfinite(v)) return NumericalError("likelihood refinement produced a non-finite parameter");
  fit.neg2_log_likelihood = 2.0 * summary.final_cost;
  const std::vector<double> p = function->Full(q.data());
  fit.model = layout.ToModel(p.data());
  fit.usable = summary.termination_type == ceres::CONVERGENCE;

  // Hessian of -ln L over the free parameters by central differences of the gradient.
  const int P = static_cast<int>(free.size());
  Eigen::MatrixXd H(P, P);
  bool ok = true;
  const double h = 1e-4;
  std::vector<double> gp(P), gm(P), qq(q);
  double c = 0.0;
  for (int i = 0; i < P && ok; ++i) {
    qq = q;
    qq[i] += h;
    ok = ok && problem.Evaluate(qq.data(), &c, gp.data());
    qq[i] -= 2.0 * h;
    ok = ok && problem.Evaluate(qq.data(), &c, gm.data());
    for (int j = 0; j < P; ++j) H(i, j) = (gp[j] - gm[j]) / (2.0 * h);
  }
  if (ok) {
    const Eigen::MatrixXd Hs = 0.5 * (H + H.transpose());
    // A term the record does not determine and the maximum drove to ~0 (an
    // undetermined random walk, say) leaves the likelihood flat in its log:
    // curvature below 1e-3 is a relative standard error above ~3000 %. Such
    // parameters get no standard error and the others' come from the rest of
    // the Hessian, so one flat term does not discard the refinement.
    std::vector<int> kept, flat;
    for (int k = 0; k < P; ++k) (Hs(k, k) < kFlatCurvature ? flat : kept).push_back(k);
    Eigen::MatrixXd sub(kept.size(), kept.size());
    for (std::size_t a = 0; a < kept.size(); ++a)
      for (std::size_t b = 0; b < kept.size(); ++b) sub(a, b) = Hs(kept[a], kept[b]);
    Eigen::LLT<Eigen::MatrixXd> llt(sub);
    if (!kept.empty() && llt.info() == Eigen::Success) {
      const Eigen::MatrixXd cov = llt.solve(Eigen::MatrixXd::Identity(sub.rows(), sub.cols()));
      auto se = [&](int layout_index) {
        const auto it = std::find(free.begin(), free.end(), layout_index);
        if (it == free.end()) return std::numeric_limits<double>::quiet_NaN();
        const auto at = std::find(kept.begin(), kept.end(), static_cast<int>(it - free.begin()));
        if (at == kept.end()) return std::numeric_limits<double>::quiet_NaN();
        const auto k = at - kept.begin();
        return std::exp(p[layout_index]) * std::sqrt(std::max(0.0, cov(k, k)));
      };
      for (int k : flat) fit.message += "; " + layout.Name(free[k]) + " not determined (the likelihood is flat in it)";
      fit.model.white->stderr_ = m == 1 ? se(layout.white) : start.white->stderr_;
      if (m > 1) {
        if (auto refined = WhiteFromWithinBlocks(within, m, tau0, fit.model, *flicker)) {
          fit.model.white->value = refined->density;
          fit.model.white->stderr_ = refined->stderr_;
        }
      }
      for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i) {
        fit.model.gauss_markov[i].sigma.stderr_ = se(layout.gm_sigma[i]);
        fit.model.gauss_markov[i].correlation_time_s.stderr_ = se(layout.gm_time[i]);
      }
      if (layout.random_walk >= 0) fit.model.random_walk->stderr_ = se(layout.random_walk);
      if (layout.bias_instability >= 0) fit.model.bias_instability->stderr_ = se(layout.bias_instability);
    } else {
      fit.usable = false;
      fit.message += "; Hessian not positive definite (parameters not identifiable from this record)";
    }
  } else {
    fit.usable = false;
    fit.message += "; Hessian could not be evaluated";
  }
  fit.model.bias = start.bias;
  return fit;
}

}  // namespace sn

namespace sn {

Expected<RampTest> TestRateRamp(std::span<const double> y, double sample_rate_hz, const NoiseModel& model,
                                long long block_size, const BlockMeans* block_means) {
  const ModelSpec spec = ModelSpec::Of(model);
  if (Status s = CheckFamily(spec, "rate-ramp test"); !s) return std::unexpected(s.error());
  if (block_size < 1 || static_cast<std::size_t>(block_size) * 16 > y.size())
    return UsageError("rate-ramp test: block size " + std::to_string(block_size) + " leaves fewer than 16 blocks");
  const double tau0 = 1.0 / sample_rate_hz;
  const ParameterLayout layout = ParameterLayout::For(spec);
  const std::vector<double> p = layout.FromModel(model);
  for (double v : p)
    if (!std::isfinite(v)) return NumericalError("rate-ramp test: the model has a non-positive parameter");
  BlockMeans local;
  const std::vector<double>& blocks = BlockMeansFor(y, block_size, block_means, local).means;
  auto flicker = MakeFlickerBasis(spec, tau0, block_size, blocks.size());
  if (!flicker) return std::unexpected(flicker.error());
  const InnovationSums<double> w =
      FilterSums(blocks, MakeBlockModel(layout, p.data(), tau0, block_size, &*flicker), true);
  // GLS of the slope with the offset profiled out: the partial products of the
  // slope regressor and of the data given the constant.
  const double yt = w.w[0][2] - w.w[0][1] * w.w[1][2] / w.w[1][1];
  const double tt = w.w[2][2] - w.w[1][2] * w.w[1][2] / w.w[1][1];
  if (!(tt > 0.0) || !std::isfinite(yt)) return NumericalError("rate-ramp test: the slope is not estimable");
  const double block_s = static_cast<double>(block_size) * tau0;
  RampTest test;
  test.block_size = block_size;
  test.slope = yt / tt / block_s;
  test.stderr_ = 1.0 / std::sqrt(tt) / block_s;
  test.z = yt / std::sqrt(tt);
  return test;
}

}  // namespace sn
