#include "lib/kalman/verdict.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lib/kalman/bias_filter.h"
#include "lib/kalman/distributions.h"
#include "lib/kalman/validate_channel.h"
#include "tests/kalman/test_support.h"

namespace sn {
namespace {

using testing::OverlappingAdev;
using testing::Simulate;
using testing::WhiteGm;

AllanFunction TestAllan() {
  return [](std::span<const double> x, double fs) -> Expected<AllanCurve> { return OverlappingAdev(x, fs); };
}

bool AnyReasonContains(const ValidationResult& r, const std::string& a, const std::string& b = "") {
  for (const std::string& s : r.reasons)
    if (s.find(a) != std::string::npos && (b.empty() || s.find(b) != std::string::npos)) return true;
  return false;
}

std::string Reasons(const ValidationResult& r) {
  std::string out;
  for (const std::string& s : r.reasons) out += "  - " + s + "\n";
  return out;
}

// Contract section 4: a TRUE model must fail in under 1 % of simulated
// records. 200 short records (1e5 samples, 1000 s at 100 Hz, GM T = 2 s so the
// record holds 500 correlation times) with every practical floor set to 0, so
// only the statistical levels act (the floors can only widen the bands). The
// design level is 0.2 %: P(more than 2 fails of 200 | p = 0.002) = 8e-4, while
// a true rate of 5 % would pass this test with probability 2e-3.
TEST(Verdict, TrueModelFailsFewerThanOnePercentOfRecords) {
  const NoiseModel truth_model = WhiteGm(0.01, 0.05, 2.0, /*bias=*/0.3);
  ChannelValidationOptions options;
  options.validation.nis_floor = 0.0;
  options.validation.adev_floor = 0.0;
  options.validation.autocorrelation_floor = 0.0;
  options.truth_constant_bias = 0.3;
  int fails = 0;
  std::string first_reasons;
  std::vector<double> y, truth;
  for (int record = 0; record < 200; ++record) {
    Simulate(truth_model, 100.0, 1000 + static_cast<std::uint64_t>(record), 100000, y, truth);
    auto v = ValidateChannel(y, 100.0, truth_model, TestAllan(), options, truth);
    ASSERT_TRUE(v) << v.error().message;
    if (!v->result.pass) {
      ++fails;
      if (first_reasons.empty()) first_reasons = "record " + std::to_string(record) + ":\n" + Reasons(v->result);
    }
  }
  EXPECT_LE(fails, 2) << first_reasons;
  std::printf("true-model Monte Carlo: %d of 200 records failed\n%s", fails, first_reasons.c_str());
}

// Issue 5 section 2: wrong models must fail on the Table 1 sensor (x axis:
// sigma^2 = 0.01, T = 1e4 s, N = 0.01) for the right reason, and the true
// model must pass. 2e4 s at 100 Hz (2e6 samples): the wrong tunings move
// tau_f by >= sqrt(10), which puts the innovation ADEV outside its band by far
// more than its EDF allows at tau ~ 10-1000 s.
TEST(Verdict, WrongModelsFailOnTable1SensorForTheRightReason) {
  const NoiseModel truth_model = WhiteGm(0.01, 0.1, 1.0e4);
  std::vector<double> y, truth;
  Simulate(truth_model, 100.0, 2024, 2000000, y, truth);
  ChannelValidationOptions options;

  auto run = [&](const NoiseModel& m) {
    auto v = ValidateChannel(y, 100.0, m, TestAllan(), options, truth);
    EXPECT_TRUE(v) << v.error().message;
    return v->result;
  };
  const ValidationResult right = run(truth_model);
  EXPECT_TRUE(right.pass) << Reasons(right);

  // GM sigma x10: Qd x100, tau_f / 10 -> over-tuned, a dip below the band.
  const ValidationResult sigma_x10 = run(WhiteGm(0.01, 1.0, 1.0e4));
  EXPECT_FALSE(sigma_x10.pass);
  EXPECT_TRUE(AnyReasonContains(sigma_x10, "normalised innovations is below", "over-tuned")) << Reasons(sigma_x10);

  // GM sigma x0.1 and T x10: too little bias process noise -> a bump above.
  for (const NoiseModel& m : {WhiteGm(0.01, 0.01, 1.0e4), WhiteGm(0.01, 0.1, 1.0e5)}) {
    const ValidationResult r = run(m);
    EXPECT_FALSE(r.pass);
    EXPECT_TRUE(AnyReasonContains(r, "normalised innovations is above", "misses low-frequency power")) << Reasons(r);
  }

  // GM left out: only the constant bias state; the GM's power is all missed.
  NoiseModel no_gm;
  no_gm.white = Parameter{0.01};
  const ValidationResult left_out = run(no_gm);
  EXPECT_FALSE(left_out.pass);
  EXPECT_TRUE(AnyReasonContains(left_out, "normalised innovations is above", "misses low-frequency power"))
      << Reasons(left_out);
  std::printf("sigma x10:\n%s\nGM left out:\n%s", Reasons(sigma_x10).c_str(), Reasons(left_out).c_str());
}

// The generic path: bias instability (replaced by GM states), a random walk
// and quantization at 30 % of R (its MA(1) correlation is in the expected
// values). The true model passes; leaving the bias instability out leaves its
// power in the innovations (a bump above the band). 1e6 samples, seed fixed.
TEST(Verdict, BiasInstabilityModelPassesAndFailsWhenLeftOut) {
  NoiseModel truth_model;
  truth_model.white = Parameter{0.01};
  truth_model.quantization = Parameter{3.9e-4};  // 2 Q^2/dt^2 = 3.0e-3 vs N^2/dt = 1e-2
  truth_model.bias_instability = Parameter{0.002};
  truth_model.random_walk = Parameter{1e-4};
  std::vector<double> y, truth;
  Simulate(truth_model, 100.0, 4242, 1000000, y, truth);
  ChannelValidationOptions options;
  auto v = ValidateChannel(y, 100.0, truth_model, TestAllan(), options, truth);
  ASSERT_TRUE(v) << v.error().message;
  EXPECT_TRUE(v->result.pass) << Reasons(v->result);
  ASSERT_TRUE(v->model.flicker.has_value());
  EXPECT_LT(v->model.flicker->worst_relative_error, 0.15);
  EXPECT_FALSE(v->result.notes.empty());  // says NEES was not judged and how B was approximated
  NoiseModel without = truth_model;
  without.bias_instability.reset();
  auto w = ValidateChannel(y, 100.0, without, TestAllan(), options, truth);
  ASSERT_TRUE(w);
  EXPECT_FALSE(w->result.pass);
  EXPECT_TRUE(AnyReasonContains(w->result, "normalised innovations is above", "misses low-frequency power"))
      << Reasons(w->result);
}

// Issue 5 section 3 at library level, x axis of Table 1 over the paper's
// 2e5 s at 100 Hz: the filter's steady-state gain, the verdict, and the
// corrected ADEV at tau = 1000 s on the white line N sqrt(1-K)/sqrt(tau) =
// 3.160e-4 rad/s (noise-models.md section 7). Tolerance: the 99.9 % chi-square
// band of the white-FM EDF at m = 1e5, n = 2e7 (EDF ~ 298: about +/-20 %);
// the 3.1e-4..3.4e-4 is narrower than one record's sampling spread
// (the design note's own x-axis run gave 3.097e-4).
TEST(SeedPaper, Table1XAxisCorrectedAdevFollowsTheWhiteLine) {
  const NoiseModel truth_model = WhiteGm(0.01, 0.1, 1.0e4);
  std::vector<double> y, truth;
  Simulate(truth_model, 100.0, 2025, 20000000, y, truth);
  const std::vector<long long> ms = {1, 10, 100, 1000, 10000, 100000};
  AllanFunction decades = [&](std::span<const double> x, double fs) -> Expected<AllanCurve> {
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
  const double lo = std::sqrt(ChiSquareQuantile(0.0005, edf) / edf);
  const double hi = std::sqrt(ChiSquareQuantile(0.9995, edf) / edf);
  EXPECT_GT(after.deviation.back() / line, lo);
  EXPECT_LT(after.deviation.back() / line, hi);
  // At tau = 1 s and 10 s the EDF is large (~3e4, ~3e3): within 2 % and 6 %
  // (about 4 standard deviations, 1/sqrt(2 EDF) = 0.4 % and 1.3 %).
  EXPECT_NEAR(after.deviation[2] / (0.01 * std::sqrt(1.0 - k)), 1.0, 0.02);
  EXPECT_NEAR(after.deviation[3] / (0.01 * std::sqrt(1.0 - k) / std::sqrt(10.0)), 1.0, 0.06);
  std::printf("Table 1 x: K = %.6e, ADEV after at 1000 s = %.4e (line %.4e), NIS = %.5f\n", k,
              after.deviation.back(), line, v->result.nis.mean);
}

}  // namespace
}  // namespace sn
