#include "core/bearing_heatmap.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/angles.h"

namespace semloc {
namespace {

TEST(BearingHeatmap, BinCentresFollowTheDesignConvention) {
  const BearingHeatmap heatmap(1, 360);
  EXPECT_NEAR(heatmap.BearingOfBin(0), -kPi + kTwoPi * 0.5 / 360, 1e-12);
  EXPECT_NEAR(heatmap.BearingOfBin(180), DegToRad(0.5), 1e-12);
  for (int i = 0; i < 360; ++i) EXPECT_EQ(heatmap.BinOfBearing(heatmap.BearingOfBin(i)), i);
}

TEST(BearingHeatmap, BinOfBearingWrapsAnyAngle) {
  const BearingHeatmap heatmap(1, 8);
  EXPECT_EQ(heatmap.BinOfBearing(kPi), 0);  // +pi is -pi.
  EXPECT_EQ(heatmap.BinOfBearing(-kPi), 0);
  EXPECT_EQ(heatmap.BinOfBearing(kPi - 1e-9), 7);
  EXPECT_EQ(heatmap.BinOfBearing(kTwoPi + 0.1), heatmap.BinOfBearing(0.1));
}

TEST(BearingHeatmap, ValidateRejectsValuesOutsideUnitInterval) {
  BearingHeatmap heatmap(1, 4);
  EXPECT_EQ(heatmap.Validate(), "");
  heatmap.values[2] = 1.5;
  EXPECT_THAT(heatmap.Validate(), ::testing::HasSubstr("values[2] = 1.5: must be in [0, 1]"));
  EXPECT_THAT(BearingHeatmap().Validate(), ::testing::HasSubstr("empty"));
}

}  // namespace
}  // namespace semloc
