#include "fitters/likelihood_fit.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

#include "fitters/parameter_layout.h"

namespace sn {
namespace {

constexpr int kMaxStates = 4;
constexpr int kMaxParams = 8;
// Measured (bench/fit_bench.cc, 50 seeds, GM + white at SNR 100): at L = 100 T the
// likelihood reaches q95 sigma 0.15 / T 0.37 where the Allan fit gives 0.18 / 0.47;
// at 300 T the Allan fit already meets the bounds (0.06 / 0.13).
constexpr double kRefineBelowCorrelationTimes = 300.0;
using Jet = ceres::Jet<double, kMaxParams>;

double Change(double a, double b) { return std::abs(a - b) / std::max(std::abs(a), 1e-300); }
double Change(const Jet& a, const Jet& b) {
  double c = Change(a.a, b.a);
  const double scale = std::max(std::abs(a.a), 1e-300);
  for (int i = 0; i < kMaxParams; ++i) c = std::max(c, std::abs(a.v[i] - b.v[i]) / scale);
  return c;
}

// -2 ln L (restricted, constant offset profiled out); see the header.
template <typename T>
T Neg2LogLikelihood(std::span<const double> y, double tau0, const ParameterLayout& layout, const T* p) {
  using std::exp;
  using std::expm1;
  using std::log;
  const int g = static_cast<int>(layout.gm_sigma.size());
  const bool rw = layout.random_walk >= 0;
  const int s = g + (rw ? 1 : 0);
  T phi[kMaxStates], qd[kMaxStates];
  T P[kMaxStates][kMaxStates];
  for (int i = 0; i < kMaxStates; ++i)
    for (int j = 0; j < kMaxStates; ++j) P[i][j] = T(0.0);
  for (int i = 0; i < g; ++i) {
    const T sigma = exp(p[layout.gm_sigma[i]]);
    const T a = tau0 / exp(p[layout.gm_time[i]]);
    phi[i] = exp(-a);
    qd[i] = -sigma * sigma * expm1(-2.0 * a);
    P[i][i] = sigma * sigma;  // stationary start
  }
  if (rw) {
    const T k = exp(p[layout.random_walk]);
    phi[g] = T(1.0);
    qd[g] = k * k * tau0;
  }
  const T n_white = exp(p[layout.white]);
  const T r = n_white * n_white / tau0;

  T x[kMaxStates], xg[kMaxStates], gain[kMaxStates], gain_prev[kMaxStates];
  for (int i = 0; i < kMaxStates; ++i) x[i] = xg[i] = gain[i] = gain_prev[i] = T(0.0);
  T S = r, log_s = log(r);
  T sum_log_s(0.0), sum_nu2(0.0), sum_nug(0.0), sum_g2(0.0);
  bool steady = false;
  int stable_steps = 0;
  const std::size_t n = y.size();
  std::size_t k = 0;
  for (; k < n && !steady; ++k) {
    // P holds P-_k. Gain and innovation variance.
    T h[kMaxStates];
    S = r;
    for (int i = 0; i < s; ++i) {
      h[i] = T(0.0);
      for (int j = 0; j < s; ++j) h[i] += P[i][j];
      S += h[i];
    }
    for (int i = 0; i < s; ++i) gain[i] = h[i] / S;
    log_s = log(S);
    T nu = T(y[k]), nug = T(1.0);
    for (int i = 0; i < s; ++i) nu -= x[i], nug -= xg[i];
    sum_log_s += log_s;
    sum_nu2 += nu * nu / S;
    sum_nug += nu * nug / S;
    sum_g2 += nug * nug / S;
    for (int i = 0; i < s; ++i) {
      x[i] = phi[i] * (x[i] + gain[i] * nu);
      xg[i] = phi[i] * (xg[i] + gain[i] * nug);
    }
    // P-_{k+1} = Phi (P- - h h^T / S) Phi + Qd.
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < s; ++j) P[i][j] = phi[i] * phi[j] * (P[i][j] - h[i] * h[j] / S) + (i == j ? qd[i] : T(0.0));
    double change = 0.0;
    for (int i = 0; i < s; ++i) change = std::max(change, Change(gain[i], gain_prev[i]));
    for (int i = 0; i < s; ++i) gain_prev[i] = gain[i];
    stable_steps = change < 1e-12 ? stable_steps + 1 : 0;
    steady = stable_steps >= 3;
  }
  // Steady state: fixed gain and S.
  const T inv_s = 1.0 / S;
  T acc_nu2(0.0), acc_nug(0.0), acc_g2(0.0);
  for (; k < n; ++k) {
    T nu = T(y[k]), nug = T(1.0);
    for (int i = 0; i < s; ++i) nu -= x[i], nug -= xg[i];
    acc_nu2 += nu * nu;
    acc_nug += nu * nug;
    acc_g2 += nug * nug;
    for (int i = 0; i < s; ++i) {
      x[i] = phi[i] * (x[i] + gain[i] * nu);
      xg[i] = phi[i] * (xg[i] + gain[i] * nug);
    }
    sum_log_s += log_s;
  }
  sum_nu2 += acc_nu2 * inv_s;
  sum_nug += acc_nug * inv_s;
  sum_g2 += acc_g2 * inv_s;
  return sum_log_s + sum_nu2 - sum_nug * sum_nug / sum_g2 + log(sum_g2);
}

class LikelihoodFunction final : public ceres::FirstOrderFunction {
 public:
  LikelihoodFunction(std::vector<double> y, double tau0, ParameterLayout layout)
      : y_(std::move(y)), tau0_(tau0), layout_(std::move(layout)) {
    record_s_ = tau0_ * static_cast<double>(y_.size());
  }
  bool Evaluate(const double* p, double* cost, double* gradient) const override {
    // Keep the line search inside the physical range.
    for (int idx : layout_.gm_time)
      if (!(p[idx] > std::log(0.1 * tau0_)) || !(p[idx] < std::log(1e3 * record_s_))) return false;
    for (int i = 0; i < layout_.size; ++i)
      if (!std::isfinite(p[i]) || std::abs(p[i]) > 700.0) return false;
    if (gradient == nullptr) {
      *cost = 0.5 * Neg2LogLikelihood<double>(y_, tau0_, layout_, p);
      return std::isfinite(*cost);
    }
    Jet pj[kMaxParams];
    for (int i = 0; i < layout_.size; ++i) pj[i] = Jet(p[i], i);
    const Jet v = Neg2LogLikelihood<Jet>(y_, tau0_, layout_, pj);
    *cost = 0.5 * v.a;
    for (int i = 0; i < layout_.size; ++i) gradient[i] = 0.5 * v.v[i];
    bool ok = std::isfinite(*cost);
    for (int i = 0; i < layout_.size; ++i) ok = ok && std::isfinite(gradient[i]);
    return ok;
  }
  int NumParameters() const override { return layout_.size; }

 private:
  std::vector<double> y_;
  double tau0_;
  double record_s_;
  ParameterLayout layout_;
};

std::vector<double> MeanRemoved(std::span<const double> y) {
  double mean = 0.0;
  for (double v : y) mean += v;
  mean /= static_cast<double>(y.size());
  std::vector<double> out(y.begin(), y.end());
  for (double& v : out) v -= mean;
  return out;
}

}  // namespace

Status LikelihoodFitOptions::Validate() const {
  if (max_iterations < 1)
    return UsageError("LikelihoodFitOptions::max_iterations = " + std::to_string(max_iterations) + "; required >= 1");
  return {};
}

bool SupportsLikelihoodRefinement(const ModelSpec& spec) {
  return spec.white && spec.gauss_markov_count >= 1 && !spec.quantization && !spec.bias_instability &&
         !spec.rate_ramp && spec.gauss_markov_count + (spec.random_walk ? 1 : 0) <= kMaxStates &&
         spec.ParameterCount() <= kMaxParams;
}

bool ShouldRefineByLikelihood(const NoiseModel& model, double record_length_s) {
  if (!SupportsLikelihoodRefinement(ModelSpec::Of(model))) return false;
  double t_max = 0.0;
  for (const auto& gm : model.gauss_markov) t_max = std::max(t_max, gm.correlation_time_s.value);
  return record_length_s < kRefineBelowCorrelationTimes * t_max;
}

Expected<double> GaussMarkovNeg2LogLikelihood(std::span<const double> y, double sample_rate_hz,
                                              const NoiseModel& model) {
  const ModelSpec spec = ModelSpec::Of(model);
  if (!SupportsLikelihoodRefinement(spec))
    return UsageError("likelihood: model '" + spec.ToString() + "' is not white + gm [+ gm ...] [+ random_walk]");
  const ParameterLayout layout = ParameterLayout::For(spec);
  const std::vector<double> p = layout.FromModel(model);
  const std::vector<double> centred = MeanRemoved(y);
  return Neg2LogLikelihood<double>(centred, 1.0 / sample_rate_hz, layout, p.data());
}

Expected<LikelihoodFit> RefineByLikelihood(std::span<const double> y, double sample_rate_hz, const NoiseModel& start,
                                           const LikelihoodFitOptions& options) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  const ModelSpec spec = ModelSpec::Of(start);
  if (!SupportsLikelihoodRefinement(spec))
    return UsageError("likelihood refinement: model '" + spec.ToString() +
                      "' is not white + gm [+ gm ...] [+ random_walk]");
  if (y.size() < 16) return UsageError("likelihood refinement: " + std::to_string(y.size()) + " samples; need >= 16");
  if (!(sample_rate_hz > 0.0)) return UsageError("likelihood refinement: sample rate must be > 0");
  const ParameterLayout layout = ParameterLayout::For(spec);
  const double tau0 = 1.0 / sample_rate_hz;
  std::vector<double> p = layout.FromModel(start);
  for (double v : p)
    if (!std::isfinite(v)) return UsageError("likelihood refinement: start model has a non-positive parameter");

  auto* function = new LikelihoodFunction(MeanRemoved(y), tau0, layout);
  ceres::GradientProblem problem(function);
  ceres::GradientProblemSolver::Options so;
  so.line_search_direction_type = ceres::LBFGS;
  so.max_num_iterations = options.max_iterations;
  so.logging_type = ceres::SILENT;
  so.function_tolerance = 1e-12;
  so.gradient_tolerance = 1e-9;
  so.parameter_tolerance = 1e-10;
  ceres::GradientProblemSolver::Summary summary;
  ceres::Solve(so, problem, p.data(), &summary);

  LikelihoodFit fit;
  fit.termination = ceres::TerminationTypeToString(summary.termination_type);
  fit.message = summary.message;
  fit.iterations = static_cast<int>(summary.iterations.size());
  for (double v : p)
    if (!std::isfinite(v)) return NumericalError("likelihood refinement produced a non-finite parameter");
  fit.neg2_log_likelihood = 2.0 * summary.final_cost;
  fit.model = layout.ToModel(p.data());
  fit.usable = summary.termination_type == ceres::CONVERGENCE;

  // Hessian of -ln L by central differences of the gradient.
  const int P = layout.size;
  Eigen::MatrixXd H(P, P);
  bool ok = true;
  const double h = 1e-4;
  std::vector<double> gp(P), gm(P), q(p);
  double c = 0.0;
  for (int i = 0; i < P && ok; ++i) {
    q = p;
    q[i] += h;
    ok = ok && problem.Evaluate(q.data(), &c, gp.data());
    q[i] -= 2.0 * h;
    ok = ok && problem.Evaluate(q.data(), &c, gm.data());
    for (int j = 0; j < P; ++j) H(i, j) = (gp[j] - gm[j]) / (2.0 * h);
  }
  if (ok) {
    const Eigen::MatrixXd Hs = 0.5 * (H + H.transpose());
    Eigen::LLT<Eigen::MatrixXd> llt(Hs);
    if (llt.info() == Eigen::Success) {
      const Eigen::MatrixXd cov = llt.solve(Eigen::MatrixXd::Identity(P, P));
      auto se = [&](int i) { return std::exp(p[i]) * std::sqrt(std::max(0.0, cov(i, i))); };
      fit.model.white->stderr_ = se(layout.white);
      for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i) {
        fit.model.gauss_markov[i].sigma.stderr_ = se(layout.gm_sigma[i]);
        fit.model.gauss_markov[i].correlation_time_s.stderr_ = se(layout.gm_time[i]);
      }
      if (layout.random_walk >= 0) fit.model.random_walk->stderr_ = se(layout.random_walk);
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
