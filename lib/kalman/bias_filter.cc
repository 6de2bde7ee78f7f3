#include "lib/kalman/bias_filter.h"

#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace sn {
namespace {

constexpr int kM = kMaxBiasStates;

// The model in the form the recursion uses: diagonal Phi (phi), diagonal Qd,
// 0/1 H, and the one off-diagonal Phi entry of a rate ramp (c' = c + dt s).
struct Compact {
  int n = 0;
  std::array<double, kM> phi{};
  std::array<double, kM> qd{};
  std::array<double, kM> h{};
  double r = 0.0;
  int ramp_c = -1;
  int ramp_s = -1;
  double ramp_dt = 0.0;
};

Expected<Compact> Compress(const KalmanBiasModel& m) {
  Compact c;
  c.n = m.size();
  if (c.n < 1 || c.n > kM)
    return InputError("bias filter: " + std::to_string(c.n) + " states; supported 1.." + std::to_string(kM));
  if (!m.Phi.allFinite() || !m.Qd.allFinite() || !m.P0.allFinite() || !std::isfinite(m.r) || !(m.r > 0.0))
    return InputError("bias filter: the model has non-finite matrices or R <= 0");
  for (int i = 0; i < c.n; ++i) {
    c.phi[static_cast<std::size_t>(i)] = m.Phi(i, i);
    c.qd[static_cast<std::size_t>(i)] = m.Qd(i, i);
    c.h[static_cast<std::size_t>(i)] = m.H(i);
    for (int j = 0; j < c.n; ++j) {
      if (i == j) continue;
      if (m.Qd(i, j) != 0.0) return InputError("bias filter: non-diagonal Qd is not supported");
      if (m.Phi(i, j) != 0.0) {
        if (c.ramp_c >= 0) return InputError("bias filter: more than one off-diagonal Phi entry");
        c.ramp_c = i;
        c.ramp_s = j;
        c.ramp_dt = m.Phi(i, j);
      }
    }
  }
  c.r = m.r;
  return c;
}

struct GenericState {
  std::array<double, kM> x{};
  std::array<double, kM * kM> p{};  // row-major P
};

// One covariance predict step (O(n^2)); the state predict is separate because
// the smoother's recomputation needs only the covariance.
inline void PredictCovariance(const Compact& c, double* p) {
  const int n = c.n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      p[i * kM + j] *= c.phi[static_cast<std::size_t>(i)] * c.phi[static_cast<std::size_t>(j)];
  if (c.ramp_c >= 0) {  // P <- T P T^T, T = I + dt e_c e_s^T
    for (int j = 0; j < n; ++j) p[c.ramp_c * kM + j] += c.ramp_dt * p[c.ramp_s * kM + j];
    for (int i = 0; i < n; ++i) p[i * kM + c.ramp_c] += c.ramp_dt * p[i * kM + c.ramp_s];
  }
  for (int i = 0; i < n; ++i) p[i * kM + i] += c.qd[static_cast<std::size_t>(i)];
}

inline void PredictState(const Compact& c, double* x) {
  if (c.ramp_c >= 0) x[c.ramp_c] += c.ramp_dt * x[c.ramp_s];
  for (int i = 0; i < c.n; ++i) x[i] *= c.phi[static_cast<std::size_t>(i)];
}

// Covariance update; writes P- H^T into ph and returns S.
inline double UpdateCovariance(const Compact& c, double* p, double* ph) {
  const int n = c.n;
  double s = c.r;
  for (int i = 0; i < n; ++i) {
    double acc = 0.0;
    for (int j = 0; j < n; ++j) acc += p[i * kM + j] * c.h[static_cast<std::size_t>(j)];
    ph[i] = acc;
    s += c.h[static_cast<std::size_t>(i)] * acc;
  }
  const double inv_s = 1.0 / s;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) p[i * kM + j] -= (ph[i] * ph[j]) * inv_s;
  return s;
}

inline double Measure(const Compact& c, const double* x) {
  double b = 0.0;
  for (int i = 0; i < c.n; ++i) b += c.h[static_cast<std::size_t>(i)] * x[i];
  return b;
}

Status CheckSizes(std::size_t n, const BiasFilterOutputs& o) {
  auto bad = [n](std::span<double> s) { return !s.empty() && s.size() != n; };
  if (bad(o.bias) || bad(o.corrected) || bad(o.normalized_innovation) || bad(o.bias_variance))
    return UsageError("bias filter: an output buffer's size differs from the input's (" + std::to_string(n) + ")");
  return {};
}

Status FirstNonFinite(std::span<const double> y, long long offset) {
  for (std::size_t k = 0; k < y.size(); ++k)
    if (!std::isfinite(y[k]))
      return InputError("bias filter: sample " + std::to_string(offset + static_cast<long long>(k)) + " is not finite");
  return InputError("bias filter: the state became non-finite (overflow)");
}

}  // namespace

struct BiasFilter::Impl {
  Compact c;
  GenericState st;
  long long samples = 0;
  double last_gain = 0.0;
  double last_s = 0.0;
  bool steady = false;  // one-state model at its constant gain
  double steady_k = 0.0;
  double steady_p = 0.0;  // P+ at the fixed point
  double steady_s = 0.0;
  double prev_pm = -1.0;                 // P- of the previous sample (one-state fixed-point test)
  std::array<double, kM> steady_gain{};  // generic path: the last gain, then the fixed one
  int stable_steps = 0;                  // generic path: samples with an unchanged gain
  // Augmented path (a diffuse constant bias profiled out, see ProcessAugmented):
  bool augmented = false;
  int constant_index = -1;         // the constant's index in the model's state vector
  std::array<double, kM> x_one{};  // the z-filter run on the constant sequence 1
  double info = 0.0;               // Lambda_k = 1/D + sum g^2/S: the constant's information
  double inv_info = 0.0;           // 1 / Lambda_k
  double info_y = 0.0;             // sum g e / S
  double c_hat = 0.0;              // c_k = info_y / Lambda_k
  double one_residual = 1.0;       // 1 - H z+_k(1)

  void ProcessOne(std::span<const double> y, const BiasFilterOutputs& o);
  void ProcessAugmented(std::span<const double> y, const BiasFilterOutputs& o);
  void ProcessTwo(std::span<const double> y, const BiasFilterOutputs& o);
  void ProcessGeneric(std::span<const double> y, const BiasFilterOutputs& o);
};

// One state: scalar recursion, then the constant-gain loop once P- is at its
// floating-point fixed point (|P-_k - P-_{k-1}| <= 2 ulp).
void BiasFilter::Impl::ProcessOne(std::span<const double> y, const BiasFilterOutputs& o) {
  const double phi = c.phi[0], qd = c.qd[0], r = c.r;
  double x = st.x[0], p = st.p[0];
  double* ob = o.bias.empty() ? nullptr : o.bias.data();
  double* oc = o.corrected.empty() ? nullptr : o.corrected.data();
  double* on = o.normalized_innovation.empty() ? nullptr : o.normalized_innovation.data();
  double* ov = o.bias_variance.empty() ? nullptr : o.bias_variance.data();
  const std::size_t n = y.size();
  std::size_t k = 0;
  double s = last_s, kk = last_gain;
  for (; k < n && !steady; ++k) {
    const double xm = phi * x;
    const double pm = phi * phi * p + qd;
    s = pm + r;
    kk = pm / s;
    const double nu = y[k] - xm;
    x = xm + kk * nu;
    p = pm * (r / s);  // (1 - K) P- without cancellation
    if (ob) ob[k] = x;
    if (oc) oc[k] = y[k] - x;
    if (on) on[k] = nu / std::sqrt(s);
    if (ov) ov[k] = p;
    if (std::abs(pm - prev_pm) <= 2.0 * std::numeric_limits<double>::epsilon() * pm) {
      steady = true;
      steady_k = kk;
      steady_p = p;
      steady_s = s;
    }
    prev_pm = pm;
  }
  if (steady && k < n) {
    const double gain = steady_k;
    const double inv_sqrt_s = 1.0 / std::sqrt(steady_s);
    const double pv = steady_p;
    // Four loop variants so the hot loop has no per-sample branches for the
    // common output sets.
    if (ob && oc && on) {
      for (; k < n; ++k) {
        const double xm = phi * x;
        const double nu = y[k] - xm;
        x = xm + gain * nu;
        ob[k] = x;
        oc[k] = y[k] - x;
        on[k] = nu * inv_sqrt_s;
        if (ov) ov[k] = pv;
      }
    } else if (!ob && !oc && !on && !ov) {
      for (; k < n; ++k) x = phi * x + gain * (y[k] - phi * x);
    } else {
      for (; k < n; ++k) {
        const double xm = phi * x;
        const double nu = y[k] - xm;
        x = xm + gain * nu;
        if (ob) ob[k] = x;
        if (oc) oc[k] = y[k] - x;
        if (on) on[k] = nu * inv_sqrt_s;
        if (ov) ov[k] = pv;
      }
    }
    p = steady_p;
    s = steady_s;
    kk = steady_k;
  }
  st.x[0] = x;
  st.p[0] = p;
  last_gain = kk;
  last_s = s;
}

// Two states (state 0 with phi0, state 1 with phi1, both measured): unrolled.
void BiasFilter::Impl::ProcessTwo(std::span<const double> y, const BiasFilterOutputs& o) {
  const double f0 = c.phi[0], f1 = c.phi[1], q0 = c.qd[0], q1 = c.qd[1], r = c.r;
  double x0 = st.x[0], x1 = st.x[1];
  double p00 = st.p[0], p01 = st.p[1], p11 = st.p[kM + 1];
  double s = last_s, hk = last_gain;
  double* ob = o.bias.empty() ? nullptr : o.bias.data();
  double* oc = o.corrected.empty() ? nullptr : o.corrected.data();
  double* on = o.normalized_innovation.empty() ? nullptr : o.normalized_innovation.data();
  double* ov = o.bias_variance.empty() ? nullptr : o.bias_variance.data();
  for (std::size_t k = 0; k < y.size(); ++k) {
    const double xm0 = f0 * x0, xm1 = f1 * x1;
    const double m00 = f0 * f0 * p00 + q0, m01 = f0 * f1 * p01, m11 = f1 * f1 * p11 + q1;
    const double ph0 = m00 + m01, ph1 = m01 + m11;
    s = ph0 + ph1 + r;
    const double inv_s = 1.0 / s;
    const double k0 = ph0 * inv_s, k1 = ph1 * inv_s;
    const double nu = y[k] - (xm0 + xm1);
    x0 = xm0 + k0 * nu;
    x1 = xm1 + k1 * nu;
    p00 = m00 - ph0 * k0;
    p01 = m01 - ph0 * k1;
    p11 = m11 - ph1 * k1;
    hk = k0 + k1;
    const double b = x0 + x1;
    if (ob) ob[k] = b;
    if (oc) oc[k] = y[k] - b;
    if (on) on[k] = nu * std::sqrt(inv_s);
    if (ov) ov[k] = p00 + 2.0 * p01 + p11;
  }
  st.x[0] = x0;
  st.x[1] = x1;
  st.p[0] = p00;
  st.p[1] = st.p[kM] = p01;
  st.p[kM + 1] = p11;
  last_gain = hk;
  last_s = s;
}

// Any number of states: the full recursion until the gain vector stops changing
// (relative change <= 1e-14 for 3 samples: the Riccati recursion at its fixed
// point), then the constant-gain filter, O(states) per sample instead of
// O(states^2). A model with a diffuse constant (or ramp) state never gets there
// (its gain keeps falling as 1/k) and runs the full recursion throughout.
void BiasFilter::Impl::ProcessGeneric(std::span<const double> y, const BiasFilterOutputs& o) {
  const int n = c.n;
  std::array<double, kM> ph{};
  double* x = st.x.data();
  double* p = st.p.data();
  std::size_t k = 0;
  for (; k < y.size() && !steady; ++k) {
    PredictState(c, x);
    PredictCovariance(c, p);
    const double nu = y[k] - Measure(c, x);
    const double s = UpdateCovariance(c, p, ph.data());
    double hk = 0.0, change = 0.0, scale = 0.0;
    for (int i = 0; i < n; ++i) {
      const double gain = ph[static_cast<std::size_t>(i)] / s;
      x[i] += gain * nu;
      hk += c.h[static_cast<std::size_t>(i)] * gain;
      change = std::max(change, std::abs(gain - steady_gain[static_cast<std::size_t>(i)]));
      scale = std::max(scale, std::abs(gain));
      steady_gain[static_cast<std::size_t>(i)] = gain;
    }
    const double b = Measure(c, x);
    double v = 0.0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        v += c.h[static_cast<std::size_t>(i)] * p[i * kM + j] * c.h[static_cast<std::size_t>(j)];
    if (!o.bias.empty()) o.bias[k] = b;
    if (!o.corrected.empty()) o.corrected[k] = y[k] - b;
    if (!o.normalized_innovation.empty()) o.normalized_innovation[k] = nu / std::sqrt(s);
    if (!o.bias_variance.empty()) o.bias_variance[k] = v;
    last_gain = hk;
    last_s = s;
    stable_steps = change <= 1e-14 * scale ? stable_steps + 1 : 0;
    if (stable_steps >= 3) {
      steady = true;
      steady_s = s;
      steady_p = v;
    }
  }
  if (k == y.size()) return;
  // Constant gain; P stays at its fixed point.
  const double inv_sqrt_s = 1.0 / std::sqrt(steady_s);
  const std::array<double, kM> gain = steady_gain;
  for (; k < y.size(); ++k) {
    PredictState(c, x);
    const double nu = y[k] - Measure(c, x);
    for (int i = 0; i < n; ++i) x[i] += gain[static_cast<std::size_t>(i)] * nu;
    const double b = Measure(c, x);
    if (!o.bias.empty()) o.bias[k] = b;
    if (!o.corrected.empty()) o.corrected[k] = y[k] - b;
    if (!o.normalized_innovation.empty()) o.normalized_innovation[k] = nu * inv_sqrt_s;
    if (!o.bias_variance.empty()) o.bias_variance[k] = steady_p;
  }
}

// A model whose constant bias c (Phi = 1, Qd = 0, prior N(0, D)) is the only
// state that never settles: the filter of the other states z runs alone on y
// and on the constant sequence 1 (same gains), and c is their regression
// coefficient, updated by GLS sums (the augmented Kalman filter: de Jong 1991,
// "The diffuse Kalman filter", Ann. Statist. 19(2); Harvey 1989, 3.4.3). Exact
// for the prior D, not an approximation: with g_k = 1 - H z-_k(1),
// e_k = y_k - H z-_k(y) and the z-filter's S_k, K_k:
//   innovation   nu_k = e_k - g_k c_{k-1},   variance S_k + g_k^2 / Lambda_{k-1},
//   Lambda_k = 1/D + sum g^2/S,   c_k = (sum g e / S) / Lambda_k,
//   b_k = H z+_k(y) + c_k (1 - H z+_k(1)),   Var b_k = H P+_k H' + (1 - H z+_k(1))^2 / Lambda_k.
// The z-filter reaches its steady state (GMs, flicker GMs), so after the
// transient every sample costs O(states) instead of the full O(states^2)
// recursion whose constant-state gain falls as 1/k and never settles.
void BiasFilter::Impl::ProcessAugmented(std::span<const double> y, const BiasFilterOutputs& o) {
  const int n = c.n;
  std::array<double, kM> ph{}, gain{};
  double* x = st.x.data();
  double* x1 = x_one.data();
  double* p = st.p.data();
  for (std::size_t k = 0; k < y.size(); ++k) {
    const bool first = samples == 0 && k == 0;  // the prior is of the first sample: no predict
    if (!first) {
      PredictState(c, x);
      PredictState(c, x1);
      if (!steady) PredictCovariance(c, p);
    }
    const double e = y[k] - Measure(c, x);
    const double g = 1.0 - Measure(c, x1);
    double s = steady_s, v = steady_p;
    if (steady) {
      gain = steady_gain;
    } else {
      s = UpdateCovariance(c, p, ph.data());
      double change = 0.0, scale = 0.0;
      for (int i = 0; i < n; ++i) {
        gain[static_cast<std::size_t>(i)] = ph[static_cast<std::size_t>(i)] / s;
        change =
            std::max(change, std::abs(gain[static_cast<std::size_t>(i)] - steady_gain[static_cast<std::size_t>(i)]));
        scale = std::max(scale, std::abs(gain[static_cast<std::size_t>(i)]));
      }
      steady_gain = gain;
      v = 0.0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          v += c.h[static_cast<std::size_t>(i)] * p[i * kM + j] * c.h[static_cast<std::size_t>(j)];
      stable_steps = !first && change <= 1e-14 * scale ? stable_steps + 1 : 0;
      if (stable_steps >= 3) {
        steady = true;
        steady_s = s;
        steady_p = v;
      }
    }
    const double c_prev = c_hat;
    const double nu = e - g * c_prev;
    const double s_full = s + g * g * inv_info;
    double hk = 0.0;
    for (int i = 0; i < n; ++i) {
      x[i] += gain[static_cast<std::size_t>(i)] * e;
      x1[i] += gain[static_cast<std::size_t>(i)] * g;
      hk += c.h[static_cast<std::size_t>(i)] * gain[static_cast<std::size_t>(i)];
    }
    const double inv_s = 1.0 / s;
    info += g * g * inv_s;
    info_y += g * e * inv_s;
    inv_info = 1.0 / info;
    c_hat = info_y * inv_info;
    one_residual = 1.0 - Measure(c, x1);
    const double b = Measure(c, x) + c_hat * one_residual;
    if (!o.bias.empty()) o.bias[k] = b;
    if (!o.corrected.empty()) o.corrected[k] = y[k] - b;
    if (!o.normalized_innovation.empty()) o.normalized_innovation[k] = nu / std::sqrt(s_full);
    if (!o.bias_variance.empty()) o.bias_variance[k] = v + one_residual * one_residual * inv_info;
    last_s = s_full;
    last_gain = hk + g * inv_s * inv_info * one_residual;  // d b_k / d y_k
  }
}

BiasFilter::BiasFilter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BiasFilter::BiasFilter(BiasFilter&&) noexcept = default;
BiasFilter& BiasFilter::operator=(BiasFilter&&) noexcept = default;
BiasFilter::~BiasFilter() = default;

namespace {

// The index of a constant-bias state the augmented path can profile out (Phi =
// 1, Qd = 0, zero prior mean, measured, coupled to nothing, beside at least two
// other states; no ramp, whose slope drives it), or -1.
int ProfilableConstant(const KalmanBiasModel& model) {
  int found = -1;
  for (int i = 0; i < model.size(); ++i) {
    const BiasStateKind kind = model.states[static_cast<std::size_t>(i)].kind;
    if (kind == BiasStateKind::kRampSlope) return -1;
    if (kind == BiasStateKind::kConstant) found = i;
  }
  // GM + constant keeps the unrolled two-state recursion (as fast; 1.2 s per 1e8).
  if (found < 0 || model.size() < 3) return -1;
  for (int j = 0; j < model.size(); ++j) {
    if (j == found) continue;
    if (model.Phi(found, j) != 0.0 || model.Phi(j, found) != 0.0 || model.Qd(found, j) != 0.0 ||
        model.P0(found, j) != 0.0)
      return -1;
  }
  const bool plain = model.Phi(found, found) == 1.0 && model.Qd(found, found) == 0.0 && model.H(found) == 1.0 &&
                     model.x0(found) == 0.0 && model.P0(found, found) > 0.0;
  return plain ? found : -1;
}

KalmanBiasModel WithoutState(const KalmanBiasModel& model, int drop) {
  KalmanBiasModel out = model;
  const int n = model.size() - 1;
  std::vector<int> keep;
  for (int i = 0; i < model.size(); ++i)
    if (i != drop) keep.push_back(i);
  out.states.clear();
  for (int i : keep) out.states.push_back(model.states[static_cast<std::size_t>(i)]);
  out.Phi.resize(n, n);
  out.Qd.resize(n, n);
  out.P0.resize(n, n);
  out.x0.resize(n);
  out.H.resize(1, n);
  for (int a = 0; a < n; ++a) {
    out.x0(a) = model.x0(keep[static_cast<std::size_t>(a)]);
    out.H(a) = model.H(keep[static_cast<std::size_t>(a)]);
    for (int b = 0; b < n; ++b) {
      out.Phi(a, b) = model.Phi(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
      out.Qd(a, b) = model.Qd(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
      out.P0(a, b) = model.P0(keep[static_cast<std::size_t>(a)], keep[static_cast<std::size_t>(b)]);
    }
  }
  return out;
}

}  // namespace

Expected<BiasFilter> BiasFilter::Create(const KalmanBiasModel& model) {
  const int constant = ProfilableConstant(model);
  const KalmanBiasModel reduced = constant >= 0 ? WithoutState(model, constant) : KalmanBiasModel{};
  const KalmanBiasModel& filtered = constant >= 0 ? reduced : model;
  auto c = Compress(filtered);
  if (!c) return std::unexpected(c.error());
  auto impl = std::make_unique<Impl>();
  impl->c = *c;
  if (constant >= 0) {
    impl->augmented = true;
    impl->constant_index = constant;
    impl->info = 1.0 / model.P0(constant, constant);
    impl->inv_info = model.P0(constant, constant);
  }
  // (x0, P0) is the prior of the FIRST sample (x-_0, P-_0): the first
  // Process call updates without a predict.
  for (int i = 0; i < c->n; ++i) {
    impl->st.x[static_cast<std::size_t>(i)] = filtered.x0(i);
    for (int j = 0; j < c->n; ++j) impl->st.p[static_cast<std::size_t>(i * kM + j)] = filtered.P0(i, j);
  }
  return BiasFilter(std::move(impl));
}

Status BiasFilter::Process(std::span<const double> y, const BiasFilterOutputs& outputs) {
  if (auto ok = CheckSizes(y.size(), outputs); !ok) return ok;
  Impl& m = *impl_;
  if (m.augmented) {
    m.ProcessAugmented(y, outputs);
    bool finite = std::isfinite(m.last_s) && std::isfinite(m.info_y);
    for (int i = 0; i < m.c.n; ++i) finite = finite && std::isfinite(m.st.x[static_cast<std::size_t>(i)]);
    if (!finite) return FirstNonFinite(y, m.samples);
    m.samples += static_cast<long long>(y.size());
    return {};
  }
  BiasFilterOutputs rest = outputs;
  std::span<const double> todo = y;
  if (m.samples == 0 && !y.empty()) {
    // First sample: update the prior (x-_0, P-_0) = (x0, P0) without a predict.
    std::array<double, kM> ph{};
    const double nu = y[0] - Measure(m.c, m.st.x.data());
    const double s = UpdateCovariance(m.c, m.st.p.data(), ph.data());
    double hk = 0.0, v = 0.0;
    for (int i = 0; i < m.c.n; ++i) {
      m.st.x[static_cast<std::size_t>(i)] += ph[static_cast<std::size_t>(i)] / s * nu;
      hk += m.c.h[static_cast<std::size_t>(i)] * ph[static_cast<std::size_t>(i)] / s;
      for (int j = 0; j < m.c.n; ++j)
        v += m.c.h[static_cast<std::size_t>(i)] * m.st.p[static_cast<std::size_t>(i * kM + j)] *
             m.c.h[static_cast<std::size_t>(j)];
    }
    const double b = Measure(m.c, m.st.x.data());
    if (!outputs.bias.empty()) outputs.bias[0] = b;
    if (!outputs.corrected.empty()) outputs.corrected[0] = y[0] - b;
    if (!outputs.normalized_innovation.empty()) outputs.normalized_innovation[0] = nu / std::sqrt(s);
    if (!outputs.bias_variance.empty()) outputs.bias_variance[0] = v;
    m.last_gain = hk;
    m.last_s = s;
    auto tail = [](std::span<double> sp) { return sp.empty() ? sp : sp.subspan(1); };
    rest = {tail(outputs.bias), tail(outputs.corrected), tail(outputs.normalized_innovation),
            tail(outputs.bias_variance)};
    todo = y.subspan(1);
  }
  const bool simple_two = m.c.n == 2 && m.c.ramp_c < 0 && m.c.h[0] == 1.0 && m.c.h[1] == 1.0;
  if (m.c.n == 1 && m.c.h[0] == 1.0)
    m.ProcessOne(todo, rest);
  else if (simple_two)
    m.ProcessTwo(todo, rest);
  else
    m.ProcessGeneric(todo, rest);
  bool finite = std::isfinite(m.last_s);
  for (int i = 0; i < m.c.n; ++i) finite = finite && std::isfinite(m.st.x[static_cast<std::size_t>(i)]);
  if (!finite) return FirstNonFinite(y, m.samples);
  m.samples += static_cast<long long>(y.size());
  return {};
}

long long BiasFilter::samples() const { return impl_->samples; }
double BiasFilter::last_bias_gain() const { return impl_->last_gain; }
double BiasFilter::last_innovation_variance() const { return impl_->last_s; }

// In the augmented path the model's full state: z = z(y) - c z(1) and c, with
// Var z = P_z + z(1) z(1)' / Lambda, Cov(z, c) = -z(1) / Lambda, Var c = 1 / Lambda.
Eigen::VectorXd BiasFilter::state() const {
  const Impl& m = *impl_;
  const int n = m.c.n;
  if (!m.augmented) {
    Eigen::VectorXd x(n);
    for (int i = 0; i < n; ++i) x(i) = m.st.x[static_cast<std::size_t>(i)];
    return x;
  }
  const double c_hat = m.c_hat;
  Eigen::VectorXd x(n + 1);
  for (int i = 0, a = 0; i <= n; ++i) {
    if (i == m.constant_index) {
      x(i) = c_hat;
      continue;
    }
    x(i) = m.st.x[static_cast<std::size_t>(a)] - c_hat * m.x_one[static_cast<std::size_t>(a)];
    ++a;
  }
  return x;
}

Eigen::MatrixXd BiasFilter::covariance() const {
  const Impl& m = *impl_;
  const int n = m.c.n;
  Eigen::MatrixXd pz(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) pz(i, j) = m.st.p[static_cast<std::size_t>(i * kM + j)];
  if (!m.augmented) return pz;
  Eigen::VectorXd z1(n);
  for (int i = 0; i < n; ++i) z1(i) = m.x_one[static_cast<std::size_t>(i)];
  const double var_c = 1.0 / m.info;
  Eigen::MatrixXd p(n + 1, n + 1);
  std::vector<int> index;  // full index of reduced state a
  for (int i = 0; i <= n; ++i)
    if (i != m.constant_index) index.push_back(i);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) p(index[a], index[b]) = pz(a, b) + z1(a) * z1(b) * var_c;
    p(index[a], m.constant_index) = p(m.constant_index, index[a]) = -z1(a) * var_c;
  }
  p(m.constant_index, m.constant_index) = var_c;
  return p;
}

// ---------------------------------------------------------------------------
// RTS smoother
// ---------------------------------------------------------------------------

std::size_t SmootherWorkspaceSize(const KalmanBiasModel& model, std::size_t n) {
  const auto s = static_cast<std::size_t>(model.size());
  const auto block = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(std::max<std::size_t>(n, 1)))));
  const std::size_t blocks = (n + block - 1) / block;
  return n * s + (blocks + block) * s * s;
}

Status SmoothBias(const KalmanBiasModel& model, std::span<const double> y, const SmootherOutputs& outputs,
                  std::span<double> workspace) {
  const std::size_t n = y.size();
  if ((!outputs.bias.empty() && outputs.bias.size() != n) ||
      (!outputs.bias_variance.empty() && outputs.bias_variance.size() != n))
    return UsageError("smoother: an output buffer's size differs from the input's (" + std::to_string(n) + ")");
  if (n == 0) return {};
  auto compact = Compress(model);
  if (!compact) return std::unexpected(compact.error());
  const Compact& c = *compact;
  const int s = c.n;
  const auto su = static_cast<std::size_t>(s);
  const std::size_t need = SmootherWorkspaceSize(model, n);
  std::vector<double> own;
  if (workspace.empty()) {
    own.resize(need);
    workspace = own;
  }
  if (workspace.size() < need)
    return UsageError("smoother: workspace has " + std::to_string(workspace.size()) + " doubles; needs " +
                      std::to_string(need));
  const auto block = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const std::size_t blocks = (n + block - 1) / block;
  double* xs = workspace.data();                     // n * s filtered states
  double* checkpoints = xs + n * su;                 // blocks * s * s: P+ at the start of each block
  double* block_p = checkpoints + blocks * su * su;  // block * s * s: recomputed P+ of one block

  // Forward pass (generic recursion; the smoother is O(s^3) per sample anyway).
  GenericState st;
  for (int i = 0; i < s; ++i) {
    st.x[static_cast<std::size_t>(i)] = model.x0(i);
    for (int j = 0; j < s; ++j) st.p[static_cast<std::size_t>(i * kM + j)] = model.P0(i, j);
  }
  std::array<double, kM> ph{};
  auto store_p = [&](const double* p, double* dst) {
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < s; ++j) dst[static_cast<std::size_t>(i * s + j)] = p[i * kM + j];
  };
  for (std::size_t k = 0; k < n; ++k) {
    if (k % block == 0) store_p(st.p.data(), checkpoints + (k / block) * su * su);  // P+_{k-1} (P0 at k = 0)
    if (k > 0) {
      PredictState(c, st.x.data());
      PredictCovariance(c, st.p.data());
    }
    const double nu = y[k] - Measure(c, st.x.data());
    const double sk = UpdateCovariance(c, st.p.data(), ph.data());
    for (int i = 0; i < s; ++i) st.x[static_cast<std::size_t>(i)] += ph[static_cast<std::size_t>(i)] / sk * nu;
    for (int i = 0; i < s; ++i) xs[k * su + static_cast<std::size_t>(i)] = st.x[static_cast<std::size_t>(i)];
    if (!std::isfinite(sk) || !std::isfinite(st.x[0])) return FirstNonFinite(y, 0);
  }

  using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kM, kM>;
  using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kM, 1>;
  Mat phi = Mat::Zero(s, s);
  Mat qd = Mat::Zero(s, s);
  Vec h(s);
  for (int i = 0; i < s; ++i) {
    phi(i, i) = c.phi[static_cast<std::size_t>(i)];
    qd(i, i) = c.qd[static_cast<std::size_t>(i)];
    h(i) = c.h[static_cast<std::size_t>(i)];
  }
  if (c.ramp_c >= 0) phi(c.ramp_c, c.ramp_s) = c.ramp_dt;

  Vec x_next_s(s);  // x^s_{k+1}
  Mat p_next_s(s, s);
  Mat p_plus(s, s), p_minus(s, s), gain(s, s);
  Vec x_plus(s), x_minus(s);
  Eigen::LDLT<Mat> ldlt(s);
  bool have_next = false;
  for (std::size_t b = blocks; b-- > 0;) {
    // Recompute P+ over this block from its checkpoint.
    const std::size_t k0 = b * block;
    const std::size_t k1 = std::min(n, k0 + block);
    GenericState cov;
    for (int i = 0; i < s; ++i)
      for (int j = 0; j < s; ++j)
        cov.p[static_cast<std::size_t>(i * kM + j)] = checkpoints[b * su * su + static_cast<std::size_t>(i * s + j)];
    for (std::size_t k = k0; k < k1; ++k) {
      if (k > 0) PredictCovariance(c, cov.p.data());
      UpdateCovariance(c, cov.p.data(), ph.data());
      store_p(cov.p.data(), block_p + (k - k0) * su * su);
    }
    for (std::size_t k = k1; k-- > k0;) {
      for (int i = 0; i < s; ++i) {
        x_plus(i) = xs[k * su + static_cast<std::size_t>(i)];
        for (int j = 0; j < s; ++j) p_plus(i, j) = block_p[(k - k0) * su * su + static_cast<std::size_t>(i * s + j)];
      }
      if (!have_next) {
        x_next_s = x_plus;
        p_next_s = p_plus;
        have_next = true;
      } else {
        x_minus.noalias() = phi * x_plus;
        p_minus.noalias() = phi * p_plus * phi.transpose();
        p_minus += qd;
        ldlt.compute(p_minus);
        // C = P+ Phi^T (P-)^{-1}  =>  C^T = (P-)^{-1} Phi P+  (P-, P+ symmetric)
        gain = ldlt.solve(phi * p_plus).transpose();
        const Vec xs_k = x_plus + gain * (x_next_s - x_minus);
        const Mat ps_k = p_plus + gain * (p_next_s - p_minus) * gain.transpose();
        x_next_s = xs_k;
        p_next_s = 0.5 * (ps_k + ps_k.transpose());
      }
      if (!outputs.bias.empty()) outputs.bias[k] = h.dot(x_next_s);
      if (!outputs.bias_variance.empty()) outputs.bias_variance[k] = h.dot(p_next_s * h);
    }
  }
  return {};
}

}  // namespace sn
