// The NBS14 test suite (NIST SP 1065 pp. 107-108; W. J. Riley, "The calculation
// of time domain frequency stability", Table III; values in
// NIST SP 1065 (Riley 2008) test-suite tables, cross-checked with independent
// 10-digit computations). The published values have 7 significant digits; the
// upstream tolerance is 1e-4 relative, which we keep (it is loose only against
// the rounding of the table itself).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/allan_kernels.h"

namespace sn {
namespace {

constexpr double kTol = 1e-4;

// README 3.1: n[0] = 1234567890, n[i+1] = 16807 n[i] mod (2^31 - 1), y = n / (2^31 - 1).
std::vector<double> Nbs14ThousandPoint() {
  std::vector<double> y;
  std::int64_t n = 1234567890;
  for (int i = 0; i < 1000; ++i) {
    y.push_back(static_cast<double>(n) / 2147483647.0);
    n = (16807 * n) % 2147483647;
  }
  return y;
}

TEST(Nbs14, RecurrenceMatchesTheCheckValues) {
  std::int64_t n = 1234567890;
  n = (16807 * n) % 2147483647;
  EXPECT_EQ(n, 395529916);
  n = (16807 * n) % 2147483647;
  EXPECT_EQ(n, 1209410747);
  n = (16807 * n) % 2147483647;
  EXPECT_EQ(n, 633705974);
  const std::vector<double> y = Nbs14ThousandPoint();
  EXPECT_NEAR(AccurateMean(y), 0.4897744629, 1e-10);  // README: mean to 10 digits
}

struct Expected3 {
  AllanStatistic statistic;
  double at1, at10, at100;
};

// README 3.1 table (TOTDEV: SP 1065's doubly reflected TOTVAR).
const Expected3 kThousand[] = {
    {AllanStatistic::kNonOverlapping, 2.922319e-01, 9.965736e-02, 3.897804e-02},
    {AllanStatistic::kOverlapping, 2.922319e-01, 9.159953e-02, 3.241343e-02},
    {AllanStatistic::kModified, 2.922319e-01, 6.172376e-02, 2.170921e-02},
    {AllanStatistic::kOverlappingHadamard, 2.943883e-01, 9.581083e-02, 3.237638e-02},
    {AllanStatistic::kTotal, 2.922319e-01, 9.134743e-02, 3.406530e-02},
};

void CheckThousand(bool phase_input) {
  std::vector<double> data = Nbs14ThousandPoint();
  if (phase_input) {  // x = [0, cumsum(y)] (tau0 = 1), 1001 points
    std::vector<double> x(1, 0.0);
    long double acc = 0.0L;
    for (double v : data) x.push_back(static_cast<double>(acc += v));
    data = x;
  }
  for (const Expected3& e : kThousand) {
    SCOPED_TRACE(std::string(AllanStatisticName(e.statistic)) + (phase_input ? " phase" : " freq"));
    AllanOptions options;
    options.statistic = e.statistic;
    options.phase_input = phase_input;
    options.averaging_factors = {1, 10, 100};
    options.compute_intervals = false;
    auto curve = ComputeAllanCurve(data, 1.0, options);
    ASSERT_TRUE(curve.has_value()) << curve.error().message;
    ASSERT_EQ(curve->size(), 3u);
    EXPECT_NEAR(curve->deviation[0] / e.at1, 1.0, kTol);
    EXPECT_NEAR(curve->deviation[1] / e.at10, 1.0, kTol);
    EXPECT_NEAR(curve->deviation[2] / e.at100, 1.0, kTol);
  }
}

TEST(Nbs14, ThousandPointTableFromFrequencyData) { CheckThousand(false); }
TEST(Nbs14, ThousandPointTableFromPhaseData) { CheckThousand(true); }

// README 3.2: the 10-point set. m = 2 on 9 samples is beyond the stop ratios
// (e.g. n/5 for ADEV), so the kernels are called directly, as the table does.
TEST(Nbs14, TenPointTableFromFrequencyAndPhaseData) {
  const std::vector<double> y = {892, 809, 823, 798, 671, 644, 883, 903, 677};
  const std::vector<double> x_published = {0.00000,  103.11111, 123.22222, 157.33333, 166.44444,
                                           48.55555, -96.33333, -2.22222,  111.88889, 0.00000};
  std::vector<double> x(y.size() + 1);
  BuildPhaseFromRate(y, x);
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_NEAR(x[i], x_published[i], 1e-5);  // 5 decimals
  struct Row {
    AllanStatistic statistic;
    double at1, at2;
  };
  const Row rows[] = {
      {AllanStatistic::kNonOverlapping, 91.22945, 115.8082}, {AllanStatistic::kOverlapping, 91.22945, 85.95287},
      {AllanStatistic::kModified, 91.22945, 74.78849},       {AllanStatistic::kOverlappingHadamard, 70.80607, 85.61487},
      {AllanStatistic::kTotal, 91.22945, 93.90379},  // SP 1065 p. 107
  };
  const long long ms[] = {1, 2};
  for (const Row& r : rows) {
    SCOPED_TRACE(std::string(AllanStatisticName(r.statistic)));
    for (const std::vector<double>* phase : {static_cast<const std::vector<double>*>(&x), &x_published}) {
      double var[2];
      AllanVariances(r.statistic, *phase, ms, var);
      EXPECT_NEAR(std::sqrt(var[0]) / r.at1, 1.0, kTol);
      EXPECT_NEAR(std::sqrt(var[1]) / r.at2, 1.0, kTol);
    }
  }
}

}  // namespace
}  // namespace sn
