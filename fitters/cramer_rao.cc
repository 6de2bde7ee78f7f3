#include "fitters/cramer_rao.h"

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "fitters/parameter_layout.h"
#include "lib/noise_theory.h"

namespace sn {
namespace {

constexpr int kMaxParams = 16;
using Jet = ceres::Jet<double, kMaxParams>;
// Fourier ordinates summed one by one; above, bins of this relative width.
constexpr long long kExactOrdinates = 4096;
constexpr double kBinWidth = 0.02;
// Lengths the advice searches, in samples.
constexpr double kMinSamples = 16.0;
constexpr double kMaxSamples = 1e13;
// Eigenvalues of the information below this fraction of the largest are
// treated as this fraction: a direction the record does not inform gets a huge
// bound (not determined), never an infinity or a NaN.
constexpr double kConditionFloor = 1e-15;

double Nan() { return std::numeric_limits<double>::quiet_NaN(); }

struct Layout {
  ParameterLayout layout;
  std::vector<double> log_p;  // the model's log-values (the ramp's is unused)
  std::vector<int> spectral;  // layout indices that enter the PSD
};

Expected<Layout> LayoutOf(const NoiseModel& model) {
  if (!model.HasAnyNoiseTerm()) return UsageError("the model has no noise term to bound");
  Layout out{ParameterLayout::ForModel(model), {}, {}};
  if (out.layout.size > kMaxParams) return UsageError("the model has too many parameters to bound");
  NoiseModel positive = model;
  if (positive.rate_ramp) {
    if (!(positive.rate_ramp->value != 0.0) || !std::isfinite(positive.rate_ramp->value))
      return UsageError("rate ramp R = 0 has no relative bound");
    positive.rate_ramp->value = std::abs(positive.rate_ramp->value);
  }
  out.log_p = out.layout.FromModel(positive);
  for (double v : out.log_p)
    if (!std::isfinite(v)) return UsageError("every model value must be finite and > 0 to bound it");
  for (int i = 0; i < out.layout.size; ++i) {
    const bool tone = std::find(out.layout.sinusoid_amplitude.begin(), out.layout.sinusoid_amplitude.end(), i) !=
                      out.layout.sinusoid_amplitude.end();
    if (i != out.layout.rate_ramp && !tone) out.spectral.push_back(i);
  }
  return out;
}

// The Whittle information of one contiguous piece of n samples, over the
// spectral parameters (see the header).
void AddSegmentInformation(const Layout& l, double fs, long long n, Eigen::MatrixXd& info) {
  const int p = static_cast<int>(l.spectral.size());
  if (p == 0 || n < 3) return;
  std::vector<Jet> x(static_cast<std::size_t>(l.layout.size));
  for (int i = 0; i < l.layout.size; ++i) x[i] = Jet(l.log_p[i]);
  for (int k = 0; k < p; ++k) x[l.spectral[k]].v[k] = 1.0;
  const double tau0 = 1.0 / fs;
  const double df = fs / static_cast<double>(n);
  Eigen::VectorXd g(p);
  auto add = [&](double f, double weight) {
    const Jet s = LayoutPsd(l.layout, x.data(), f, tau0);
    for (int k = 0; k < p; ++k) g[k] = s.v[k] / s.a;
    info.selfadjointView<Eigen::Lower>().rankUpdate(g, weight);
  };
  const long long half = n / 2;
  const long long last = n % 2 == 0 ? half - 1 : half;  // strictly below Nyquist
  const long long exact = std::min(last, kExactOrdinates);
  for (long long j = 1; j <= exact; ++j) add(static_cast<double>(j) * df, 1.0);
  for (long long a = exact + 1; a <= last;) {
    const long long b = std::min(last + 1, std::max(a + 1, static_cast<long long>(std::ceil(a * (1.0 + kBinWidth)))));
    add(0.5 * static_cast<double>(a + b - 1) * df, static_cast<double>(b - a));
    a = b;
  }
  if (n % 2 == 0) add(0.5 * fs, 0.5);
}

Eigen::MatrixXd Inverse(Eigen::MatrixXd info) {
  info.triangularView<Eigen::StrictlyUpper>() = info.transpose().triangularView<Eigen::StrictlyUpper>();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(info);
  Eigen::VectorXd lambda = eig.eigenvalues();
  const double floor = std::max(lambda.maxCoeff(), 1e-300) * kConditionFloor;
  for (Eigen::Index i = 0; i < lambda.size(); ++i) lambda[i] = 1.0 / std::max(lambda[i], floor);
  return eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
}

// Relative bounds in the layout order, and the spectral block's covariance.
std::vector<double> Relative(const Layout& l, const NoiseModel& model, const RecordShape& shape,
                             Eigen::MatrixXd* covariance) {
  const int p = static_cast<int>(l.spectral.size());
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(p, p);
  for (long long n : shape.segments) AddSegmentInformation(l, shape.sample_rate_hz, n, info);
  std::vector<double> rel(static_cast<std::size_t>(l.layout.size), Nan());
  Eigen::MatrixXd cov = p > 0 ? Inverse(info) : Eigen::MatrixXd();
  for (int k = 0; k < p; ++k) rel[l.spectral[k]] = std::sqrt(std::max(cov(k, k), 0.0));
  const double tau0 = 1.0 / shape.sample_rate_hz;
  const double length = shape.length_s();
  // A tone's amplitude: var(A) = G(f0) / L, G the broadband one-sided PSD.
  for (std::size_t i = 0; i < l.layout.sinusoid_amplitude.size(); ++i) {
    const double g = theory::ModelPsd(model, model.sinusoids[i].frequency_hz, tau0);
    rel[l.layout.sinusoid_amplitude[i]] = std::sqrt(g / length) / model.sinusoids[i].amplitude.value;
  }
  if (l.layout.rate_ramp >= 0)
    rel[l.layout.rate_ramp] = RateRampBound(model, shape.sample_rate_hz, length) / std::abs(model.rate_ramp->value);
  if (covariance) *covariance = std::move(cov);
  return rel;
}

std::string Symbol(const ParameterLayout& l, int index) {
  if (index == l.quantization) return "Q";
  if (index == l.white) return "N";
  if (index == l.bias_instability) return "B";
  if (index == l.random_walk) return "K";
  if (index == l.rate_ramp) return "R";
  for (std::size_t i = 0; i < l.gm_sigma.size(); ++i) {
    if (index == l.gm_sigma[i]) return "sigma" + std::to_string(i + 1);
    if (index == l.gm_time[i]) return "T" + std::to_string(i + 1);
  }
  for (std::size_t i = 0; i < l.sinusoid_amplitude.size(); ++i)
    if (index == l.sinusoid_amplitude[i]) return "A" + std::to_string(i + 1);
  return "p" + std::to_string(index);
}

double RelativeAt(const Layout& l, const NoiseModel& model, double fs, double samples, int index) {
  const RecordShape shape = RecordShape::Contiguous(fs, static_cast<long long>(samples));
  return Relative(l, model, shape, nullptr)[static_cast<std::size_t>(index)];
}

double LengthFor(const Layout& l, const NoiseModel& model, double fs, int index, double target) {
  double lo = std::log(kMinSamples), hi = std::log(kMaxSamples);
  if (RelativeAt(l, model, fs, kMaxSamples, index) > target) return Nan();
  if (RelativeAt(l, model, fs, kMinSamples, index) <= target) return kMinSamples / fs;
  // The bound falls with the length: bisection in ln n to 1e-6 relative.
  for (int it = 0; it < 26; ++it) {
    const double mid = 0.5 * (lo + hi);
    (RelativeAt(l, model, fs, std::exp(mid), index) > target ? lo : hi) = mid;
  }
  return std::exp(hi) / fs;
}

}  // namespace

double RateRampBound(const NoiseModel& model, double sample_rate_hz, double length) {
  // A line's slope in white noise of two-sided level n0^2 (12 n0^2 / L^3) and
  // in a random walk (K^2 / L); bias instability as the random walk of its
  // plateau at tau = L: K_eq^2 L / 3 = (2 ln 2 / pi) B^2.
  const double tau0 = 1.0 / sample_rate_hz;
  double n0 = model.white ? model.white->value * model.white->value : 0.0;
  for (const GaussMarkovTerm& gm : model.gauss_markov) n0 += WhiteEquivalentSquared(gm, tau0);
  double k2 = model.random_walk ? model.random_walk->value * model.random_walk->value : 0.0;
  if (model.bias_instability)
    k2 += 3.0 * (2.0 * std::numbers::ln2 / std::numbers::pi) * model.bias_instability->value *
          model.bias_instability->value / length;
  return std::sqrt(12.0 * n0 / (length * length * length) + k2 / length);
}

long long RecordShape::samples() const {
  long long n = 0;
  for (long long s : segments) n += s;
  return n;
}

double RecordShape::length_s() const { return static_cast<double>(samples()) / sample_rate_hz; }

Status RecordShape::Validate() const {
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) return UsageError("sample rate must be > 0");
  if (segments.empty()) return UsageError("the record has no segment");
  for (long long s : segments)
    if (s < 16) return UsageError("every segment of the record needs at least 16 samples");
  return {};
}

const ParameterBound* PrecisionSummary::Find(const std::string& name) const {
  for (const ParameterBound& b : parameters)
    if (b.name == name) return &b;
  return nullptr;
}

Expected<std::vector<double>> RelativeBounds(const NoiseModel& model, const RecordShape& shape) {
  if (auto ok = shape.Validate(); !ok) return std::unexpected(ok.error());
  auto l = LayoutOf(model);
  if (!l) return std::unexpected(l.error());
  return Relative(*l, model, shape, nullptr);
}

Expected<double> LengthForRelativeBound(const NoiseModel& model, double sample_rate_hz, int index, double target) {
  if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz)) return UsageError("sample rate must be > 0");
  if (!(target > 0.0) || !std::isfinite(target)) return UsageError("target precision must be > 0");
  auto l = LayoutOf(model);
  if (!l) return std::unexpected(l.error());
  if (index < 0 || index >= l->layout.size) return UsageError("no such parameter");
  return LengthFor(*l, model, sample_rate_hz, index, target);
}

Expected<PrecisionSummary> CramerRaoBounds(const NoiseModel& model, const RecordShape& shape) {
  if (auto ok = shape.Validate(); !ok) return std::unexpected(ok.error());
  auto l = LayoutOf(model);
  if (!l) return std::unexpected(l.error());
  PrecisionSummary out;
  out.record_length_s = shape.length_s();
  out.sample_rate_hz = shape.sample_rate_hz;
  out.samples = shape.samples();
  out.segments = static_cast<int>(shape.segments.size());
  out.method = "whittle-differenced";
  const std::vector<double> rel = Relative(*l, model, shape, &out.log_covariance);
  for (int i = 0; i < l->layout.size; ++i) {
    ParameterBound b;
    b.name = l->layout.Name(i);
    b.symbol = Symbol(l->layout, i);
    b.value = i == l->layout.rate_ramp ? model.rate_ramp->value : std::exp(l->log_p[i]);
    b.crb = rel[i] * std::abs(b.value);
    b.length_for_advised_s = LengthFor(*l, model, shape.sample_rate_hz, i, kAdvisedRelativeBound);
    out.parameters.push_back(std::move(b));
  }
  return out;
}

std::string FormatLength(double s) {
  char buf[64];
  if (!std::isfinite(s)) return "an unbounded length";
  if (s < 120.0)
    std::snprintf(buf, sizeof buf, "%.3g s", s);
  else if (s < 7200.0)
    std::snprintf(buf, sizeof buf, "%.3g min", s / 60.0);
  else if (s < 3.0 * 86400.0)
    std::snprintf(buf, sizeof buf, "%.3g h", s / 3600.0);
  else
    std::snprintf(buf, sizeof buf, "%.3g d", s / 86400.0);
  return buf;
}

std::string DescribeBound(const ParameterBound& b) {
  const double r = 100.0 * b.relative();
  char buf[64];
  std::snprintf(buf, sizeof buf, r >= 10.0 ? "+/-%.0f %% at 1 sigma" : "+/-%.2g %% at 1 sigma", r);
  std::string out = buf;
  if (!b.determined()) out += ", not determined by this record";
  if (b.relative() > kAdvisedRelativeBound) {
    out += "; +/-" + std::to_string(static_cast<int>(std::lround(100.0 * kAdvisedRelativeBound))) + " % ";
    out += std::isfinite(b.length_for_advised_s) ? "needs " + FormatLength(b.length_for_advised_s)
                                                 : "is out of reach of any record length";
  }
  return out;
}

void ApplyBounds(const PrecisionSummary& summary, NoiseModel& model) {
  const ParameterLayout layout = ParameterLayout::ForModel(model);
  if (static_cast<int>(summary.parameters.size()) != layout.size) return;
  for (int i = 0; i < layout.size; ++i)
    if (Parameter* p = layout.At(model, i)) p->crb = summary.parameters[static_cast<std::size_t>(i)].crb;
}

}  // namespace sn
