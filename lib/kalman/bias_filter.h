// The per-axis Kalman bias estimator (seed eqs. 3-4; docs/theory.md, The Kalman bias estimator)
// and its optional Rauch-Tung-Striebel smoother.
//
//   predict:  x- = Phi x+,           P- = Phi P+ Phi^T + Qd
//   update:   nu = y - H x-,  S = H P- H^T + R,  K = P- H^T / S,
//             x+ = x- + K nu,   P+ = P- - K S K^T
//
// One pass, O(states^2) per sample (Phi is diagonal apart from the ramp
// coupling, H is 0/1), no allocation after Create. Fast paths: one state
// (a GM or a random walk; after P- has reached its floating-point fixed point,
// within 2 ulp, the recursion continues with that constant gain, which is the
// same arithmetic to rounding) and two states (GM + constant bias). More
// states: the full recursion until the gain stops changing (1e-14 relative),
// then constant gain, O(states) per sample; a diffuse constant bias beside them,
// whose gain would fall as 1/k forever, is profiled out exactly by the
// augmented filter (de Jong 1991; bias_filter.cc ProcessAugmented).
//
// The input is the raw rate signal, constant bias included; b_hat is the sum
// of the bias states, so corrected = y - b_hat is the bias-free signal.
//
// References
//  [1] seed paper eqs. (3)-(4); docs/theory.md, The Kalman bias estimator.
//  [2] H. E. Rauch, F. Tung, C. T. Striebel, "Maximum likelihood estimates of
//      linear dynamic systems", AIAA J. 3(8), 1965, 1445-1450 (smoother).
//  [3] Bar-Shalom, Li, Kirubarajan (2001), section 8.6 (fixed-interval smoother).
#pragma once

#include <array>
#include <cstddef>
#include <memory>
#include <span>

#include <Eigen/Core>

#include "lib/error.h"
#include "lib/kalman/bias_model.h"

namespace sn {

/// Caller-provided per-sample outputs; each is optional (empty = not written)
/// and otherwise must have exactly as many elements as the input chunk.
struct BiasFilterOutputs {
  std::span<double> bias;                   ///< b_hat_k = H x+_k [units]
  std::span<double> corrected;              ///< y_k - b_hat_k [units]
  std::span<double> normalized_innovation;  ///< nu_k / sqrt(S_k), ~N(0,1) if the model is right
  std::span<double> bias_variance;          ///< H P+_k H^T [units^2]
};

/// Most states one filter carries (GM terms + up to 4 flicker GMs + random walk + constant + slope).
inline constexpr int kMaxBiasStates = 16;

class BiasFilter {
 public:
  /// Fails (input error) on a model with more than kMaxBiasStates states or a
  /// non-finite matrix.
  static Expected<BiasFilter> Create(const KalmanBiasModel& model);
  BiasFilter(BiasFilter&&) noexcept;
  BiasFilter& operator=(BiasFilter&&) noexcept;
  ~BiasFilter();

  /// Filters the next y.size() samples [units], continuing from the previous
  /// call (so a recording can be fed in chunks). Fails with a usage error when
  /// an output span has the wrong size, and with an input error naming the
  /// sample when y holds a NaN or Inf (the state is then no longer usable).
  Status Process(std::span<const double> y, const BiasFilterOutputs& outputs = {});

  [[nodiscard]] long long samples() const;                ///< processed so far
  [[nodiscard]] double last_bias_gain() const;            ///< H K of the last update
  [[nodiscard]] double last_innovation_variance() const;  ///< S of the last update [units^2]
  [[nodiscard]] Eigen::VectorXd state() const;            ///< x+ [units]
  [[nodiscard]] Eigen::MatrixXd covariance() const;       ///< P+ [units^2]

 private:
  struct Impl;
  explicit BiasFilter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Fixed-interval RTS smoother output (optional spans, each y.size()).
struct SmootherOutputs {
  std::span<double> bias;           ///< H x^s_k: the batch bias estimate [units]
  std::span<double> bias_variance;  ///< H P^s_k H^T [units^2]
};

/// Doubles of workspace SmoothBias needs for n samples: n * states for the
/// filtered states plus 2 * ceil(sqrt(n)) * states^2 for covariance
/// checkpoints and one recomputed block (P+ is data-independent, so it is
/// stored every ceil(sqrt(n)) samples and recomputed block-wise in the
/// backward pass). 1-state model, n = 1e8: 1e8 doubles = 0.8 GB.
std::size_t SmootherWorkspaceSize(const KalmanBiasModel& model, std::size_t n);

/// Runs the filter forward over the whole y and the RTS backward pass [2]:
///   C_k = P+_k Phi^T (P-_{k+1})^{-1},
///   x^s_k = x+_k + C_k (x^s_{k+1} - x-_{k+1}),
///   P^s_k = P+_k + C_k (P^s_{k+1} - P-_{k+1}) C_k^T.
/// The memory is the caller's choice: pass `workspace` of at least
/// SmootherWorkspaceSize(model, y.size()) doubles, or an empty span to let the
/// function allocate it once. O(states^3) per sample.
/// Fails like BiasFilter::Process, or with a usage error on a short workspace.
Status SmoothBias(const KalmanBiasModel& model, std::span<const double> y, const SmootherOutputs& outputs,
                  std::span<double> workspace = {});

}  // namespace sn
