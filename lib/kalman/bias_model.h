// The state-space model of a channel's slowly varying bias, built from a
// NoiseModel alone (it never sees the fitters), in continuous time and in its
// exact discretisation at the recording's sample period. This is the `kalman`
// block of params.yaml (docs/formats.md, params.yaml).
//
// States (each a component of the bias; the measurement is their sum plus R):
//   Gauss-Markov term i  db/dt = -b/T + sqrt(2 sigma^2/T) w    Phi = e^{-dt/T},
//                        Qd = sigma^2 (1 - e^{-2 dt/T}) = -sigma^2 expm1(-2 dt/T)  (exact) [1, 4]
//   random walk          db/dt = K w                          Phi = 1, Qd = K^2 dt      (exact)
//   bias instability     no finite state: a sum of 2-4 GM states fitted to its
//                        Allan plateau over the recording's tau range (lib/flicker_fit.h)
//   constant bias        db/dt = 0, diffuse prior                Phi = 1, Qd = 0
//   rate ramp            a slope state s, with the constant c:   c' = c + dt s (exact), diffuse
// Front-end GM terms (T below 5 sample periods) are no states: their white
// equivalent N_eq^2/dt joins R (the filter sees the measurement noise at its
// zero-frequency level). Sinusoidal terms are no states either (a tone is not a
// bias; the validation judges the taus it dominates apart).
// Measurement y_k = H x_k + v_k, H = [1 ... 1], R = N^2/dt + 2 Q^2/dt^2:
//   white rate noise N (AV N^2/tau) has per-sample variance N^2/dt [4];
//   quantization Q is a white ANGLE error e_k of variance Q^2 whose rate effect
//   (e_k - e_{k-1})/dt has variance 2 Q^2/dt^2, which is what goes into R. That
//   rate error is MA(1) with lag-1 correlation -1/2 (its AV is 3 Q^2/tau^2, not
//   white); the filter ignores that correlation, which is harmless while
//   2 Q^2/dt^2 << N^2/dt and shows as a negative lag-1 innovation correlation
//   otherwise (the validation accounts for it in its expected values).
// The continuous R is the white density R_c = N^2 + 2 Q^2/dt [units^2 s]
// (the quantization part has no continuous-time white equivalent; it is the
// density that gives the same per-sample variance at this dt).
//
// References
//  [1] Vaispacher, Breda, Ceskovic, seed paper, eqs. (1), (3), (4).
//  [2] R. G. Brown, P. Y. C. Hwang, Introduction to Random Signals and Applied
//      Kalman Filtering, 3rd ed. (1997), section 5.3 (discretisation, Van Loan).
//  [3] IEEE Std 952-1997, Annex C.
//  [4] docs/theory.md, Conventions / The Kalman bias estimator.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lib/error.h"
#include "lib/flicker_fit.h"
#include "lib/noise_model.h"

namespace sn {

enum class BiasStateKind {
  kGaussMarkov,         ///< a GM term of the model
  kFlickerGaussMarkov,  ///< one GM of the bias-instability approximation
  kRandomWalk,          ///< rate random walk
  kConstant,            ///< constant (turn-on) bias, diffuse prior
  kRampSlope,           ///< slope of the rate ramp, diffuse prior
};

/// "gauss_markov", "bias_instability_gm", "random_walk", "constant", "ramp_slope".
const char* BiasStateKindName(BiasStateKind kind);

struct BiasStateInfo {
  BiasStateKind kind = BiasStateKind::kGaussMarkov;
  std::string label;                ///< "gauss_markov[0]", "bias_instability_gm[2]", ...
  double sigma = 0.0;               ///< GM stationary std [units]; K for the random walk
  double correlation_time_s = 0.0;  ///< T [s]; +inf for random walk / constant / slope
  bool diffuse = false;             ///< prior variance is the diffuse value
  bool in_measurement = true;       ///< H entry is 1 (the slope enters only through c)
};

struct KalmanModelOptions {
  double sample_rate_hz = 0.0;  ///< fs [Hz]; dt = 1/fs
  /// Carry the constant (turn-on) bias as a state with a diffuse prior
  /// (docs/formats.md, params.yaml). Off reproduces the seed paper's filter. A model
  /// with a random walk needs no extra state: the walk's diffuse start is the
  /// constant bias.
  bool constant_bias_state = true;
  /// Prior variance of diffuse states = diffuse_prior_scale * (R + sum of the
  /// stationary state variances) [units^2]. Large enough to carry no
  /// information, small enough that P+ = P- - K S K^T keeps ~9 digits.
  double diffuse_prior_scale = 1e6;
  /// Record duration [s]; needed only for bias instability (the approximation
  /// range is tau0 .. duration/2).
  double record_duration_s = 0.0;
  FlickerFitOptions flicker;  ///< the bias-instability approximation
  [[nodiscard]] Status Validate() const;
};

/// The Kalman bias-estimator model of one channel. Continuous:
/// dx/dt = F x + G w, E[w(t) w(s)^T] = Q delta(t - s), y = H x + v with white
/// density R_c; discrete at dt: x_{k+1} = Phi x_k + w_k, Cov w_k = Qd,
/// y_k = H x_k + v_k, Var v_k = R.
struct KalmanBiasModel {
  double dt_s = 0.0;
  std::vector<BiasStateInfo> states;
  Eigen::MatrixXd F;            ///< continuous dynamics [1/s]
  Eigen::MatrixXd G;            ///< noise input (identity on the driven states)
  Eigen::MatrixXd Q;            ///< continuous noise intensity [units^2/s] (2 sigma^2/T, K^2)
  double r_continuous = 0.0;    ///< R_c = N^2 + 2 Q^2/dt [units^2 s]
  Eigen::MatrixXd Phi;          ///< exact transition over dt
  Eigen::MatrixXd Qd;           ///< exact discrete process covariance [units^2]
  Eigen::RowVectorXd H;         ///< measurement row
  double r = 0.0;               ///< R = N^2/dt + 2 Q^2/dt^2 [units^2]
  double r_white = 0.0;         ///< the N^2/dt part of R
  double r_quantization = 0.0;  ///< the 2 Q^2/dt^2 part of R
  double r_front_end = 0.0;     ///< the front-end GM terms' N_eq^2/dt part of R
  /// Per-sample variance of the front-end terms (sum sigma^2): below r_front_end
  /// when they are positively correlated, so the NIS mean is below 1 by
  /// (r_front_end - front_end_sample_variance) / S.
  double front_end_sample_variance = 0.0;
  /// Tones of the model (not states) and their mean power sum A^2/2 [units^2].
  std::vector<SinusoidTerm> tones;
  double tone_power = 0.0;
  /// The short-tau range the filter does not describe sample by sample: up to
  /// 20 max(T, dt) for each front-end GM (its AV is then within ~1 % of its
  /// white equivalent) and 3 / f0 for each tone (past its Allan peak, where its
  /// AV has fallen below 1 % of A^2). 0 without such terms. The validation
  /// judges the statistics of this range apart (lib/kalman/verdict.h).
  double unmodelled_below_tau_s = 0.0;
  Eigen::VectorXd x0;  ///< prior mean (zeros)
  Eigen::MatrixXd P0;  ///< prior covariance: stationary GM variances, diffuse values
  /// The bias-instability approximation, when the model has that term.
  std::optional<FlickerFit> flicker;

  [[nodiscard]] int size() const { return static_cast<int>(states.size()); }
  [[nodiscard]] int diffuse_count() const;
};

/// Builds the model of `model` at dt = 1/options.sample_rate_hz.
/// Fails with an input error on a non-finite or non-positive term, a model with
/// no white and no quantization noise (R = 0: the filter would trust the
/// measurement exactly), a model with no bias state at all when
/// constant_bias_state is off, or bias instability without record_duration_s.
Expected<KalmanBiasModel> BuildKalmanBiasModel(const NoiseModel& model, const KalmanModelOptions& options);

/// Steady state of the filter's Riccati recursion over the DRIVEN states
/// (undriven constant/slope states converge to P = 0, K = 0 and are left at 0).
struct SteadyState {
  Eigen::MatrixXd p_prior;      ///< P- [units^2]
  Eigen::MatrixXd p_posterior;  ///< P+ = (I - K H) P-
  Eigen::VectorXd gain;         ///< K = P- H^T / S
  double s = 0.0;               ///< innovation variance S = H P- H^T + R
  double bias_gain = 0.0;       ///< H K: the gain of the summed bias
  double bias_variance = 0.0;   ///< H P+ H^T
  /// Effective time constant of the bias low-pass, -dt/ln(1 - H K) for several
  /// states; -dt/ln(phi (1 - K)) for one [4].
  double time_constant_s = 0.0;
  int iterations = 0;  ///< doubling steps used
};

/// Solves the discrete algebraic Riccati equation
///   P = Phi P Phi^T + Qd - Phi P H^T (H P H^T + R)^{-1} H P Phi^T
/// for the driven states. One state: the closed form of docs/theory.md,
/// "The Kalman bias estimator": P- = (beta + sqrt(beta^2 + 4 Qd R))/2, beta = Qd - (1 - phi^2) R,
/// with 1 - phi^2 = -expm1(-2 dt/T). Several: the structured doubling
/// algorithm (E. K.-W. Chu, H.-Y. Fan, W.-W. Lin, Linear Algebra Appl. 396,
/// 2005, 55-80, Algorithm SDA), quadratically convergent.
/// Fails with a numerical error when the doubling does not converge in 100 steps.
Expected<SteadyState> SolveSteadyState(const KalmanBiasModel& model);

}  // namespace sn
