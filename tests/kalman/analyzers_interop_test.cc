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
  const AllanFunction adev = [&](std::span<const double> x, double fs, SampleBuffer* w) {
    return ComputeAllanCurve(x, fs, o, nullptr, w);
  };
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

TEST(KalmanWithAnalyzers, ConsumingValidationEqualsTheOrdinaryOne) {
  // One buffer beyond the samples (innovations over y, corrected signal and its
  // phase in place in the scratch) must give the ordinary validation's numbers.
  NoiseModel model = testing::WhiteGm(0.01, 0.05, 2.0, 0.3);
  model.random_walk = Parameter{1e-4};  // a walk too: the generic filter and its steady state
  model.gauss_markov.push_back(GaussMarkovTerm{Parameter{0.02}, Parameter{0.3}});
  std::vector<double> y, truth;
  testing::Simulate(model, 100.0, 33, 300000, y, truth);
  AllanOptions o;
  const AllanFunction adev = [&](std::span<const double> x, double fs, SampleBuffer* w) {
    return ComputeAllanCurve(x, fs, o, nullptr, w);
  };
  ChannelValidationOptions options;
  options.truth_constant_bias = 0.3;
  auto ordinary = ValidateChannel(y, 100.0, model, adev, options, truth);
  ASSERT_TRUE(ordinary) << ordinary.error().message;
  SampleBuffer samples(y.size()), scratch;
  std::copy(y.begin(), y.end(), samples.data());
  auto lean = ValidateChannelConsuming(samples.span(), 100.0, model, adev, options, truth, scratch);
  ASSERT_TRUE(lean) << lean.error().message;
  EXPECT_EQ(lean->result.pass, ordinary->result.pass);
  EXPECT_EQ(lean->result.reasons, ordinary->result.reasons);
  EXPECT_EQ(lean->final_bias, ordinary->final_bias);
  ASSERT_EQ(lean->corrected_adev.size(), ordinary->corrected_adev.size());
  for (std::size_t j = 0; j < lean->corrected_adev.size(); ++j) {
    EXPECT_EQ(lean->corrected_adev.deviation[j], ordinary->corrected_adev.deviation[j]) << j;
    EXPECT_EQ(lean->innovation_adev.deviation[j], ordinary->innovation_adev.deviation[j]) << j;
  }
  EXPECT_NE(samples[1000], y[1000]);  // consumed: the innovations replaced the samples
  options.smoother = true;
  EXPECT_EQ(ValidateChannelConsuming(samples.span(), 100.0, model, adev, options, truth, scratch).error().code,
            ErrorCode::kUsage);
}

}  // namespace
}  // namespace sn
