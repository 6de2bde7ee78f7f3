// The seed paper's Table 1 sensor end to end at library level: 2e7 samples, labelled "slow".
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lib/chi_square.h"
#include "lib/kalman/validate_channel.h"
#include "lib/kalman/verdict.h"
#include "tests/kalman/test_support.h"

namespace sn {
namespace {

using testing::OverlappingAdev;
using testing::Simulate;
using testing::WhiteGm;

std::string Reasons(const ValidationResult& r) {
  std::string out;
  for (const std::string& s : r.reasons) out += "  - " + s + "\n";
  return out;
}

// At library level, x axis of Table 1 over the paper's
// 2e5 s at 100 Hz: the filter's steady-state gain, the verdict, and the
// corrected ADEV at tau = 1000 s on the white line N sqrt(1-K)/sqrt(tau) =
// 3.160e-4 rad/s (docs/theory.md, The seed paper's sensor). Tolerance: the 99.9 % chi-square
// band of the white-FM EDF at m = 1e5, n = 2e7 (EDF ~ 298: about +/-20 %);
// the 3.1e-4..3.4e-4 is narrower than one record's sampling spread
// (the design note's own x-axis run gave 3.097e-4).
TEST(SeedPaper, Table1XAxisCorrectedAdevFollowsTheWhiteLine) {
  const NoiseModel truth_model = WhiteGm(0.01, 0.1, 1.0e4);
  std::vector<double> y, truth;
  Simulate(truth_model, 100.0, 2025, 20000000, y, truth);
  const std::vector<long long> ms = {1, 10, 100, 1000, 10000, 100000};
  AllanFunction decades = [&](std::span<const double> x, double fs, SampleBuffer*) -> Expected<AllanCurve> {
    return OverlappingAdev(x, fs, 0, ms);
  };
  ChannelValidationOptions options;
  auto v = ValidateChannel(y, 100.0, truth_model, decades, options, truth);
  ASSERT_TRUE(v) << v.error().message;
  EXPECT_NEAR(v->result.steady_state.bias_gain / 1.4122e-3 - 1.0, 0.0, 1e-4);
  EXPECT_TRUE(v->result.pass) << Reasons(v->result);
  const AllanCurve& after = v->corrected_adev;
  ASSERT_EQ(after.m.back(), 100000);
  const double k = v->result.steady_state.bias_gain;
  const double line = 0.01 * std::sqrt(1.0 - k) / std::sqrt(1000.0);
  EXPECT_NEAR(line, 3.160e-4, 1e-6);
  const double edf = WhiteFmEdf(after.samples, 100000);
  const double lo = std::sqrt(ChiSquareQuantileOrNaN(0.0005, edf) / edf);
  const double hi = std::sqrt(ChiSquareQuantileOrNaN(0.9995, edf) / edf);
  EXPECT_GT(after.deviation.back() / line, lo);
  EXPECT_LT(after.deviation.back() / line, hi);
  // At tau = 1 s and 10 s the EDF is large (~3e4, ~3e3): within 2 % and 6 %
  // (about 4 standard deviations, 1/sqrt(2 EDF) = 0.4 % and 1.3 %).
  EXPECT_NEAR(after.deviation[2] / (0.01 * std::sqrt(1.0 - k)), 1.0, 0.02);
  EXPECT_NEAR(after.deviation[3] / (0.01 * std::sqrt(1.0 - k) / std::sqrt(10.0)), 1.0, 0.06);
  std::printf("Table 1 x: K = %.6e, ADEV after at 1000 s = %.4e (line %.4e), NIS = %.5f\n", k, after.deviation.back(),
              line, v->result.nis.mean);
}

}  // namespace
}  // namespace sn
