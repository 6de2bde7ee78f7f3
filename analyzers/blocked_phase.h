// The phase of rate samples, x_0 = 0, x_k = sum_{i<k} (y_i - mean(y)) (as
// allan_kernels.h BuildPhaseFromRate), without an n-sample buffer: x is kept
// only every kCheckpointSpacing samples (in long double, 1/64 of the samples'
// bytes x 2) and any stretch of it is rebuilt from the nearest checkpoint and
// the samples, which the caller keeps. For the overlapping Allan deviation of
// a caller's array (the Python module) in the array's own memory plus ~3 %.
//
// Accuracy: a value is its checkpoint as a double-double plus a local sum in
// double of at most a window's samples (|sum| ~ sigma sqrt(window)), rounded
// once: within a few eps sigma sqrt(window) of BuildPhaseFromRate's, far below
// the rounding of x itself (eps sigma sqrt(n)) that both carry.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace sn {

class BlockedPhase {
 public:
  static constexpr long long kCheckpointSpacing = 64;

  /// The phase of `rate` (kept by reference: it must outlive this object).
  explicit BlockedPhase(std::span<const double> rate);

  /// N = n + 1 phase points.
  [[nodiscard]] long long points() const { return static_cast<long long>(rate_.size()) + 1; }
  [[nodiscard]] double mean() const { return mean_; }

  /// x[first], ..., x[first + out.size() - 1]; first + out.size() <= points().
  void Values(long long first, std::span<double> out) const;

  /// x[(k+1) m] - x[k m] for k < count (the m-sample sums of y - mean):
  /// O(count * min(m, kCheckpointSpacing)), not O(count * m).
  [[nodiscard]] std::vector<double> Sums(long long m, long long count) const;

 private:
  /// x[i] as a double-double: the checkpoint below i plus the samples up to i.
  void Start(long long i, double& hi, double& lo) const;

  std::span<const double> rate_;
  double mean_ = 0.0;
  std::vector<long double> checkpoints_;  ///< x[j * kCheckpointSpacing]
};

}  // namespace sn
