#include "fitters/psd_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "fitters/solver_interrupt.h"
#include "lib/message_text.h"

namespace sn {
namespace {

struct PsdCostFunctor {
  ParameterLayout layout;
  double tau0_s = 0.0;
  std::vector<double> f, g_hat, scale;
  template <typename T>
  bool operator()(T const* const* parameters, T* residuals) const {
    for (std::size_t b = 0; b < f.size(); ++b)
      residuals[b] = (g_hat[b] - LayoutPsd(layout, parameters[0], f[b], tau0_s)) * scale[b];
    return true;
  }
};

std::vector<double> Scales(const PsdFitData& d, const ParameterLayout& layout, const std::vector<double>& p) {
  std::vector<double> s(d.freq_hz.size());
  for (std::size_t b = 0; b < s.size(); ++b) {
    double sd = LayoutPsd(layout, p.data(), d.freq_hz[b], d.tau0_s) * std::sqrt(2.0 / d.edf[b]);
    if (!(sd > 0.0) || !std::isfinite(sd)) sd = d.density[b];
    s[b] = 1.0 / sd;
  }
  return s;
}

}  // namespace

Expected<PsdFitData> PreparePsdFitData(const PsdEstimate& psd) {
  if (!(psd.sample_rate_hz > 0.0))
    return InputError("PsdEstimate::sample_rate_hz = " + FormatNumber(psd.sample_rate_hz) + "; required > 0");
  if (psd.binned_freq_hz.size() != psd.binned_density.size())
    return InputError("PsdEstimate: binned_freq_hz has " + std::to_string(psd.binned_freq_hz.size()) +
                      " entries but binned_density has " + std::to_string(psd.binned_density.size()));
  PsdFitData d;
  d.tau0_s = 1.0 / psd.sample_rate_hz;
  const double resolution =
      psd.segment_samples > 0 ? psd.sample_rate_hz / static_cast<double>(psd.segment_samples) : 0.0;
  for (std::size_t b = 0; b < psd.binned_freq_hz.size(); ++b) {
    const double f = psd.binned_freq_hz[b], g = psd.binned_density[b];
    if (!(f >= 3.0 * resolution) || !(f > 0.0) || f > 0.5 * psd.sample_rate_hz || !(g > 0.0) || !std::isfinite(g))
      continue;
    double edf = b < psd.binned_edf.size() ? psd.binned_edf[b] : 0.0;
    if (!(edf > 0.0) || !std::isfinite(edf)) {
      const double count = b < psd.binned_count.size() ? static_cast<double>(psd.binned_count[b]) : 1.0;
      edf = 2.0 * std::max(1.0, count) * std::max<double>(1.0, static_cast<double>(psd.segments_averaged));
    }
    d.freq_hz.push_back(f);
    d.density.push_back(g);
    d.edf.push_back(edf);
  }
  if (d.freq_hz.size() < 3)
    return InputError("PsdEstimate has " + std::to_string(d.freq_hz.size()) +
                      " usable bins (positive, above 3 resolutions); the PSD fit needs at least 3");
  return d;
}

Expected<SpecFit> FitPsdSpec(const PsdFitData& data, const ModelSpec& spec_in, const NoiseModel& start_in,
                             const AllanFitOptions& options) {
  if (Status s = options.Validate(); !s) return std::unexpected(s.error());
  ModelSpec spec = spec_in;
  spec.rate_ramp = false;
  if (spec.ParameterCount() == 0) return UsageError("FitPsdSpec: no term with a PSD in '" + spec_in.ToString() + "'");
  NoiseModel start = start_in;
  start.rate_ramp.reset();
  if (ModelSpec::Of(start) != spec) return UsageError("FitPsdSpec: the start model does not match the spec");
  const ParameterLayout layout = ParameterLayout::For(spec);
  std::vector<double> p = layout.FromModel(start);
  // Bounds: +/- 7 e-folds around the start (the Allan fit), T within [2 tau0, 1/(2 pi f_min) * 100].
  std::vector<double> lo(p), hi(p);
  for (int i = 0; i < layout.size; ++i) lo[i] -= 7.0, hi[i] += 7.0;
  for (int idx : layout.gm_time) lo[idx] = std::max(lo[idx], std::log(2.0 * data.tau0_s));

  SpecFit fit;
  fit.spec = spec;
  std::unique_ptr<ceres::Problem> problem;
  for (int pass = 0; pass < options.reweight_passes; ++pass) {
    problem = std::make_unique<ceres::Problem>();
    auto functor = std::make_unique<PsdCostFunctor>();
    functor->layout = layout;
    functor->tau0_s = data.tau0_s;
    functor->f = data.freq_hz;
    functor->g_hat = data.density;
    functor->scale = Scales(data, layout, p);
    auto* cost = new ceres::DynamicAutoDiffCostFunction<PsdCostFunctor, 4>(functor.release());
    cost->AddParameterBlock(layout.size);
    cost->SetNumResiduals(static_cast<int>(data.freq_hz.size()));
    problem->AddResidualBlock(cost, nullptr, p.data());
    for (int i = 0; i < layout.size; ++i) {
      problem->SetParameterLowerBound(p.data(), i, lo[i]);
      problem->SetParameterUpperBound(p.data(), i, hi[i]);
    }
    ceres::Solver::Options o;
    o.linear_solver_type = ceres::DENSE_QR;
    o.logging_type = ceres::SILENT;
    o.max_num_iterations = options.max_iterations;
    o.function_tolerance = 1e-12;
    o.parameter_tolerance = 1e-10;
    o.num_threads = 1;
    SolverInterrupt stop;
    o.callbacks.push_back(&stop);
    ceres::Solver::Summary summary;
    ceres::Solve(o, problem.get(), &summary);
    ThrowIfInterrupted();
    fit.iterations += static_cast<int>(summary.iterations.size());
    fit.converged = summary.termination_type == ceres::CONVERGENCE;
    fit.termination = ceres::TerminationTypeToString(summary.termination_type);
    fit.message = summary.message;
  }
  for (double v : p)
    if (!std::isfinite(v))
      return NumericalError("PSD fit of '" + spec.ToString() + "' produced a non-finite parameter");
  fit.log_params = p;
  const std::vector<double> s = Scales(data, layout, p);
  for (std::size_t b = 0; b < data.freq_hz.size(); ++b) {
    const double r = (data.density[b] - LayoutPsd(layout, p.data(), data.freq_hz[b], data.tau0_s)) * s[b];
    fit.objective += r * r;
  }
  fit.effective_points = static_cast<double>(data.freq_hz.size());
  for (int i = 0; i < layout.size; ++i) {
    if (p[i] - lo[i] < 1e-3) fit.at_lower_bound.push_back(layout.Name(i));
    if (hi[i] - p[i] < 1e-3) fit.at_upper_bound.push_back(layout.Name(i));
  }
  fit.model = layout.ToModel(p.data());
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  co.num_threads = 1;
  ceres::Covariance cov(co);
  std::vector<std::pair<const double*, const double*>> blocks{{p.data(), p.data()}};
  if (cov.Compute(blocks, problem.get())) {
    fit.log_covariance.assign(static_cast<std::size_t>(layout.size * layout.size), 0.0);
    cov.GetCovarianceBlock(p.data(), p.data(), fit.log_covariance.data());
    for (double c : fit.log_covariance)
      if (!std::isfinite(c)) {
        fit.log_covariance.clear();
        break;
      }
  }
  return fit;
}

PsdFitAgreement CompareFits(const SpecFit& allan, const SpecFit& psd, double threshold_z, double lowest_freq_hz) {
  PsdFitAgreement out;
  out.performed = true;
  out.threshold_z = threshold_z;
  out.model = psd.model;
  out.termination = psd.termination;
  const ParameterLayout la = ParameterLayout::For(allan.spec);
  const ParameterLayout lp = ParameterLayout::For(psd.spec);
  std::vector<std::string> bad, hidden;
  // GMs the PSD cannot resolve (by the Allan fit's T): their K_eq is compared instead.
  std::vector<bool> gm_hidden(lp.gm_time.size(), false);
  for (std::size_t g = 0; g < lp.gm_time.size() && g < la.gm_time.size(); ++g) {
    const double corner = 1.0 / (2.0 * 3.14159265358979323846 * std::exp(allan.log_params[la.gm_time[g]]));
    gm_hidden[g] = lowest_freq_hz > 0.0 && corner < 0.5 * lowest_freq_hz;
  }
  auto hidden_gm_of = [&](int index) {
    for (std::size_t g = 0; g < lp.gm_time.size(); ++g)
      if (gm_hidden[g] && (index == lp.gm_time[g] || index == lp.gm_sigma[g])) return true;
    return false;
  };
  // A bound reached by an unresolved GM's sigma or T says nothing about the fit.
  out.usable = psd.converged;
  for (const auto* names : {&psd.at_lower_bound, &psd.at_upper_bound})
    for (const std::string& n : *names) {
      bool of_hidden = false;
      for (int i = 0; i < lp.size; ++i) of_hidden = of_hidden || (lp.Name(i) == n && hidden_gm_of(i));
      if (!of_hidden) out.usable = false;
    }
  for (int i = 0; i < lp.size; ++i) {
    const std::string name = lp.Name(i);
    int j = -1;
    for (int k = 0; k < la.size; ++k)
      if (la.Name(k) == name) j = k;
    if (j < 0) continue;
    ParameterAgreement a;
    a.name = name;
    a.allan = std::exp(allan.log_params[j]);
    a.psd = std::exp(psd.log_params[i]);
    const double va = allan.log_covariance.empty() ? 0.0 : allan.log_covariance[j * la.size + j];
    const double vp = psd.log_covariance.empty() ? 0.0 : psd.log_covariance[i * lp.size + i];
    if (va + vp > 0.0) a.z = (allan.log_params[j] - psd.log_params[i]) / std::sqrt(va + vp);
    a.agree = std::abs(a.z) <= threshold_z;
    if (hidden_gm_of(i)) {
      a.identifiable = false;
      a.agree = true;
    } else if (!a.agree) {
      bad.push_back(name);
    }
    out.parameters.push_back(a);
  }
  for (std::size_t g = 0; g < gm_hidden.size(); ++g) {
    if (!gm_hidden[g]) continue;
    // ln K_eq = ln sigma - ln T / 2 (+ const): its variance from each fit's log covariance.
    auto keq = [](const SpecFit& f, const ParameterLayout& l, std::size_t k, double& var) {
      const int s = l.gm_sigma[k], t = l.gm_time[k], P = l.size;
      var = f.log_covariance.empty()
                ? 0.0
                : f.log_covariance[s * P + s] + 0.25 * f.log_covariance[t * P + t] - f.log_covariance[s * P + t];
      return f.log_params[s] - 0.5 * f.log_params[t];
    };
    double va = 0.0, vp = 0.0;
    const double ka = keq(allan, la, g, va), kp = keq(psd, lp, g, vp);
    ParameterAgreement a;
    a.name = "gauss_markov[" + std::to_string(g) + "].random_walk_equivalent";
    a.allan = std::exp(ka) * std::sqrt(2.0);
    a.psd = std::exp(kp) * std::sqrt(2.0);
    if (va + vp > 0.0) a.z = (ka - kp) / std::sqrt(va + vp);
    a.agree = std::abs(a.z) <= threshold_z;
    if (!a.agree) bad.push_back(a.name);
    hidden.push_back("gauss_markov[" + std::to_string(g) + "]");
    out.parameters.push_back(a);
  }
  out.agree = bad.empty();
  if (!out.usable) {
    out.summary = "PSD fit not usable (" + psd.termination + "); no comparison";
  } else if (out.agree) {
    out.summary = "Allan and PSD fits agree within " + FormatNumber(threshold_z) + " sigma";
  } else {
    out.summary = "Allan and PSD fits disagree beyond " + FormatNumber(threshold_z) + " sigma in";
    for (const auto& b : bad) out.summary += " " + b;
    out.summary += ": usually a missing term or a record too short for that term";
  }
  for (const std::string& h : hidden)
    out.summary += "; " + h +
                   ": sigma and T not identifiable from the PSD at this segment length (its corner "
                   "1/(2 pi T) lies below the lowest PSD frequency " +
                   FormatNumber(lowest_freq_hz) + " Hz); the PSD determines K_eq = sigma sqrt(2/T), compared instead";
  return out;
}

}  // namespace sn
