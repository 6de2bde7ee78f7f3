#include "fitters/allan_fit.h"
#include "lib/message_text.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <tuple>
#include <utility>

#include "fitters/allan_cost.h"
#include "fitters/model_edf.h"
#include "fitters/solver_interrupt.h"
#include "lib/noise_theory.h"

namespace sn {
namespace {

constexpr double kLn2 = 0.69314718055994530942;
// Log-parameter margin under which a solution counts as "at the bound".
constexpr double kBoundTolerance = 1e-3;
// Shortest GM correlation time, in sample periods.
constexpr double kFrontEndMinSamples = 0.25;
// The likelihood-ratio threshold at which the discrepancy eps enters (see ProfileDiscrepancy).
constexpr double kDiscrepancyTest = 9.0;
// ... and only when the plain fit's chi2 exceeds this many times the number of taus.
constexpr double kDiscrepancyChi2PerPoint = 3.0;
// The largest model discrepancy eps.
constexpr double kMaxDiscrepancy = 0.25;
// Correlation time of the front-end starts, in sample periods.
constexpr double kFrontEndStartSamples = 0.5;

// sd_j of AV_hat_j at a model: AV sqrt(2/edf) (docs/theory.md, The fit), and
// the correlation across taus (fitters/model_edf.h AllanCorrelationMatrix).
// The scale and ln det of `w` at the discrepancy eps: sd_j^2 = AV_j^2 2/edf_j +
// (eps AV_hat_j)^2, the sampling variance at the model plus the model-discrepancy
// variance relative to the MEASURED point (docs/theory.md, "The fit": a relative
// misfit no closed-form term describes). Relative to the model it would let a
// model that shrinks lower ln det Sigma, a pathology of relative-error likelihoods;
// the measured value is exact enough where eps matters (EDF >> 1/eps^2).
void SetDiscrepancy(const AllanFitData& data, Weighting& w, double eps) {
  const std::size_t J = w.model_av.size();
  w.log_det = w.log_det_r;
  for (std::size_t j = 0; j < J; ++j) {
    const double floor = eps * data.av[j];
    double sd = std::sqrt(w.model_av[j] * w.model_av[j] * w.relative_var[j] + floor * floor);
    // A degenerate model (all terms at their floor) must not produce infinite weights.
    if (!(sd > 0.0) || !std::isfinite(sd)) sd = data.av[j];
    w.scale[j] = std::sqrt(w.density[j]) / sd;
    w.log_det += 2.0 * std::log(sd / std::sqrt(w.density[j]));
  }
}

Weighting ComputeWeighting(const AllanFitData& data, const NoiseModel& model, bool correlated, double discrepancy) {
  const std::size_t J = data.m.size();
  Weighting w;
  w.scale.resize(J);
  w.model_av.resize(J);
  w.relative_var.resize(J);
  w.density.assign(J, 1.0);
  std::vector<double> slopes(J);
  for (std::size_t j = 0; j < J; ++j) {
    w.model_av[j] = theory::ModelAllanVariance(model, data.m[j], data.tau0_s);
    w.relative_var[j] = 2.0 / ModelAllanEdf(model, data.m[j], data.tau0_s, data.samples);
    if (!correlated) w.density[j] = data.density_weight[j];
    slopes[j] = ModelAllanSlope(model, data.m[j], data.tau0_s);
  }
  if (!correlated) {
    SetDiscrepancy(data, w, discrepancy);
    return w;
  }
  const std::vector<double> r = AllanCorrelationMatrix(data.m, slopes);
  Eigen::MatrixXd R(J, J);
  for (std::size_t i = 0; i < J; ++i)
    for (std::size_t j = 0; j < J; ++j) R(i, j) = r[i * J + j];
  R.diagonal().array() += 1e-9;  // rounding guard; the kernel is positive definite
  Eigen::LLT<Eigen::MatrixXd> llt(R);
  if (llt.info() != Eigen::Success) {  // fall back to the diagonal weighting
    SetDiscrepancy(data, w, discrepancy);
    return w;
  }
  const Eigen::MatrixXd L = llt.matrixL();
  const Eigen::MatrixXd linv = L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(J, J));
  for (std::size_t j = 0; j < J; ++j) w.log_det_r += 2.0 * std::log(L(j, j));
  SetDiscrepancy(data, w, discrepancy);
  w.linv.assign(J * J, 0.0);
  for (std::size_t i = 0; i < J; ++i)
    for (std::size_t j = 0; j <= i; ++j) w.linv[i * J + j] = linv(i, j);
  return w;
}

std::vector<double> WeightedResiduals(const AllanFitData& data, const ParameterLayout& layout,
                                      std::span<const double> p, const Weighting& w) {
  AllanCostFunctor f;
  f.layout = layout;
  f.tau0_s = data.tau0_s;
  f.m = data.m;
  f.av_hat = data.av;
  f.weighting = w;
  std::vector<double> r(data.m.size());
  const double* params[] = {p.data()};
  f(params, r.data());
  return r;
}

// chi2_w at the model's own weighting, and ln det Sigma of that weighting.
std::pair<double, double> Objective(const AllanFitData& data, const ParameterLayout& layout, std::span<const double> p,
                                    bool correlated, double discrepancy) {
  const Weighting w = ComputeWeighting(data, layout.ToModel(p.data()), correlated, discrepancy);
  const std::vector<double> r = WeightedResiduals(data, layout, p, w);
  double sum = 0.0;
  for (double v : r) sum += v * v;
  return {sum, w.log_det};
}

// The model-discrepancy floor eps at the parameters p: the value that minimises
// the Gaussian -2 ln L = chi2_w + ln det Sigma over eps >= 0 (a profile
// likelihood; one nuisance parameter shared by every candidate). A log grid
// from 1e-4 to 1 (and 0), then golden-section refinement between the grid
// neighbours of the best point.
double ProfileDiscrepancy(const AllanFitData& data, const ParameterLayout& layout, std::span<const double> p,
                          bool correlated) {
  // One model evaluation: the weighting's basis at p, then only the scale changes with eps.
  Weighting w = ComputeWeighting(data, layout.ToModel(p.data()), correlated, 0.0);
  const std::size_t J = data.m.size();
  std::vector<double> r(J);
  double chi2_at = 0.0;
  auto f = [&](double eps) {
    SetDiscrepancy(data, w, eps);
    for (std::size_t j = 0; j < J; ++j) r[j] = (data.av[j] - w.model_av[j]) * w.scale[j];
    double chi2 = 0.0;
    if (w.linv.empty()) {
      for (double v : r) chi2 += v * v;
    } else {
      for (std::size_t i = 0; i < J; ++i) {
        double e = 0.0;
        for (std::size_t k = 0; k <= i; ++k) e += w.linv[i * J + k] * r[k];
        chi2 += e * e;
      }
    }
    chi2_at = chi2;
    const double v = chi2 + w.log_det;
    return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
  };
  // 6 per decade over 1e-4 .. kMaxDiscrepancy: a model off by more than that at
  // every tau is no description, and a larger eps would flatten the criterion
  // until any one term "fits".
  constexpr int kGrid = 22;
  auto grid = [](int k) {
    return std::pow(10.0, -4.0 + k / 6.0) * kMaxDiscrepancy / std::pow(10.0, -4.0 + 21.0 / 6.0);
  };
  const double at_zero = f(0.0);
  // The EDFs and correlations of the weighting are approximations good to
  // 10-20 %, which can inflate chi2 by a factor of ~1.5 on data from the model
  // family; a misfit of 3x the sampling variance is beyond them (chi2_16 > 48
  // has p = 3e-5), on real sensors chi2 / J is 1e2 - 1e4.
  if (chi2_at < kDiscrepancyChi2PerPoint * static_cast<double>(J)) return 0.0;
  double best_eps = 0.0, best = at_zero;
  int best_k = -1;
  for (int k = 0; k < kGrid; ++k) {
    const double v = f(grid(k));
    if (v < best) best = v, best_eps = grid(k), best_k = k;
  }
  // eps is a nuisance parameter on the boundary of its range: it enters only
  // when the data demand it, by a likelihood-ratio test at ~0.1 % (the null
  // distribution is half 0, half chi^2_1: P(chi^2_1 > 9) / 2 = 0.0013). Data from
  // the model family then keep the plain EDF weights.
  if (best_k < 0 || at_zero - best < kDiscrepancyTest) return 0.0;
  double a = std::log(best_k > 0 ? grid(best_k - 1) : 0.5 * grid(0));
  double b = std::log(grid(std::min(best_k + 1, kGrid - 1)));
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(std::exp(c)), fd = f(std::exp(d));
  for (int it = 0; it < 20; ++it) {
    if (fc < fd)
      b = d, d = c, fd = fc, c = b - g * (b - a), fc = f(std::exp(c));
    else
      a = c, c = d, fc = fd, d = a + g * (b - a), fd = f(std::exp(d));
  }
  const double eps = std::exp(0.5 * (a + b));
  const double v = f(eps);
  return v < best ? eps : best_eps;
}

struct PassResult {
  bool converged = false;
  int iterations = 0;
  std::string termination;
  std::string message;
};

// One reweighting pass: weights from the current parameters, then solve.
PassResult SolvePass(const AllanFitData& data, const ParameterLayout& layout, const ParameterBounds& bounds,
                     std::vector<double>& p, int max_iterations, bool correlated, double discrepancy,
                     ceres::Problem* keep_problem = nullptr) {
  auto functor = std::make_unique<AllanCostFunctor>();
  functor->layout = layout;
  functor->tau0_s = data.tau0_s;
  functor->m = data.m;
  functor->av_hat = data.av;
  functor->weighting = ComputeWeighting(data, layout.ToModel(p.data()), correlated, discrepancy);
  auto* cost = new ceres::DynamicAutoDiffCostFunction<AllanCostFunctor, 4>(functor.release());
  cost->AddParameterBlock(layout.size);
  cost->SetNumResiduals(static_cast<int>(data.m.size()));

  std::unique_ptr<ceres::Problem> owned;
  ceres::Problem* problem = keep_problem;
  if (problem == nullptr) {
    owned = std::make_unique<ceres::Problem>();
    problem = owned.get();
  }
  problem->AddResidualBlock(cost, nullptr, p.data());
  for (int i = 0; i < layout.size; ++i) {
    problem->SetParameterLowerBound(p.data(), i, bounds.lower[i]);
    problem->SetParameterUpperBound(p.data(), i, bounds.upper[i]);
  }
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.logging_type = ceres::SILENT;
  options.minimizer_progress_to_stdout = false;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.gradient_tolerance = 1e-14;
  options.parameter_tolerance = 1e-10;
  options.num_threads = 1;
  SolverInterrupt stop;
  options.callbacks.push_back(&stop);
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  ThrowIfInterrupted();
  PassResult result;
  result.converged = summary.termination_type == ceres::CONVERGENCE;
  result.iterations = static_cast<int>(summary.iterations.size());
  result.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.message = summary.message;
  return result;
}

double MinOver(const AllanFitData& data, auto&& value_of_j) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t j = 0; j < data.m.size(); ++j) best = std::min(best, value_of_j(j));
  return best;
}

double Tau(const AllanFitData& data, std::size_t j) { return static_cast<double>(data.m[j]) * data.tau0_s; }

// Largest sigma^2 a GM of correlation time t can have below the curve.
double GaussMarkovEnvelope(const AllanFitData& data, double t) {
  return MinOver(data, [&](std::size_t j) {
    return data.av[j] / theory::GaussMarkovAllanVariance(1.0, t, data.m[j], data.tau0_s);
  });
}

struct Envelopes {
  double q2, n2, b2, k2, r2, min_av, max_av;
};

Envelopes TangentEnvelopes(const AllanFitData& data) {
  Envelopes e{};
  e.q2 =
      MinOver(data, [&](std::size_t j) { return data.av[j] / theory::QuantizationAllanVariance(1.0, Tau(data, j)); });
  e.n2 = MinOver(data, [&](std::size_t j) { return data.av[j] / theory::WhiteAllanVariance(1.0, Tau(data, j)); });
  e.b2 = MinOver(data, [&](std::size_t j) { return data.av[j] / theory::BiasInstabilityPlateauAllanVariance(1.0); });
  e.k2 = MinOver(
      data, [&](std::size_t j) { return data.av[j] / theory::RandomWalkAllanVariance(1.0, data.m[j], data.tau0_s); });
  e.r2 = MinOver(data, [&](std::size_t j) { return data.av[j] / theory::RateRampAllanVariance(1.0, Tau(data, j)); });
  e.min_av = MinOver(data, [&](std::size_t j) { return data.av[j]; });
  e.max_av = -MinOver(data, [&](std::size_t j) { return -data.av[j]; });
  return e;
}

}  // namespace

Weighting AllanWeighting(const AllanFitData& data, const NoiseModel& model, bool correlated, double discrepancy) {
  return ComputeWeighting(data, model, correlated, discrepancy);
}

double AllanFitData::EffectivePoints() const {
  if (m.empty()) return 0.0;
  return std::log2(static_cast<double>(m.back()) / static_cast<double>(m.front())) + 1.0;
}

Status AllanFitOptions::Validate() const {
  if (reweight_passes < 1)
    return UsageError("AllanFitOptions::reweight_passes = " + std::to_string(reweight_passes) + "; required >= 1");
  if (max_iterations < 1)
    return UsageError("AllanFitOptions::max_iterations = " + std::to_string(max_iterations) + "; required >= 1");
  if (start_passes < 1 || start_passes > reweight_passes)
    return UsageError("AllanFitOptions::start_passes = " + std::to_string(start_passes) +
                      "; required in [1, reweight_passes]");
  return {};
}

Expected<AllanFitData> PrepareAllanFitData(const AllanCurve& curve) {
  if (!(curve.sample_period_s > 0.0) || !std::isfinite(curve.sample_period_s))
    return InputError("AllanCurve::sample_period_s = " + FormatNumber(curve.sample_period_s) + "; required > 0");
  if (curve.samples < 8)
    return InputError("AllanCurve::samples = " + std::to_string(curve.samples) + "; required >= 8");
  if (!curve.statistic.empty() && curve.statistic != "oadev" && curve.statistic != "adev")
    return InputError("AllanCurve::statistic = '" + curve.statistic +
                      "'; the fit models the Allan variance (oadev or adev)");
  // A curve read back from analysis.json may carry tau_s only: m = round(tau / tau0).
  std::vector<long long> factors = curve.m;
  if (factors.empty() && curve.tau_s.size() == curve.deviation.size())
    for (double tau : curve.tau_s) factors.push_back(std::llround(tau / curve.sample_period_s));
  if (factors.size() != curve.deviation.size())
    return InputError("AllanCurve: m has " + std::to_string(curve.m.size()) + " entries but deviation has " +
                      std::to_string(curve.deviation.size()));
  AllanFitData data;
  data.tau0_s = curve.sample_period_s;
  data.samples = curve.samples;
  std::vector<std::pair<long long, double>> points;
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const long long m = factors[j];
    const double d = curve.deviation[j];
    if (m < 1 || 2 * m >= curve.samples || !std::isfinite(d) || !(d > 0.0)) continue;
    points.emplace_back(m, d * d);
  }
  std::sort(points.begin(), points.end());
  points.erase(
      std::unique(points.begin(), points.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
      points.end());
  // Thin grids denser than 20 per decade (e.g. "all"): keep the first point of each 1/20-decade cell.
  std::vector<std::pair<long long, double>> kept;
  double last_cell = -1.0;
  for (const auto& pt : points) {
    const double cell = std::floor(20.0 * std::log10(static_cast<double>(pt.first)));
    if (cell > last_cell) kept.push_back(pt), last_cell = cell;
  }
  if (kept.size() < 3)
    return InputError("AllanCurve has " + std::to_string(kept.size()) +
                      " usable points (finite, positive, m < n/2); the fit needs at least 3");
  // The fit weighs each AV by its variance ~AV^2 / edf, and the PSD fit and the
  // covariance square those again: an AV outside [1e-120, 1e120] (an ADEV
  // outside 1e-60..1e60 in the signal's units) under- or overflows there
  // (subnormal Jacobians stall Ceres' SVD). No sensor's noise is that far
  // from 1 in any unit; the remedy is the unit.
  constexpr double kMinDeviation = 1e-60, kMaxDeviation = 1e60;
  for (const auto& [m, av] : kept)
    if (!(av >= kMinDeviation * kMinDeviation && av <= kMaxDeviation * kMaxDeviation))
      return InputError("the Allan deviation " + FormatNumber(std::sqrt(av)) +
                        " at tau = " + FormatNumber(static_cast<double>(m) * curve.sample_period_s) +
                        " s is outside 1e-60..1e60 in the signal's units, where the fit's variances under- or "
                        "overflow double arithmetic; give the samples in another unit");
  for (const auto& [m, av] : kept) {
    data.m.push_back(m);
    data.av.push_back(av);
  }
  const std::size_t J = data.m.size();
  data.density_weight.assign(J, 1.0);
  for (std::size_t j = 0; j < J; ++j) {
    const double lo = std::log(static_cast<double>(data.m[j > 0 ? j - 1 : j]));
    const double hi = std::log(static_cast<double>(data.m[j + 1 < J ? j + 1 : j]));
    const double spacing = (hi - lo) / ((j > 0 ? 1.0 : 0.0) + (j + 1 < J ? 1.0 : 0.0));
    data.density_weight[j] = std::min(1.0, spacing / kLn2);
  }
  return data;
}

ParameterBounds BoundsFor(const ParameterLayout& layout, const AllanFitData& data) {
  const Envelopes e = TangentEnvelopes(data);
  ParameterBounds b;
  b.lower.assign(layout.size, 0.0);
  b.upper.assign(layout.size, 0.0);
  constexpr double kAbove = 3.0;  // e^3 = 20x the envelope amplitude
  // Floor: the term's largest AV over the curve is 1e-8 of the curve's smallest AV.
  auto set = [&](int index, double envelope_sq, double max_unit_av) {
    if (index < 0) return;
    b.upper[index] = 0.5 * std::log(envelope_sq) + kAbove;
    b.lower[index] = 0.5 * std::log(1e-8 * e.min_av / max_unit_av);
    if (b.lower[index] > b.upper[index] - 1.0) b.lower[index] = b.upper[index] - 1.0;
  };
  const double tau_min = Tau(data, 0), tau_max = Tau(data, data.m.size() - 1);
  set(layout.quantization, e.q2, theory::QuantizationAllanVariance(1.0, tau_min));
  set(layout.white, e.n2, theory::WhiteAllanVariance(1.0, tau_min));
  set(layout.bias_instability, e.b2, theory::BiasInstabilityPlateauAllanVariance(1.0));
  set(layout.random_walk, e.k2, theory::RandomWalkAllanVariance(1.0, data.m.back(), data.tau0_s));
  set(layout.rate_ramp, e.r2, theory::RateRampAllanVariance(1.0, tau_max));
  // GM correlation times from a quarter sample period (phi = e^-4: a front-end
  // term that colours the white noise over the first lags, e.g. an anti-alias
  // or decimation filter) to the record length.
  const double t_lo = kFrontEndMinSamples * data.tau0_s, t_hi = data.RecordLengthS();
  double gm_env = 0.0;
  for (int k = 0; k <= 24; ++k)
    gm_env = std::max(gm_env, GaussMarkovEnvelope(data, t_lo * std::pow(t_hi / t_lo, k / 24.0)));
  for (std::size_t i = 0; i < layout.sinusoid_amplitude.size(); ++i) {
    const double f0 = layout.sinusoid_freq_hz[i];
    const double env = MinOver(data, [&](std::size_t j) {
      const double unit = theory::SinusoidAllanVariance(1.0, f0, data.m[j], data.tau0_s);
      return unit > 1e-12 ? data.av[j] / unit : std::numeric_limits<double>::infinity();
    });
    set(layout.sinusoid_amplitude[i], env, 0.525);  // peak of (sin^2 x / x)^2
  }
  for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i) {
    set(layout.gm_sigma[i], gm_env, 0.381);  // peak AV of a GM: (0.6174 sigma)^2
    b.lower[layout.gm_time[i]] = std::log(t_lo);
    b.upper[layout.gm_time[i]] = std::log(t_hi);
  }
  return b;
}

NoiseModel TangentStart(const AllanFitData& data, const ModelSpec& spec, std::span<const double> gm_times_s) {
  const Envelopes e = TangentEnvelopes(data);
  // Half the envelope AV: several terms share the curve at their corners.
  auto half = [](double env_sq) { return Parameter{std::sqrt(0.5 * env_sq)}; };
  NoiseModel model;
  if (spec.quantization) model.quantization = half(e.q2);
  if (spec.white) model.white = half(e.n2);
  if (spec.bias_instability) model.bias_instability = half(e.b2);
  if (spec.random_walk) model.random_walk = half(e.k2);
  if (spec.rate_ramp) model.rate_ramp = half(e.r2);
  const double t_lo = kFrontEndMinSamples * data.tau0_s, t_hi = data.RecordLengthS();
  for (int i = 0; i < spec.gauss_markov_count; ++i) {
    double t = i < static_cast<int>(gm_times_s.size()) ? gm_times_s[i] : std::sqrt(t_lo * t_hi);
    t = std::clamp(t, 2.0 * t_lo, 0.7 * t_hi);
    model.gauss_markov.push_back(
        GaussMarkovTerm{Parameter{std::sqrt(0.5 * GaussMarkovEnvelope(data, t))}, Parameter{t}, true});
  }
  return model;
}

std::vector<NoiseModel> DefaultStarts(const AllanFitData& data, const ModelSpec& spec, int max_starts) {
  std::vector<NoiseModel> starts;
  const int g = spec.gauss_markov_count;
  if (g == 0) {
    starts.push_back(TangentStart(data, spec, {}));
    return starts;
  }
  const double t_lo = std::max(3.0 * data.tau0_s, Tau(data, 0));
  const double t_hi = std::min(data.RecordLengthS() / 3.0, 2.0 * Tau(data, data.m.size() - 1));
  const int grid = g == 1 ? std::max(2, max_starts) : (g == 2 ? 5 : 6);
  std::vector<double> times;
  for (int k = 0; k < grid; ++k) times.push_back(t_lo * std::pow(t_hi / t_lo, (k + 0.5) / grid));
  // All g-subsets of the grid, in lexicographic order, up to max_starts.
  std::vector<int> idx(g);
  for (int i = 0; i < g; ++i) idx[i] = i;
  while (static_cast<int>(starts.size()) < max_starts) {
    std::vector<double> t;
    for (int i : idx) t.push_back(times[i]);
    starts.push_back(TangentStart(data, spec, t));
    int pos = g - 1;
    while (pos >= 0 && idx[pos] == grid - g + pos) --pos;
    if (pos < 0) break;
    ++idx[pos];
    for (int i = pos + 1; i < g; ++i) idx[i] = idx[i - 1] + 1;
  }
  // Beside them, starts with one GM as a front-end term (T of half a sample
  // period, lag-1 correlation ~0.14) and the others on the grid.
  std::vector<double> t(static_cast<std::size_t>(g), kFrontEndStartSamples * data.tau0_s);
  for (int k = 0; k < (g == 1 ? 0 : grid); ++k) {
    for (int i = 1; i < g; ++i) t[static_cast<std::size_t>(i)] = times[static_cast<std::size_t>((k + i - 1) % grid)];
    starts.push_back(TangentStart(data, spec, t));
  }
  return starts;
}

std::vector<double> AllanResiduals(const AllanFitData& data, const ParameterLayout& layout,
                                   std::span<const double> log_params, const NoiseModel& weight_model, bool correlated,
                                   double discrepancy) {
  return WeightedResiduals(data, layout, log_params, ComputeWeighting(data, weight_model, correlated, discrepancy));
}

Expected<SpecFit> FitAllanSpec(const AllanFitData& data, const ModelSpec& spec, const std::vector<NoiseModel>& starts,
                               const AllanFitOptions& options) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  if (spec.ParameterCount() == 0) return UsageError("FitAllanSpec: the model spec names no term");
  if (starts.empty()) return UsageError("FitAllanSpec: no start model");
  const ParameterLayout layout = ParameterLayout::ForModel(starts.front());
  const ParameterBounds bounds = BoundsFor(layout, data);

  auto clamp_into_bounds = [&](std::vector<double>& p) {
    for (int i = 0; i < layout.size; ++i) {
      const double margin = std::min(0.05, 0.25 * (bounds.upper[i] - bounds.lower[i]));
      p[i] = std::clamp(p[i], bounds.lower[i] + margin, bounds.upper[i] - margin);
    }
  };

  // Stage 1: every start, a few passes; keep the lowest self-consistent objective.
  // First with the plain EDF weighting; only when the best of those shows a
  // model discrepancy are the starts run again with eps profiled at their later
  // passes (their first pass is always plain: eps at a crude start would pull
  // every start into the relative-error fit's basin), and the better profile
  // objective stands. Data from the model family never take the second round.
  std::vector<double> best;
  double best_objective = std::numeric_limits<double>::infinity();
  double best_eps = 0.0;
  int iterations = 0;
  for (const NoiseModel& start : starts)
    if (ModelSpec::Of(start) != spec) return UsageError("FitAllanSpec: a start model does not match the spec");
  auto run_starts = [&](bool with_discrepancy) {
    for (const NoiseModel& start : starts) {
      std::vector<double> p = layout.FromModel(start);
      clamp_into_bounds(p);
      double eps = 0.0;
      for (int pass = 0; pass < options.start_passes; ++pass) {
        if (pass > 0 && with_discrepancy) eps = ProfileDiscrepancy(data, layout, p, options.correlated);
        iterations += SolvePass(data, layout, bounds, p, options.max_iterations, options.correlated, eps).iterations;
      }
      if (options.estimate_discrepancy) eps = ProfileDiscrepancy(data, layout, p, options.correlated);
      const auto [chi2, log_det] = Objective(data, layout, p, options.correlated, eps);
      const double obj = chi2 + log_det;  // Gaussian -2 ln L up to a constant
      if (std::isfinite(obj) && obj < best_objective) best_objective = obj, best = p, best_eps = eps;
    }
  };
  run_starts(false);
  if (options.estimate_discrepancy && best_eps > 0.0) run_starts(true);
  if (best.empty()) return NumericalError("Allan fit of '" + spec.ToString() + "': no start gave a finite objective");

  // Stage 2: the remaining reweighting passes on the best start, the last one kept for the covariance.
  SpecFit fit;
  fit.spec = spec;
  fit.converged = true;
  std::vector<double> p = best;
  double eps = best_eps;
  const int remaining = std::max(1, options.reweight_passes - options.start_passes);
  ceres::Problem::Options problem_options;
  std::unique_ptr<ceres::Problem> last_problem;
  for (int pass = 0; pass < remaining; ++pass) {
    const bool last = pass + 1 == remaining;
    if (last) last_problem = std::make_unique<ceres::Problem>(problem_options);
    if (options.estimate_discrepancy) eps = ProfileDiscrepancy(data, layout, p, options.correlated);
    const PassResult r = SolvePass(data, layout, bounds, p, options.max_iterations, options.correlated, eps,
                                   last ? last_problem.get() : nullptr);
    iterations += r.iterations;
    if (last) {
      fit.converged = r.converged;
      fit.termination = r.termination;
      fit.message = r.message;
    }
  }
  fit.iterations = iterations;
  for (double v : p)
    if (!std::isfinite(v))
      return NumericalError("Allan fit of '" + spec.ToString() + "' produced a non-finite parameter");
  fit.log_params = p;
  // eps stays that of the last pass: the objective and the covariance belong to one weighting.
  fit.discrepancy = eps;
  {
    const NoiseModel at = layout.ToModel(p.data());
    double sum = 0.0;
    for (long long m : data.m) sum += 1.0 / (1.0 / ModelAllanEdf(at, m, data.tau0_s, data.samples) + 0.5 * eps * eps);
    fit.information_samples = std::min(sum, static_cast<double>(data.samples));
  }
  std::tie(fit.objective, fit.log_det) = Objective(data, layout, p, options.correlated, eps);
  fit.effective_points = data.EffectivePoints();
  if (!std::isfinite(fit.objective) || !std::isfinite(fit.log_det))
    return NumericalError("Allan fit of '" + spec.ToString() + "' produced a non-finite objective");
  for (int i = 0; i < layout.size; ++i) {
    if (p[i] - bounds.lower[i] < kBoundTolerance) fit.at_lower_bound.push_back(layout.Name(i));
    if (bounds.upper[i] - p[i] < kBoundTolerance) fit.at_upper_bound.push_back(layout.Name(i));
  }

  fit.model = layout.ToModel(p.data());
  if (options.compute_covariance) {
    ceres::Covariance::Options cov_options;
    cov_options.algorithm_type = ceres::DENSE_SVD;
    cov_options.null_space_rank = -1;  // drop directions below min_reciprocal_condition_number
    cov_options.num_threads = 1;
    ceres::Covariance covariance(cov_options);
    std::vector<std::pair<const double*, const double*>> blocks{{p.data(), p.data()}};
    if (covariance.Compute(blocks, last_problem.get())) {
      fit.log_covariance.assign(static_cast<std::size_t>(layout.size * layout.size), 0.0);
      covariance.GetCovarianceBlock(p.data(), p.data(), fit.log_covariance.data());
      bool finite = true;
      for (double c : fit.log_covariance) finite = finite && std::isfinite(c);
      if (!finite) fit.log_covariance.clear();
    } else {
      fit.message += "; covariance not computable (rank-deficient Jacobian)";
    }
    if (!fit.log_covariance.empty()) {
      // Delta method: sd(x) = x sd(log x).
      auto se = [&](int i) {
        return std::exp(p[i]) * std::sqrt(std::max(0.0, fit.log_covariance[i * layout.size + i]));
      };
      if (layout.quantization >= 0) fit.model.quantization->stderr_ = se(layout.quantization);
      if (layout.white >= 0) fit.model.white->stderr_ = se(layout.white);
      if (layout.bias_instability >= 0) fit.model.bias_instability->stderr_ = se(layout.bias_instability);
      for (std::size_t i = 0; i < layout.gm_sigma.size(); ++i) {
        fit.model.gauss_markov[i].sigma.stderr_ = se(layout.gm_sigma[i]);
        fit.model.gauss_markov[i].correlation_time_s.stderr_ = se(layout.gm_time[i]);
      }
      if (layout.random_walk >= 0) fit.model.random_walk->stderr_ = se(layout.random_walk);
      if (layout.rate_ramp >= 0) fit.model.rate_ramp->stderr_ = se(layout.rate_ramp);
      for (std::size_t i = 0; i < layout.sinusoid_amplitude.size(); ++i)
        fit.model.sinusoids[i].amplitude.stderr_ = se(layout.sinusoid_amplitude[i]);
    }
  }
  return fit;
}

}  // namespace sn
