// The Allan-family curve: the hand-off from the analysers to the fitters, the
// validation and the report. A plain value; the analysers fill it.
#pragma once

#include <string>
#include <vector>

namespace sn {

struct AllanCurve {
  std::string statistic = "oadev";     ///< oadev | adev | mdev | ohdev | totdev
  double sample_period_s = 0.0;        ///< tau0 [s]
  long long samples = 0;               ///< n rate samples the curve was computed from
  std::vector<long long> m;            ///< averaging factors
  std::vector<double> tau_s;           ///< m * tau0 [s]
  std::vector<double> deviation;       ///< the deviation [units]
  std::vector<double> deviation_low;   ///< lower confidence bound [units]
  std::vector<double> deviation_high;  ///< upper confidence bound [units]
  std::vector<double> edf;             ///< equivalent degrees of freedom of the variance
  std::vector<long long> term_count;   ///< number of terms averaged (Stable32 '#')
  std::vector<int> alpha;              ///< identified power-law noise exponent per tau
  double confidence = 0.683;           ///< two-sided level of [low, high]

  [[nodiscard]] std::size_t size() const { return tau_s.size(); }
};

}  // namespace sn
