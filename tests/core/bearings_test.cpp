#include "core/bearings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/angles.h"
#include "core/error.h"

namespace semloc {
namespace {

double Max(const BearingHeatmap& h) { return *std::max_element(h.values.begin(), h.values.end()); }
int ArgMax(const BearingHeatmap& h) {
  return static_cast<int>(std::max_element(h.values.begin(), h.values.end()) - h.values.begin());
}

TEST(HeatmapsFromBearings, EachBearingIsABumpOfItsConfidenceInItsClass) {
  // Bearings on bin centres (bin i of 360 is centred at -179.5 + i degrees).
  const LabelledBearings bearings = {{1, DegToRad(30.5), 1.0}, {2, DegToRad(-89.5), 0.6}};
  const std::vector<BearingHeatmap> heatmaps =
      HeatmapsFromBearings(bearings, 3, 360, DegToRad(2.0));
  ASSERT_EQ(heatmaps.size(), 3u);
  EXPECT_EQ(heatmaps[0].class_id, 1);
  EXPECT_NEAR(Max(heatmaps[0]), 1.0, 1e-9);
  EXPECT_NEAR(heatmaps[0].BearingOfBin(ArgMax(heatmaps[0])), DegToRad(30.5), DegToRad(0.01));
  EXPECT_NEAR(Max(heatmaps[1]), 0.6, 1e-9);
  EXPECT_EQ(Max(heatmaps[2]), 0.0);  // a class nothing was seen of.
}

TEST(HeatmapsFromBearings, RejectsAClassOutsideTheMap) {
  EXPECT_THROW(HeatmapsFromBearings({{4, 0.0, 1.0}}, 3, 360, 0.03), InputError);
}

TEST(PeaksOfHeatmap, FindsSeparatedPeaksAboveTheThresholdToSubBinPrecision) {
  const LabelledBearings truth = {
      {1, DegToRad(10.3), 0.9}, {1, DegToRad(100.0), 0.4}, {1, DegToRad(-150.7), 0.8}};
  const BearingHeatmap heatmap = HeatmapsFromBearings(truth, 1, 360, DegToRad(2.0))[0];
  const LabelledBearings peaks = PeaksOfHeatmap(heatmap, 0.5, DegToRad(3.0));
  ASSERT_EQ(peaks.size(), 2u);  // the 0.4 peak is below the threshold.
  EXPECT_NEAR(peaks[0].bearing, DegToRad(-150.7), DegToRad(0.2));
  EXPECT_NEAR(peaks[1].bearing, DegToRad(10.3), DegToRad(0.2));
  EXPECT_NEAR(peaks[1].confidence, 0.9, 0.01);
}

}  // namespace
}  // namespace semloc
