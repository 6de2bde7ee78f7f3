// Tau grids, the stop-ratio clipping rule and the enum <-> string tables.
// (That the grids equal Stable32's on every reference file is checked in
// allan_stable32_test.cc.)
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analyzers/allan_deviation.h"
#include "analyzers/allan_statistic.h"
#include "analyzers/tau_grid.h"

namespace sn {
namespace {

using V = std::vector<long long>;

TEST(TauGrid, OctaveStopsAtTheStatisticsStopRatio) {
  // n = 1000: OADEV m <= 250 -> 1..128; ADEV m <= 200 -> 1..128; TOTDEV m <= 500 -> 1..256.
  auto oadev = MakeTauGrid(TauGridKind::kOctave, 0, AllanStatistic::kOverlapping, 1000);
  ASSERT_TRUE(oadev.has_value());
  EXPECT_EQ(oadev->m, (V{1, 2, 4, 8, 16, 32, 64, 128}));
  EXPECT_EQ(oadev->max_m, 250);
  EXPECT_EQ(oadev->clipped, 2);  // 256 and 512 (both < n) dropped
  EXPECT_EQ(oadev->first_clipped, 256);
  auto totdev = MakeTauGrid(TauGridKind::kOctave, 0, AllanStatistic::kTotal, 1000);
  EXPECT_EQ(totdev->m.back(), 256);
  EXPECT_EQ(MakeTauGrid(TauGridKind::kOctave, 0, AllanStatistic::kNonOverlapping, 1000)->max_m, 200);
}

TEST(TauGrid, DecadeIsOneTwoFourPerDecade) {
  auto grid = MakeTauGrid(TauGridKind::kDecade, 0, AllanStatistic::kOverlapping, 100000);
  ASSERT_TRUE(grid.has_value());
  EXPECT_EQ(grid->m, (V{1, 2, 4, 10, 20, 40, 100, 200, 400, 1000, 2000, 4000, 10000, 20000}));
  EXPECT_EQ(grid->clipped, 1);  // 40000 > 25000
}

TEST(TauGrid, PerDecadeIsLogSpacedUniqueIntegers) {
  auto grid = MakeTauGrid(TauGridKind::kPerDecade, 10, AllanStatistic::kOverlapping, 4000);
  ASSERT_TRUE(grid.has_value());
  // round(10^(k/10)): 1 1 2 2 3 3 4 5 6 8 10 13 16 20 25 32 40 50 63 79 100 ... 794 1000
  EXPECT_EQ(grid->m, (V{1,  2,  3,  4,   5,   6,   8,   10,  13,  16,  20,  25,  32,  40,
                        50, 63, 79, 100, 126, 158, 200, 251, 316, 398, 501, 631, 794, 1000}));
  for (std::size_t k = 1; k < grid->m.size(); ++k) EXPECT_GT(grid->m[k], grid->m[k - 1]);
  auto three = MakeTauGrid(TauGridKind::kPerDecade, 3, AllanStatistic::kOverlapping, 4000);
  EXPECT_EQ(three->m, (V{1, 2, 5, 10, 22, 46, 100, 215, 464, 1000}));
}

TEST(TauGrid, AllIsEveryFactorUpToTheBound) {
  auto grid = MakeTauGrid(TauGridKind::kAll, 0, AllanStatistic::kOverlapping, 40);
  ASSERT_TRUE(grid.has_value());
  EXPECT_EQ(grid->m, (V{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(grid->clipped, 29);  // 11..39
}

TEST(TauGrid, RejectsRecordsTooShortAndBadArguments) {
  auto short_record = MakeTauGrid(TauGridKind::kOctave, 0, AllanStatistic::kOverlapping, 3);
  ASSERT_FALSE(short_record.has_value());
  EXPECT_EQ(short_record.error().code, ErrorCode::kInput);
  EXPECT_NE(short_record.error().message.find("too few"), std::string::npos);
  EXPECT_EQ(MakeTauGrid(TauGridKind::kPerDecade, 0, AllanStatistic::kOverlapping, 100).error().code, ErrorCode::kUsage);
  auto factors = MakeTauGridFromFactors({10, 1, 1, 300, 2}, AllanStatistic::kOverlapping, 1000);
  ASSERT_TRUE(factors.has_value());
  EXPECT_EQ(factors->m, (V{1, 2, 10}));
  EXPECT_EQ(factors->clipped, 1);
  EXPECT_EQ(factors->first_clipped, 300);
  EXPECT_FALSE(MakeTauGridFromFactors({0, 1}, AllanStatistic::kOverlapping, 1000).has_value());
  EXPECT_FALSE(MakeTauGridFromFactors({300}, AllanStatistic::kOverlapping, 1000).has_value());
}

TEST(TauGrid, ParsesTheCliSpelling) {
  int k = 0;
  EXPECT_EQ(*ParseTauGrid("octave", &k), TauGridKind::kOctave);
  EXPECT_EQ(*ParseTauGrid("decade", &k), TauGridKind::kDecade);
  EXPECT_EQ(*ParseTauGrid("all", &k), TauGridKind::kAll);
  EXPECT_EQ(*ParseTauGrid("10", &k), TauGridKind::kPerDecade);
  EXPECT_EQ(k, 10);
  for (const char* bad : {"", "0", "-3", "ten", "10x", "octaves"}) {
    auto r = ParseTauGrid(bad, &k);
    ASSERT_FALSE(r.has_value()) << bad;
    EXPECT_EQ(r.error().code, ErrorCode::kUsage);
  }
}

TEST(AllanStatistic, NamesRoundTripAndTermCountsFollowSp1065) {
  for (AllanStatistic s : AllAllanStatistics()) {
    EXPECT_EQ(*ParseAllanStatistic(AllanStatisticName(s)), s);
  }
  EXPECT_EQ(AllanStatisticName(AllanStatistic::kOverlapping), "oadev");
  EXPECT_EQ(ParseAllanStatistic("hdev").error().code, ErrorCode::kUsage);
  // PHASE.DAT (N = 1001) at m = 2: Stable32's '#' column.
  EXPECT_EQ(TermCount(AllanStatistic::kNonOverlapping, 1001, 2), 499);
  EXPECT_EQ(TermCount(AllanStatistic::kOverlapping, 1001, 2), 997);
  EXPECT_EQ(TermCount(AllanStatistic::kModified, 1001, 2), 996);
  EXPECT_EQ(TermCount(AllanStatistic::kOverlappingHadamard, 1001, 2), 995);
  EXPECT_EQ(TermCount(AllanStatistic::kTotal, 1001, 2), 999);
  EXPECT_EQ(TermCount(AllanStatistic::kOverlapping, 1001, 501), 0);
}

TEST(AllanCurve, ReportsClippingAndRejectsBadInput) {
  std::vector<double> y(1000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = (i * 7919 % 1000) / 1000.0;
  AllanOptions options;
  AllanSummary summary;
  auto curve = ComputeAllanCurve(y, 10.0, options, &summary);
  ASSERT_TRUE(curve.has_value());
  EXPECT_EQ(curve->m.back(), 128);
  EXPECT_DOUBLE_EQ(curve->tau_s.back(), 12.8);
  EXPECT_EQ(summary.grid.clipped, 2);
  EXPECT_NE(summary.clip_message.find("25.6 s"), std::string::npos) << summary.clip_message;
  EXPECT_NE(summary.clip_message.find("n/4"), std::string::npos) << summary.clip_message;
  EXPECT_EQ(curve->edf.size(), curve->size());
  EXPECT_EQ(curve->alpha.size(), curve->size());

  y[500] = std::nan("");
  auto nan = ComputeAllanCurve(y, 10.0, options);
  ASSERT_FALSE(nan.has_value());
  EXPECT_EQ(nan.error().code, ErrorCode::kInput);
  y[500] = 0.5;
  EXPECT_EQ(ComputeAllanCurve(y, 0.0, options).error().code, ErrorCode::kInput);  // the rate is data
  options.confidence = 1.0;
  EXPECT_EQ(ComputeAllanCurve(y, 10.0, options).error().code, ErrorCode::kUsage);
  options.confidence = 0.683;
  options.alpha_override = {0, 0};
  EXPECT_EQ(ComputeAllanCurve(y, 10.0, options).error().code, ErrorCode::kUsage);
}

}  // namespace
}  // namespace sn
