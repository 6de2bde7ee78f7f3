// The project's one unit classifier (lib/units.h) against the definitions:
// 1 deg = pi/180 rad, 1 h = 3600 s, g = 9.80665 m/s^2 (CGPM 1901).
#include "lib/units.h"

#include <gtest/gtest.h>

#include <numbers>

namespace sn {
namespace {

TEST(Units, ClassifiesTheCommonImuUnitsWithTheirSiFactor) {
  const double deg = std::numbers::pi / 180.0;
  struct Row {
    const char* text;
    Quantity quantity;
    double to_si;
  };
  const Row rows[] = {
      {"rad/s", Quantity::kAngularRate, 1.0},        {"mrad/s", Quantity::kAngularRate, 1e-3},
      {"rad/h", Quantity::kAngularRate, 1.0 / 3600}, {"deg/s", Quantity::kAngularRate, deg},
      {"DPS", Quantity::kAngularRate, deg},          {"deg/h", Quantity::kAngularRate, deg / 3600},
      {"\xc2\xb0/s", Quantity::kAngularRate, deg},   {"m/s^2", Quantity::kAcceleration, 1.0},
      {"m/s2", Quantity::kAcceleration, 1.0},        {"m/s\xc2\xb2", Quantity::kAcceleration, 1.0},
      {"g", Quantity::kAcceleration, 9.80665},       {"mg", Quantity::kAcceleration, 9.80665e-3},
      {"ug", Quantity::kAcceleration, 9.80665e-6},   {"\xc2\xb5g", Quantity::kAcceleration, 9.80665e-6},
  };
  for (const Row& r : rows) {
    const UnitScale u = ClassifyUnits(r.text);
    EXPECT_EQ(u.quantity, r.quantity) << r.text;
    EXPECT_DOUBLE_EQ(u.to_si, r.to_si) << r.text;
  }
  for (const char* other : {"V", "counts", "rad", "m/s", ""})
    EXPECT_EQ(ClassifyUnits(other).quantity, Quantity::kOther) << other;
}

}  // namespace
}  // namespace sn

namespace sn {
namespace {

TEST(Units, SplitsANumberFromItsUnit) {
  auto a = SplitNumberAndUnit("3h");
  ASSERT_TRUE(a.has_value());
  EXPECT_DOUBLE_EQ(a->value, 3.0);
  EXPECT_EQ(a->unit, "h");
  auto b = SplitNumberAndUnit("0.3 deg/sqrt(h)");
  ASSERT_TRUE(b.has_value());
  EXPECT_DOUBLE_EQ(b->value, 0.3);
  EXPECT_EQ(b->unit, "deg/sqrt(h)");
  auto c = SplitNumberAndUnit("1e-3");
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->unit, "");
  EXPECT_FALSE(SplitNumberAndUnit("h3").has_value());
  EXPECT_FALSE(SplitNumberAndUnit("inf h").has_value());
  EXPECT_FALSE(SplitNumberAndUnit("nan").has_value());
  EXPECT_FALSE(SplitNumberAndUnit("").has_value());
}

}  // namespace
}  // namespace sn
