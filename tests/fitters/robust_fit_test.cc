// Robust mode (analyzers/sample_screening.h) against the classical analysis on
// a simulated white + GM record with 1 % of its samples replaced by 50-sigma
// outliers: the screened fit must stay with the clean record's, the classical
// one inflates N (1 % at 50 sigma adds 25x the white variance).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/sample_screening.h"
#include "fitters/noise_fit.h"
#include "lib/random.h"
#include "lib/simulator.h"

namespace sn {
namespace {

constexpr double kRate = 100.0;

FitResult FitWhiteGm(std::span<const double> y) {
  auto curve = ComputeAllanCurve(y, kRate, AllanOptions{});
  EXPECT_TRUE(curve.has_value());
  FitOptions options;
  options.auto_select = false;
  options.spec = *ParseModelSpec("white+gm");
  options.fit_psd = false;
  auto fit = FitNoiseModel(*curve, nullptr, options);
  EXPECT_TRUE(fit.has_value()) << (fit ? "" : fit.error().message);
  return *fit;
}

TEST(RobustMode, KeepsTheFitOfTheCleanRecordWhereTheClassicalFitInflatesN) {
  NoiseModel truth;
  truth.white = Parameter{1e-3};
  truth.gauss_markov.push_back({Parameter{5e-4}, Parameter{100.0}, true});
  SimulatorOptions so;
  so.sample_rate_hz = kRate;
  so.seed = 17;
  auto sim = ChannelSimulator::Create(truth, so);
  ASSERT_TRUE(sim.has_value());
  std::vector<double> clean(2'000'000);
  sim->Generate(clean);

  // 1 % of the samples, at random places, replaced by +/-50 sigma of the per-sample noise.
  const double sigma = truth.white->value * std::sqrt(kRate);
  std::vector<double> dirty = clean;
  Xoshiro256 rng(5, 7);
  long long replaced = 0;
  for (double& v : dirty)
    if (rng.Uniform() < 0.01) v += (rng.Uniform() < 0.5 ? -50.0 : 50.0) * sigma, ++replaced;

  const OutlierScan scan = ScanOutliers(dirty);
  EXPECT_TRUE(scan.far_above_gaussian());
  EXPECT_NEAR(static_cast<double>(scan.count) / static_cast<double>(replaced), 1.0, 0.01);
  EXPECT_GT(scan.largest_sigma, 40.0);
  // On the clean record the rule finds about nothing (0.01 expected).
  EXPECT_LE(ScanOutliers(clean).count, 2);

  std::vector<double> robust = dirty;
  EXPECT_EQ(CleanOutliers(robust, scan), scan.count);

  const FitResult f_clean = FitWhiteGm(clean);
  const FitResult f_robust = FitWhiteGm(robust);
  const FitResult f_classical = FitWhiteGm(dirty);
  // N: the clean fit's statistical spread at n = 2e6 is ~0.1 %; imputing 1 % of
  // the samples moves it by about that much. sigma and T: their spread at L = 200 T
  // is ~10 % and ~25 % (q95); the two fits share 99 % of the samples.
  EXPECT_NEAR(f_robust.model.white->value / f_clean.model.white->value, 1.0, 0.005);
  const auto& gc = f_clean.model.gauss_markov[0];
  const auto& gr = f_robust.model.gauss_markov[0];
  EXPECT_NEAR(gr.sigma.value / gc.sigma.value, 1.0, 0.05);
  EXPECT_NEAR(gr.correlation_time_s.value / gc.correlation_time_s.value, 1.0, 0.10);
  // The classical analysis counts the outliers as white noise: N ~ sqrt(1 + 25) x.
  EXPECT_GT(f_classical.model.white->value / f_clean.model.white->value, 4.0);
}

TEST(Resolution, FindsTheLsbOfQuantizedSamples) {
  const double lsb = 0.05 * 3.14159265358979323846 / 180.0;  // ADIS16405 gyro: 0.05 deg/s
  std::vector<double> y;
  Xoshiro256 rng(3, 1);
  for (int i = 0; i < 100000; ++i) y.push_back(std::round((rng.Uniform() - 0.5) * 40.0) * lsb);
  const Resolution r = EstimateResolution(y);
  EXPECT_TRUE(r.quantized);
  EXPECT_NEAR(r.lsb / lsb, 1.0, 1e-9);
  EXPECT_EQ(r.distinct, 41);
  std::vector<double> smooth;
  for (int i = 0; i < 100000; ++i) smooth.push_back(rng.Uniform());
  EXPECT_FALSE(EstimateResolution(smooth).quantized);
}

}  // namespace
}  // namespace sn
