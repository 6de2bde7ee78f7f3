// The overlapping Allan variance of a rate record that arrives in blocks and
// is never held whole (docs/streaming.md): `run` and `analyze` on a channel
// larger than --max-memory, and the validation's curves of the corrected
// signal and the innovations on such a channel.
//
// The phase x_0 = 0, x_k = sum_{i<k} (y_i - c) is built block by block, c the
// mean of the first block (the second difference of NIST SP 1065 eq. (11) does
// not see a linear phase term, so any constant c gives the same variance; the
// record's own mean is subtracted from the identification sums at the end).
//
//  * m <= exact_limit M ("exact"): every term of eq. (11) is summed, from a
//    rolling window of the last 2 m_max phase values beside the block; the
//    window is re-based on its first value after every block, so its values
//    stay small and the rounding is that of the in-memory walk. Equal to the
//    in-memory OADEV within rounding (1e-12 tested).
//  * m > M ("strided"): the phase is kept every d samples (d a power of two
//    dividing every such m) and eq. (11) is summed over the terms i = 0, d,
//    2d, ...: the overlapping estimator with stride d, floor((N-1-2m)/d) + 1
//    terms. It is unbiased like the full one and loses variance only through
//    the terms it skips; its EDF is Greenhall and Riley's with the stride
//    factor S = m/d (analyzers/edf.h, GreenhallEdfWithStride), which equals
//    the full estimator's once S exceeds J_max/3 (tested by Monte Carlo).
//
// The noise identification of every factor reads the same m-sample sums as
// the in-memory curve (noise_identification.h: the first
// AveragesForIdentification(N, m) of them), exact at every factor. Barnes' R(n)
// (white against flicker PM, asked for only with fewer than 30 averages, i.e.
// at strided factors) comes from the strided phase: the inner sum of MVAR
// (NIST SP 1065 eq. (14)) over every d-th term times d.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace sn {

class OverlappingAllanStream {
 public:
  /// n_rate: the samples that will be added in all; factors: the averaging
  /// factors (each <= n_rate/4, those above exact_limit multiples of stride);
  /// block: the largest span one Add call processes at once (longer spans are
  /// split). stride is a power of two; stride = 1 makes every factor exact.
  OverlappingAllanStream(long long n_rate, std::vector<long long> factors, long long exact_limit, long long stride,
                         long long block);

  /// The next samples of the record, in order.
  void Add(std::span<const double> y);

  [[nodiscard]] long long added() const { return added_; }
  [[nodiscard]] long long points() const { return n_rate_ + 1; }
  [[nodiscard]] const std::vector<long long>& factors() const { return factors_; }
  [[nodiscard]] long long exact_limit() const { return exact_limit_; }
  [[nodiscard]] long long stride() const { return stride_; }
  /// Sample stride of the estimator at m: 1 (exact) or stride().
  [[nodiscard]] long long StrideAt(long long m) const { return m <= exact_limit_ ? 1 : stride_; }
  /// Terms of eq. (11) summed at m: N - 2m exact, floor((N-1-2m)/d) + 1 strided.
  [[nodiscard]] long long TermsAt(long long m) const;
  /// The record's mean (after the last Add).
  [[nodiscard]] double mean() const;

  /// AVAR per factor, in the rate's units squared (NaN where no term exists).
  /// Only after all n_rate samples were added.
  [[nodiscard]] std::vector<double> Variances() const;
  /// x[(k+1) m] - x[k m] of the mean-removed record for k <
  /// AveragesForIdentification(N, m) (what IdentifyNoiseFromSums reads).
  [[nodiscard]] std::vector<double> IdentificationSums(long long m) const;
  /// MVAR/OAVAR at a strided factor m from the strided phase (see above);
  /// NaN at an exact factor or where MVAR has no term.
  [[nodiscard]] double ModifiedRatio(long long m) const;

  /// Bytes this object holds.
  [[nodiscard]] std::size_t bytes() const;
  /// Bytes an object of these sizes holds, for planning before one is made.
  [[nodiscard]] static std::size_t PlannedBytes(long long n_rate, std::span<const long long> factors,
                                                long long exact_limit, long long stride, long long block);

 private:
  void AddBlock(std::span<const double> y);
  [[nodiscard]] std::size_t FactorIndex(long long m) const;

  long long n_rate_ = 0;
  std::vector<long long> factors_;
  long long exact_limit_ = 0;
  long long stride_ = 1;
  long long block_ = 0;
  long long window_ = 0;  ///< phase values kept behind a block: 2 * the largest exact factor
  long long added_ = 0;
  double reference_ = 0.0;  ///< c
  long double rate_sum_ = 0.0L;
  long double base_ = 0.0L;                   ///< x of buffer_[0]
  std::vector<double> buffer_;                ///< [window | block] phase values minus base_
  long long kept_ = 0;                        ///< phase values in buffer_ before the block
  std::vector<long double> exact_sums_;       ///< per exact factor: sum of squared second differences
  std::vector<std::vector<double>> id_sums_;  ///< per factor, exact ones only: m-sample sums (with c)
  std::vector<double> strided_;               ///< x[j d] for j d <= n_rate (with c)
};

}  // namespace sn
