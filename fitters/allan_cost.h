// The Ceres cost functor of the Allan fit (fitters/allan_fit.h): one residual
// per tau, (AV_hat_j - AV(theta; m_j)) / sd_j, whitened by the inverse Cholesky
// factor of the correlation matrix. Exposed so tests can check it against
// numeric differentiation.
#pragma once

#include <cstddef>
#include <vector>

#include "fitters/parameter_layout.h"

namespace sn {

/// How the residuals are weighted at one pass: r_j = (AV_hat_j - AV_j) / sd_j,
// then whitened by the inverse Cholesky factor of the correlation matrix
// (e = L^-1 r, R = L L^T), or only sqrt(w_j)-scaled in the diagonal mode.
struct Weighting {
  std::vector<double> scale;  // 1/sd_j (x sqrt(w_j) in the diagonal mode)
  std::vector<double> linv;   // J x J lower-triangular L^-1, row-major; empty = diagonal
  double log_det = 0.0;       // ln det Sigma = sum_j 2 ln sd_j + ln det R
  // What the scale was built from, so that the discrepancy eps can change
  // without recomputing the model, its EDFs and the correlation's factor.
  std::vector<double> model_av;      // AV(theta_prev; m_j)
  std::vector<double> relative_var;  // 2 / edf_j
  std::vector<double> density;       // w_j (diagonal mode), 1 (correlated)
  double log_det_r = 0.0;            // ln det R (0 in the diagonal mode)
};

/// The Ceres functor: data and the pass's weighting in members, the model AV from
// the shared template in fitters/parameter_layout.h.
struct AllanCostFunctor {
  ParameterLayout layout;
  double tau0_s = 0.0;
  std::vector<long long> m;
  std::vector<double> av_hat;
  Weighting weighting;

  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    const T* p = parameters[0];
    const std::size_t J = m.size();
    if (weighting.linv.empty()) {
      for (std::size_t j = 0; j < J; ++j)
        residuals[j] = (av_hat[j] - LayoutAllanVariance(layout, p, m[j], tau0_s)) * weighting.scale[j];
      return true;
    }
    std::vector<T> r(J);
    for (std::size_t j = 0; j < J; ++j)
      r[j] = (av_hat[j] - LayoutAllanVariance(layout, p, m[j], tau0_s)) * weighting.scale[j];
    for (std::size_t i = 0; i < J; ++i) {
      T e = r[i] * weighting.linv[i * J + i];
      for (std::size_t k = 0; k < i; ++k) e += r[k] * weighting.linv[i * J + k];
      residuals[i] = e;
    }
    return true;
  }
};

}  // namespace sn
