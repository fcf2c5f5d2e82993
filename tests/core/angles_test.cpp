#include "core/angles.h"

#include <gtest/gtest.h>

namespace semloc {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenIntervalMinusPiToPi) {
  for (double a = -20.0; a <= 20.0; a += 0.01) {
    const double w = WrapAngle(a);
    EXPECT_GE(w, -kPi);
    EXPECT_LT(w, kPi);
    EXPECT_NEAR(std::remainder(w - a, kTwoPi), 0.0, 1e-12);
  }
}

TEST(WrapAngle, SendsPiToMinusPi) {
  EXPECT_DOUBLE_EQ(WrapAngle(kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(-kPi), -kPi);
  EXPECT_DOUBLE_EQ(WrapAngle(3 * kPi), -kPi);
}

TEST(AngleDifference, TakesTheShortWayAcrossTheSeam) {
  EXPECT_NEAR(AngleDifference(DegToRad(179), DegToRad(-179)), DegToRad(-2), 1e-12);
  EXPECT_NEAR(AngleDifference(DegToRad(-179), DegToRad(179)), DegToRad(2), 1e-12);
}

}  // namespace
}  // namespace semloc
