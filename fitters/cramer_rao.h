// The Cramér-Rao bound (CRB) of each parameter of a noise model for a record:
// the smallest standard deviation any unbiased estimator of it can reach from
// that record (length, rate, cuts), whatever the method. It answers "how much
// can I trust this number?" and, evaluated at other lengths, "how long must I
// record?" (docs/theory.md, "Precision and record length").
//
// The Fisher information is the Whittle form of the DIFFERENCED record
// (Whittle 1953; Percival & Walden 1993, 6.6): the rate y_k is non-stationary
// with a random walk, its first difference d_k is stationary for every term we
// fit, and differencing also removes the unknown constant bias exactly (the
// restricted likelihood). The differenced spectrum is 4 sin^2(pi f tau0) G(f)
// with G the one-sided PSD of the rate (lib/noise_theory.h, the sampled forms);
// the factor does not depend on the parameters, so in log-parameters theta
//     I(theta) = sum_j  d ln G(f_j)/d theta  (d ln G(f_j)/d theta)^T,
// over the Fourier frequencies f_j = j / L, 0 < j < n/2 (half weight at the
// Nyquist frequency), each periodogram ordinate an exponential variable of mean
// proportional to G(f_j). A record cut into segments adds the segments'
// informations (independent pieces, each with its own bias). The CRB of
// log-parameters is I^-1; the bound on a value p is p sqrt((I^-1)_pp) (delta
// method), in the value's units.
//
// Cost: the sum is exact up to j = 4096 and taken over ~2 % wide bins above
// (the summand is smooth in ln f there): O(10^4) evaluations for any length,
// so a 10^9-sample record costs the same as a short one.
//
// Two parameters are not spectral: a tone's amplitude A at f0 (held frequency)
// has var(A) = G(f0) / L (the DFT at f0 of a tone in coloured noise); the rate
// ramp R, a deterministic slope, has the generalised-least-squares bound of a
// line in white noise of the model's zero-frequency level N0^2 (white, GM and
// quantization white equivalents: 12 N0^2 / L^3) plus a random walk (K^2 / L),
// the bias instability entering as the random walk of the same Allan variance at
// tau = L. The rate ramp's bound is approximate (the sum of the two limits,
// conservative by at most a factor sqrt(2)).
//
// Checked against the exact Gaussian Fisher information, 1/2 tr(S^-1 dS S^-1 dS),
// of the differenced record with its Toeplitz covariance (tests/fitters/
// cramer_rao_test.cc).
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "lib/error.h"
#include "lib/noise_model.h"

namespace sn {

/// A parameter whose relative CRB exceeds this is "not determined by this record".
inline constexpr double kDeterminedRelativeBound = 0.30;
/// The precision the record-length advice aims at.
inline constexpr double kAdvisedRelativeBound = 0.10;

/// The record the bound is for: its rate and its contiguous pieces.
struct RecordShape {
  double sample_rate_hz = 0.0;
  std::vector<long long> segments;  ///< samples of each contiguous piece (one piece: no cuts)
  [[nodiscard]] static RecordShape Contiguous(double sample_rate_hz, long long samples) {
    return RecordShape{sample_rate_hz, {samples}};
  }
  [[nodiscard]] long long samples() const;
  [[nodiscard]] double length_s() const;
  [[nodiscard]] Status Validate() const;
};

/// The bound of one parameter.
struct ParameterBound {
  std::string
      name;  ///< "white.density", "gauss_markov[0].tau_c_s", "sinusoid[0].amplitude" (fitters/parameter_layout.h)
  std::string symbol;  ///< "N", "T1", "sigma1", "A1", ...
  double value = 0.0;  ///< the model's value it is the bound of
  double crb = 0.0;    ///< bound on the standard deviation, the value's units
  /// crb / |value|; inline, so that the results codec needs no fitter code.
  [[nodiscard]] double relative() const { return crb / std::max(std::abs(value), 1e-300); }
  [[nodiscard]] bool determined() const { return relative() <= kDeterminedRelativeBound; }
  /// Length [s] of one contiguous record at the same rate whose bound is
  /// kAdvisedRelativeBound of the value; NaN when no length up to 10^13 samples reaches it.
  double length_for_advised_s = 0.0;
};

struct PrecisionSummary {
  double record_length_s = 0.0;
  double sample_rate_hz = 0.0;
  long long samples = 0;
  int segments = 1;
  std::string method;                      ///< "whittle-differenced"
  std::vector<ParameterBound> parameters;  ///< in the layout order
  Eigen::MatrixXd log_covariance;          ///< CRB of the spectral log-parameters (I^-1)
  [[nodiscard]] const ParameterBound* Find(const std::string& name) const;
};

/// The CRB of every fitted parameter of `model` (its values taken as the truth)
/// for the record `shape`. Usage error for an invalid shape, a model without
/// noise terms or with a value <= 0 (the rate ramp may be negative, not 0).
Expected<PrecisionSummary> CramerRaoBounds(const NoiseModel& model, const RecordShape& shape);

/// Relative CRBs only (no length advice), in the layout order: the planner's and
/// the advice's inner evaluation.
Expected<std::vector<double>> RelativeBounds(const NoiseModel& model, const RecordShape& shape);

/// The length [s] of one contiguous record at `sample_rate_hz` for which the
/// relative CRB of parameter `index` (layout order) is `target`; NaN when no
/// length in [16, 10^13] samples reaches it.
Expected<double> LengthForRelativeBound(const NoiseModel& model, double sample_rate_hz, int index, double target);

/// The bound [units/s] on a rate ramp's slope in `model`'s noise for a record
/// of `length_s` (see the file comment); the model's own ramp does not enter.
double RateRampBound(const NoiseModel& model, double sample_rate_hz, double length_s);

/// A length for people: "41 h", "3.2 d", "12 min".
std::string FormatLength(double seconds);

/// What the bound says about one parameter, ASCII: "+/-35 % at 1 sigma" and,
/// above kDeterminedRelativeBound, ", not determined by this record"; when the
/// bound is above kAdvisedRelativeBound, "; +/-10 % needs 41 h".
std::string DescribeBound(const ParameterBound& bound);

/// Writes each bound into the model's Parameter::crb (tones and the ramp
/// included). The model must be the one the summary was computed for.
void ApplyBounds(const PrecisionSummary& summary, NoiseModel& model);

}  // namespace sn
