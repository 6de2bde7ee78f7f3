#include "lib/flicker_fit.h"

#include <cmath>
#include <limits>
#include <mutex>
#include <string>
#include <utility>

#include <Eigen/Dense>

#include "lib/message_text.h"
#include "lib/noise_theory.h"

namespace sn {
namespace {

struct Candidate {
  std::vector<double> variance;
  std::vector<double> correlation_time_s;
  double worst = std::numeric_limits<double>::infinity();
  double worst_tau_s = 0.0;
};

// Non-negative least squares min ||A s - 1|| for <= 4 columns by enumerating
// the active sets (2^n - 1 <= 15 small solves): exact, and simpler than
// Lawson-Hanson at this size.
Eigen::VectorXd NonNegativeLeastSquares(const Eigen::MatrixXd& a) {
  const int n = static_cast<int>(a.cols());
  const Eigen::VectorXd ones = Eigen::VectorXd::Ones(a.rows());
  Eigen::VectorXd best = Eigen::VectorXd::Zero(n);
  double best_cost = ones.squaredNorm();
  for (int mask = 1; mask < (1 << n); ++mask) {
    std::vector<int> cols;
    for (int i = 0; i < n; ++i)
      if (mask & (1 << i)) cols.push_back(i);
    Eigen::MatrixXd sub(a.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t c = 0; c < cols.size(); ++c) sub.col(static_cast<Eigen::Index>(c)) = a.col(cols[c]);
    const Eigen::VectorXd s = sub.colPivHouseholderQr().solve(ones);
    if ((s.array() < 0.0).any() || !s.allFinite()) continue;
    const double cost = (sub * s - ones).squaredNorm();
    if (cost < best_cost) {
      best_cost = cost;
      best.setZero();
      for (std::size_t c = 0; c < cols.size(); ++c) best(cols[c]) = s(static_cast<Eigen::Index>(c));
    }
  }
  return best;
}

Candidate FitGivenTimes(const std::vector<double>& times, const std::vector<long long>& m, double tau0_s,
                        double plateau) {
  const auto rows = static_cast<Eigen::Index>(m.size());
  const auto cols = static_cast<Eigen::Index>(times.size());
  Eigen::MatrixXd a(rows, cols);  // AV of a unit-variance GM, relative to the plateau
  for (Eigen::Index j = 0; j < rows; ++j)
    for (Eigen::Index i = 0; i < cols; ++i)
      a(j, i) = theory::GaussMarkovAllanVariance(1.0, times[static_cast<std::size_t>(i)],
                                                 m[static_cast<std::size_t>(j)], tau0_s) /
                plateau;
  const Eigen::VectorXd s = NonNegativeLeastSquares(a);
  const Eigen::VectorXd err = (a * s).array() - 1.0;
  Candidate c;
  c.correlation_time_s = times;
  c.variance.assign(s.data(), s.data() + s.size());
  Eigen::Index where = 0;
  c.worst = err.cwiseAbs().maxCoeff(&where);
  c.worst_tau_s = static_cast<double>(m[static_cast<std::size_t>(where)]) * tau0_s;
  return c;
}

}  // namespace

Status FlickerFitOptions::Validate() const {
  if (min_terms < 2 || max_terms > 8 || min_terms > max_terms)
    return UsageError("FlickerFitOptions::min_terms = " + std::to_string(min_terms) +
                      ", max_terms = " + std::to_string(max_terms) + "; required 2 <= min <= max <= 8");
  if (!(target_relative_error > 0.0) || !std::isfinite(target_relative_error))
    return UsageError("FlickerFitOptions::target_relative_error = " + FormatNumber(target_relative_error) +
                      "; required finite and > 0");
  return {};
}

Expected<FlickerFit> FitFlickerWithGaussMarkov(double b, double tau0_s, double tau_min_s, double tau_max_s,
                                               const FlickerFitOptions& options) {
  if (auto ok = options.Validate(); !ok) return std::unexpected(ok.error());
  if (!(b > 0.0) || !std::isfinite(b))
    return InputError("bias_instability b = " + FormatNumber(b) + "; required finite and > 0");
  if (!(tau0_s > 0.0) || !(tau_min_s >= tau0_s * (1.0 - 1e-12)) || !(tau_max_s > tau_min_s) ||
      !std::isfinite(tau_max_s))
    return InputError("bias-instability approximation range [" + FormatNumber(tau_min_s) + ", " +
                      FormatNumber(tau_max_s) + "] s with tau0 = " + FormatNumber(tau0_s) +
                      " s; required tau0 <= tau_min < tau_max < inf");
  // 8 log-spaced averaging factors per decade over the range (distinct integers).
  std::vector<long long> m;
  const double m_lo = std::max(1.0, std::round(tau_min_s / tau0_s));
  const double m_hi = std::max(m_lo + 1.0, std::floor(tau_max_s / tau0_s));
  const int points = std::max(2, static_cast<int>(std::ceil(8.0 * std::log10(m_hi / m_lo))) + 1);
  for (int j = 0; j < points; ++j) {
    const auto mj = static_cast<long long>(std::llround(m_lo * std::pow(m_hi / m_lo, j / (points - 1.0))));
    if (m.empty() || mj > m.back()) m.push_back(mj);
  }
  const double plateau = theory::BiasInstabilityPlateauAllanVariance(b);
  const double lo = std::log10(static_cast<double>(m.front()) * tau0_s);
  const double hi = std::log10(static_cast<double>(m.back()) * tau0_s);
  // The GM AV peaks at 1.89 T and falls as 1/tau beyond, so the shortest T sits
  // near the bottom of the range and the longest near its top.
  constexpr int kGrid = 21;
  Candidate chosen;
  for (int n = options.min_terms; n <= options.max_terms; ++n) {
    Candidate best;
    for (int a = 0; a < kGrid; ++a) {
      const double log_lo = lo - 1.5 + 2.0 * a / (kGrid - 1.0);
      for (int c = 0; c < kGrid; ++c) {
        const double log_hi = hi - 1.5 + 2.0 * c / (kGrid - 1.0);
        if (log_hi <= log_lo + 0.1) continue;
        std::vector<double> times(static_cast<std::size_t>(n));
        for (int i = 0; i < n; ++i)
          times[static_cast<std::size_t>(i)] = std::pow(10.0, log_lo + (log_hi - log_lo) * i / (n - 1.0));
        Candidate cand = FitGivenTimes(times, m, tau0_s, plateau);
        if (cand.worst < best.worst) best = std::move(cand);
      }
    }
    chosen = std::move(best);
    if (chosen.worst <= options.target_relative_error) break;
  }
  if (!std::isfinite(chosen.worst))
    return NumericalError("bias-instability approximation: no non-negative GM fit found");
  FlickerFit fit;
  fit.tau_min_s = static_cast<double>(m.front()) * tau0_s;
  fit.tau_max_s = static_cast<double>(m.back()) * tau0_s;
  fit.worst_relative_error = chosen.worst;
  fit.worst_error_tau_s = chosen.worst_tau_s;
  for (std::size_t i = 0; i < chosen.variance.size(); ++i) {
    if (chosen.variance[i] <= 0.0) continue;             // a term the NNLS switched off
    fit.sigma.push_back(std::sqrt(chosen.variance[i]));  // s_i = sigma_i^2
    fit.correlation_time_s.push_back(chosen.correlation_time_s[i]);
  }
  return fit;
}

// A few (tau0, t_max) pairs occur per run: the drift of a model, its
// perturbations (exports/inflation.h) and its alternatives share them.
Expected<FlickerFit> UnitFlickerFit(double tau0, double t_max) {
  static std::mutex mutex;
  static std::vector<std::pair<std::pair<double, double>, FlickerFit>> cache;
  {
    const std::lock_guard<std::mutex> lock(mutex);
    for (const auto& [key, fit] : cache)
      if (key.first == tau0 && key.second == t_max) return fit;
  }
  auto fit = FitFlickerWithGaussMarkov(1.0, tau0, tau0, t_max);
  if (!fit) return fit;
  const std::lock_guard<std::mutex> lock(mutex);
  constexpr std::size_t kCacheSize = 32;
  if (cache.size() >= kCacheSize) cache.erase(cache.begin());
  cache.push_back({{tau0, t_max}, *fit});
  return fit;
}

}  // namespace sn
