// lib/kalman's verdict with the analyzers' Allan deviation (the one the CLI
// passes in), and a cross-check of the tests' own OADEV helper against it.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "analyzers/allan_deviation.h"
#include "lib/kalman/validate_channel.h"
#include "tests/kalman/test_support.h"

namespace sn {
namespace {

TEST(KalmanWithAnalyzers, TestHelperOadevMatchesAnalyzers) {
  std::vector<double> y, truth;
  testing::Simulate(testing::WhiteGm(0.01, 0.05, 2.0, 0.3), 100.0, 31, 200000, y, truth);
  const AllanCurve mine = testing::OverlappingAdev(y, 100.0);
  AllanOptions o;
  o.averaging_factors = mine.m;
  auto theirs = ComputeAllanCurve(y, 100.0, o);
  ASSERT_TRUE(theirs) << theirs.error().message;
  std::size_t compared = 0;
  for (std::size_t i = 0; i < theirs->size(); ++i)
    for (std::size_t j = 0; j < mine.size(); ++j)
      if (theirs->m[i] == mine.m[j]) {
        // Same estimator (NIST SP 1065 eq. 14), different summation order: rounding only.
        EXPECT_NEAR(theirs->deviation[i] / mine.deviation[j], 1.0, 1e-9) << "m = " << mine.m[j];
        ++compared;
      }
  EXPECT_GE(compared, 10u);
}

TEST(KalmanWithAnalyzers, VerdictPassesTrueModelAndFailsMissingGm) {
  const NoiseModel truth_model = testing::WhiteGm(0.01, 0.05, 2.0, 0.3);
  std::vector<double> y, truth;
  testing::Simulate(truth_model, 100.0, 32, 500000, y, truth);
  AllanOptions o;  // the CLI's default: overlapping, octave taus
  const AllanFunction adev = [&](std::span<const double> x, double fs) { return ComputeAllanCurve(x, fs, o); };
  ChannelValidationOptions options;
  options.truth_constant_bias = 0.3;
  auto right = ValidateChannel(y, 100.0, truth_model, adev, options, truth);
  ASSERT_TRUE(right) << right.error().message;
  EXPECT_TRUE(right->result.pass) << (right->result.reasons.empty() ? "" : right->result.reasons.front());
  NoiseModel no_gm;
  no_gm.white = Parameter{0.01};
  auto wrong = ValidateChannel(y, 100.0, no_gm, adev, options, truth);
  ASSERT_TRUE(wrong);
  EXPECT_FALSE(wrong->result.pass);
}

}  // namespace
}  // namespace sn
