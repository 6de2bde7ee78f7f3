// The nominal sample rate from a measured one (lib/sample_rate.h), and the
// reader's use of it with time stamps (lib/recording.h). The rates are data
// sheet output rates: 200 Hz (e.g. PX4's IMU topics), ADIS16405's 819.2 SPS,
// LSM6DS's 833 Hz (6.66 kHz / 8, 833.33 Hz exactly).
#include "lib/sample_rate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace sn {
namespace {

TEST(NominalRate, IsTheNearestRoundValueWithinTheTolerance) {
  EXPECT_EQ(NominalRate(199.995), 200.0);   // 25 ppm
  EXPECT_EQ(NominalRate(200.08), 200.0);    // 400 ppm
  EXPECT_EQ(NominalRate(819.19), 819.2);    // 12 ppm from 819.2, 232 ppm from 819: the nearer
  EXPECT_EQ(NominalRate(833.3333), 833.0);  // 400 ppm
  EXPECT_EQ(NominalRate(1000.3), 1000.0);
  EXPECT_EQ(NominalRate(2048.1), 2048.0);
  EXPECT_EQ(NominalRate(0.99999), 1.0);
  EXPECT_EQ(NominalRate(12.5), 12.5);
}

TEST(NominalRate, LeavesAClockErrorOrANonRoundRateAsMeasured) {
  EXPECT_FALSE(NominalRate(196.1));    // 1.95 % below 200, 510 ppm from 196
  EXPECT_FALSE(NominalRate(200.2));    // 0.1 %: beyond 0.05 %
  EXPECT_FALSE(NominalRate(1666.67));  // 0.2 % from 1670, 1.7 % from 1638.4
  EXPECT_FALSE(NominalRate(std::nan("")));
  EXPECT_FALSE(NominalRate(-200.0));
  EXPECT_FALSE(NominalRate(0.0));
  EXPECT_EQ(NominalRate(200.2, 2e-3), 200.0);  // a wider stated tolerance
}

TEST(NominalRate, TheNoteSaysHowFarAClockErrorLies) {
  EXPECT_EQ(RateErrorNote(199.995), "");
  const std::string note = RateErrorNote(196.1);
  EXPECT_NE(note.find("1.95 % below 200 Hz"), std::string::npos) << note;
  EXPECT_NE(note.find("the measured rate is used"), std::string::npos) << note;
  EXPECT_NE(RateErrorNote(203.5).find("above 200 Hz"), std::string::npos);
}

}  // namespace
// A rate just outside the range is printed with the digits that show it is
// outside: not "1e+09 Hz; required between 1e-06 and 1e+09 Hz".
TEST(CheckSampleRate, ARefusedRateIsPrintedOutsideTheRange) {
  EXPECT_TRUE(CheckSampleRate(kMaxSampleRateHz, "r").has_value());
  EXPECT_TRUE(CheckSampleRate(kMinSampleRateHz, "r").has_value());
  const double just_above = std::nextafter(kMaxSampleRateHz, 2 * kMaxSampleRateHz);
  const auto above = CheckSampleRate(just_above, "rec.h5: /gyro");
  ASSERT_FALSE(above.has_value());
  EXPECT_EQ(above.error().message,
            "rec.h5: /gyro: sample rate 1000000000.0000001 Hz; required between 1e-06 and 1e+09 Hz");
  const auto below = CheckSampleRate(std::nextafter(kMinSampleRateHz, 0.0), "r");
  ASSERT_FALSE(below.has_value());
  EXPECT_EQ(below.error().message, "r: sample rate 9.999999999999997e-07 Hz; required between 1e-06 and 1e+09 Hz");
  const auto huge = CheckSampleRate(2e9, "r");
  ASSERT_FALSE(huge.has_value());
  EXPECT_EQ(huge.error().message, "r: sample rate 2e+09 Hz; required between 1e-06 and 1e+09 Hz");
  EXPECT_FALSE(CheckSampleRate(std::nan(""), "r").has_value());
}

}  // namespace sn
