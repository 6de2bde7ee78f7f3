#include "lib/kalman/consistency.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lib/chi_square.h"
#include "lib/message_text.h"
#include "lib/parallel.h"

namespace sn {
namespace {

// Pairwise-free compensated sum of x_k x_{k+lag}: long double accumulation in
// blocks keeps ~1e-12 relative accuracy for n = 1e8.
double LaggedProduct(std::span<const double> v, std::size_t lag) {
  const std::size_t n = v.size() - lag;
  long double total = 0.0L;
  constexpr std::size_t kBlock = 4096;
  for (std::size_t start = 0; start < n; start += kBlock) {
    const std::size_t end = std::min(n, start + kBlock);
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;  // 4 chains for the FPU pipeline
    std::size_t k = start;
    for (; k + 4 <= end; k += 4) {
      a0 += v[k] * v[k + lag];
      a1 += v[k + 1] * v[k + 1 + lag];
      a2 += v[k + 2] * v[k + 2 + lag];
      a3 += v[k + 3] * v[k + 3 + lag];
    }
    for (; k < end; ++k) a0 += v[k] * v[k + lag];
    total += static_cast<long double>((a0 + a1) + (a2 + a3));
  }
  return static_cast<double>(total);
}

// sum_k v_k v_{k+l} for every lag in `lags` in one pass: blocks of 8192 samples
// stay in L1/L2 while all lags are accumulated (one pass over memory instead of
// one per lag, which is what makes 30 lags over 1e8 samples memory-bound).
std::vector<double> LaggedProducts(std::span<const double> v, const std::vector<std::size_t>& lags, int threads) {
  constexpr std::size_t kBlock = 8192;
  const std::size_t n = v.size();
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  // One double per (block, lag), added in block order at the end: the same
  // result for any number of threads.
  std::vector<double> partial(blocks * lags.size(), 0.0);
  auto walk = [&](std::size_t first_block, std::size_t last_block) {
    for (std::size_t blk = first_block; blk < last_block; ++blk) {
      const std::size_t start = blk * kBlock;
      const std::size_t end = std::min(n, start + kBlock);
      for (std::size_t li = 0; li < lags.size(); ++li) {
        const std::size_t lag = lags[li];
        if (start + lag >= n) continue;
        const std::size_t stop = std::min(end, n - lag);
        // 8 independent lanes: the compiler maps them onto SIMD registers (no
        // reassociation needed), and 8 chains hide the add latency.
        double acc[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
        std::size_t k = start;
        const double* p = v.data();
        for (; k + 8 <= stop; k += 8)
          for (int j = 0; j < 8; ++j) acc[j] += p[k + j] * p[k + j + lag];
        for (; k < stop; ++k) acc[0] += p[k] * p[k + lag];
        const double a0 = acc[0] + acc[4], a1 = acc[1] + acc[5], a2 = acc[2] + acc[6], a3 = acc[3] + acc[7];
        partial[blk * lags.size() + li] = (a0 + a1) + (a2 + a3);
      }
    }
  };
  ParallelRanges(blocks, threads, [&](std::size_t, std::size_t first, std::size_t last) { walk(first, last); });
  std::vector<long double> total(lags.size(), 0.0L);
  for (std::size_t blk = 0; blk < blocks; ++blk)
    for (std::size_t li = 0; li < lags.size(); ++li)
      total[li] += static_cast<long double>(partial[blk * lags.size() + li]);
  return std::vector<double>(total.begin(), total.end());
}

}  // namespace

ChiSquareInterval MeanChiSquareInterval(double dof, double confidence) {
  ChiSquareInterval out;
  out.dof = dof;
  out.confidence = confidence;
  const double tail = 0.5 * (1.0 - confidence);
  out.lower = ChiSquareQuantileOrNaN(tail, dof) / dof;
  out.upper = ChiSquareQuantileOrNaN(1.0 - tail, dof) / dof;
  return out;
}

Expected<NisResult> ComputeNis(std::span<const double> nu, double confidence) {
  if (nu.size() < 2) return InputError("NIS: fewer than 2 innovations");
  if (!(confidence > 0.0 && confidence < 1.0))
    return UsageError("NIS: confidence = " + FormatNumber(confidence) + "; required in (0, 1)");
  NisResult out;
  out.samples = static_cast<long long>(nu.size());
  out.mean = LaggedProduct(nu, 0) / static_cast<double>(nu.size());
  out.interval = MeanChiSquareInterval(static_cast<double>(nu.size()), confidence);
  return out;
}

Status WhitenessOptions::Validate() const {
  if (ljung_box_lags < 1)
    return UsageError("WhitenessOptions::ljung_box_lags = " + std::to_string(ljung_box_lags) + "; required >= 1");
  for (long long l : lags)
    if (l < 1) return UsageError("WhitenessOptions::lags holds " + std::to_string(l) + "; required >= 1");
  if (!(confidence > 0.0 && confidence < 1.0))
    return UsageError("WhitenessOptions::confidence = " + FormatNumber(confidence) + "; required in (0, 1)");
  if (threads < 1) return UsageError("WhitenessOptions::threads = " + std::to_string(threads) + "; required >= 1");
  return {};
}

namespace {

Status CheckWhitenessLength(long long n, const WhitenessOptions& options) {
  long long max_lag = options.ljung_box_lags;
  for (long long l : options.lags) max_lag = std::max(max_lag, l);
  if (n <= 2 * max_lag)
    return InputError("whiteness: " + std::to_string(n) + " innovations; need more than twice the largest lag (" +
                      std::to_string(max_lag) + ")");
  return {};
}

}  // namespace

Expected<WhitenessResult> ComputeWhiteness(std::span<const double> nu, const WhitenessOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  if (auto ok = CheckWhitenessLength(static_cast<long long>(nu.size()), options); !ok)
    return std::unexpected(ok.error());
  // Every lag needed (0, the requested ones, 1..L) in one pass.
  LaggedSums sums;
  sums.samples = static_cast<long long>(nu.size());
  sums.lags = VerdictLags(options);
  std::vector<std::size_t> all(sums.lags.begin(), sums.lags.end());
  sums.products = LaggedProducts(nu, all, options.threads);
  return WhitenessFromSums(sums, options);
}

Expected<WhitenessResult> WhitenessFromSums(const LaggedSums& sums, const WhitenessOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  const long long n = sums.samples;
  if (auto ok = CheckWhitenessLength(n, options); !ok) return std::unexpected(ok.error());
  for (long long l : VerdictLags(options))
    if (std::isnan(sums.At(l))) return UsageError("whiteness: the sums lack lag " + std::to_string(l));
  WhitenessResult out;
  out.samples = n;
  auto product = [&](long long lag) { return sums.At(lag); };
  const double c0 = product(0);
  if (!(c0 > 0.0)) return InputError("whiteness: the innovations are all zero");
  auto expected = [&](long long lag) { return lag == 1 ? options.expected_lag1 : 0.0; };
  out.bound = NormalQuantile(0.5 * (1.0 + options.confidence)) / std::sqrt(static_cast<double>(n));
  for (long long l : options.lags) {
    const double rho = product(l) / c0;
    out.lags.push_back(l);
    out.autocorrelation.push_back(rho);
    if (std::abs(rho - expected(l)) > out.bound) ++out.outside;
  }
  out.ljung_box_lags = options.ljung_box_lags;
  const double nd = static_cast<double>(n);
  double q = 0.0, sq = 0.0;
  for (long long l = 1; l <= options.ljung_box_lags; ++l) {
    const double d = product(l) / c0 - expected(l);
    q += d * d / (nd - static_cast<double>(l));
    sq += d * d;
  }
  out.ljung_box = nd * (nd + 2.0) * q;
  out.ljung_box_p_value = ChiSquareSurvival(out.ljung_box, options.ljung_box_lags);
  out.ljung_box_rms = std::sqrt(sq / options.ljung_box_lags);
  return out;
}

double LaggedSums::At(long long lag) const {
  const auto it = std::lower_bound(lags.begin(), lags.end(), lag);
  if (it == lags.end() || *it != lag) return std::numeric_limits<double>::quiet_NaN();
  return products[static_cast<std::size_t>(it - lags.begin())];
}

std::vector<long long> VerdictLags(const WhitenessOptions& o) {
  std::vector<long long> all = {0};
  for (long long l : o.lags) all.push_back(l);
  for (long long l = 1; l <= o.ljung_box_lags; ++l) all.push_back(l);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}

LaggedSumsStream::LaggedSumsStream(std::vector<long long> lags) : lags_(std::move(lags)), totals_(lags_.size(), 0.0L) {}

void LaggedSumsStream::Add(std::span<const double> nu) {
  if (nu.empty()) return;
  const long long max_lag = lags_.empty() ? 0 : lags_.back();
  work_.resize(tail_ + nu.size());
  std::copy(nu.begin(), nu.end(), work_.begin() + static_cast<std::ptrdiff_t>(tail_));
  const auto end = static_cast<long long>(work_.size());
  const auto first_new = static_cast<long long>(tail_);
  const double* w = work_.data();
  for (std::size_t li = 0; li < lags_.size(); ++li) {
    const long long lag = lags_[li];
    // Pairs whose later member is new: (j - lag, j) for j in [first_new, end).
    double acc[4] = {0.0, 0.0, 0.0, 0.0};
    long long j = std::max(first_new, lag);
    for (; j + 4 <= end; j += 4)
      for (int q = 0; q < 4; ++q) acc[q] += w[j + q - lag] * w[j + q];
    for (; j < end; ++j) acc[0] += w[j - lag] * w[j];
    totals_[li] += static_cast<long double>((acc[0] + acc[1]) + (acc[2] + acc[3]));
  }
  samples_ += static_cast<long long>(nu.size());
  const auto keep = static_cast<std::size_t>(std::min<long long>(max_lag, end));
  std::copy(work_.end() - static_cast<std::ptrdiff_t>(keep), work_.end(), work_.begin());
  work_.resize(keep);
  tail_ = keep;
}

LaggedSums LaggedSumsStream::Finish() const {
  LaggedSums out;
  out.samples = samples_;
  out.lags = lags_;
  out.products.assign(totals_.begin(), totals_.end());
  return out;
}

Expected<NisResult> NisFromSums(const LaggedSums& sums, double confidence) {
  if (sums.samples < 2) return InputError("NIS: fewer than 2 innovations");
  if (!(confidence > 0.0 && confidence < 1.0))
    return UsageError("NIS: confidence = " + FormatNumber(confidence) + "; required in (0, 1)");
  NisResult out;
  out.samples = sums.samples;
  out.mean = sums.At(0) / static_cast<double>(sums.samples);
  out.interval = MeanChiSquareInterval(static_cast<double>(sums.samples), confidence);
  return out;
}

Status TruthAccumulator::Add(std::span<const double> b_hat, std::span<const double> p, std::span<const double> truth) {
  if (b_hat.size() != p.size() || b_hat.size() != truth.size())
    return InputError("truth comparison: bias estimate, variance and truth differ in length (" +
                      std::to_string(b_hat.size()) + ", " + std::to_string(p.size()) + ", " +
                      std::to_string(truth.size()) + ")");
  long double se = 0.0L, sv = 0.0L, sn = 0.0L;
  for (std::size_t k = 0; k < b_hat.size(); ++k) {
    if (!(p[k] > 0.0))
      return InputError("truth comparison: bias variance " + std::to_string(p[k]) + " at sample " +
                        std::to_string(samples + static_cast<long long>(k)) + "; required > 0");
    const double e = truth[k] - b_hat[k];
    se += e * e;
    sv += p[k];
    sn += e * e / p[k];
  }
  sum_squared_error += static_cast<double>(se);
  sum_variance += static_cast<double>(sv);
  sum_nees += static_cast<double>(sn);
  samples += static_cast<long long>(b_hat.size());
  return {};
}

Expected<TruthComparison> TruthAccumulator::Finish(double tau0_s, double tau_f_s, double confidence) const {
  if (samples < 2) return InputError("truth comparison: fewer than 2 samples");
  if (!(tau0_s > 0.0) || !(tau_f_s > 0.0))
    // tau0 is the recording's, the time constant the model's: input, not usage.
    return InputError("truth comparison: tau0 = " + FormatNumber(tau0_s) +
                      " s, filter time constant = " + FormatNumber(tau_f_s) + " s; both required > 0");
  TruthComparison out;
  const double n = static_cast<double>(samples);
  out.samples = samples;
  out.bias_rmse = std::sqrt(sum_squared_error / n);
  out.predicted_rms = std::sqrt(sum_variance / n);
  out.nees_mean = sum_nees / n;
  // docs/theory.md, The verdict; never more than n, never fewer than 1.
  out.effective_samples = std::clamp(n * tau0_s / (2.0 * tau_f_s), 1.0, n);
  out.interval = MeanChiSquareInterval(out.effective_samples, confidence);
  return out;
}

Expected<TruthComparison> CompareWithTruth(std::span<const double> b_hat, std::span<const double> p,
                                           std::span<const double> truth, double tau0_s, double tau_f_s,
                                           double confidence) {
  TruthAccumulator acc;
  if (auto ok = acc.Add(b_hat, p, truth); !ok) return std::unexpected(ok.error());
  return acc.Finish(tau0_s, tau_f_s, confidence);
}

}  // namespace sn
