#include "detection/heatmap_conditioning.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::detection {
namespace {

// 360 one-degree bins: a 3-bin peak of 0.9 at bin 40, a 60-bin plateau of 0.7 at bins 200..259
// and 0.3 elsewhere.
BearingHeatmap PeakAndPlateau() {
  BearingHeatmap h(1, 360);
  for (double& v : h.values) v = 0.3;
  for (int b = 39; b <= 41; ++b) h.values[b] = 0.9;
  for (int b = 200; b < 260; ++b) h.values[b] = 0.7;
  return h;
}

TEST(WhiteTopHat, KeepsPeaksNarrowerThanTheWindowAndRemovesPlateaus) {
  BearingHeatmap h = PeakAndPlateau();
  WhiteTopHat(h, DegToRad(15.0));
  EXPECT_NEAR(h.values[40], 0.6, 1e-12);   // the peak above its surroundings.
  EXPECT_NEAR(h.values[230], 0.0, 1e-12);  // the plateau's middle.
  EXPECT_NEAR(h.values[100], 0.0, 1e-12);  // the floor.
}

TEST(WhiteTopHat, WrapsAroundTheSeam) {
  BearingHeatmap h(1, 360);
  h.values[0] = 1.0;
  h.values[359] = 1.0;
  WhiteTopHat(h, DegToRad(15.0));
  EXPECT_EQ(h.values[0], 1.0);
  EXPECT_EQ(h.values[359], 1.0);
}

TEST(StretchContrast, MapsTheMedianToZeroAndTheTopToOne) {
  BearingHeatmap h = PeakAndPlateau();
  StretchContrast(h);
  EXPECT_NEAR(h.values[100], 0.0, 1e-12);
  EXPECT_NEAR(h.values[40], 1.0, 1e-12);
  EXPECT_NEAR(h.values[230], (0.7 - 0.3) / (0.9 - 0.3), 1e-12);
  BearingHeatmap t = PeakAndPlateau();
  StretchContrast(t, 0.5);  // a threshold as the top: 0.7 and 0.9 saturate.
  EXPECT_NEAR(t.values[230], 1.0, 1e-12);
  BearingHeatmap below = PeakAndPlateau();
  StretchContrast(below, 0.2);  // a top not above the median: nothing there.
  EXPECT_EQ(*std::max_element(below.values.begin(), below.values.end()), 0.0);
}

TEST(ConditionHeatmaps, TakesEachClassesThresholdForTheThresholdStretch) {
  std::vector<BearingHeatmap> heatmaps = {PeakAndPlateau(), PeakAndPlateau()};
  ConditionHeatmaps(heatmaps, {"clock", "bin"},
                    {.tophat_width = 0.0, .stretch = ContrastStretch::kToThreshold},
                    {{"clock", 0.9}}, 0.7);
  EXPECT_NEAR(heatmaps[0].values[230], (0.7 - 0.3) / (0.9 - 0.3), 1e-12);  // clock: 0.9.
  EXPECT_NEAR(heatmaps[1].values[230], 1.0, 1e-12);                        // default: 0.7.
}

TEST(ContrastStretch, ParsesItsNamesAndRejectsOthersNamingTheFlag) {
  EXPECT_EQ(ParseContrastStretch("threshold", "--soft-stretch"), ContrastStretch::kToThreshold);
  EXPECT_EQ(ToString(ContrastStretch::kToMaximum), "max");
  try {
    ParseContrastStretch("median", "--soft-stretch");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("--soft-stretch = median: expected max"));
  }
}

}  // namespace
}  // namespace semloc::detection
