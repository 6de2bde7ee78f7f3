#include "lib/kalman/verdict.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "lib/chi_square.h"
#include "lib/kalman/bias_filter.h"
#include "lib/kalman/validate_channel.h"
#include "tests/kalman/test_support.h"

namespace sn {
namespace {

using testing::OverlappingAdev;
using testing::Simulate;
using testing::WhiteGm;

AllanFunction TestAllan() {
  return [](std::span<const double> x, double fs, SampleBuffer*) -> Expected<AllanCurve> {
    return OverlappingAdev(x, fs);
  };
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

// The verdict's promise (docs/theory.md, "The verdict"): a TRUE model must fail in under 1 % of simulated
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
  options.validation.nees_floor = 0.0;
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

// wrong models must fail on the Table 1 sensor (x axis:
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

}  // namespace
}  // namespace sn
