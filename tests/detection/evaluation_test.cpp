#include "detection/evaluation.h"

#include <gtest/gtest.h>

#include "core/angles.h"

namespace semloc::detection {
namespace {

TEST(AreaUnderRoc, IsOneForPerfectRankingAndHalfForTies) {
  EXPECT_DOUBLE_EQ(AreaUnderRoc({0.1, 0.2, 0.8, 0.9}, {false, false, true, true}), 1.0);
  EXPECT_DOUBLE_EQ(AreaUnderRoc({0.5, 0.5, 0.5}, {false, true, false}), 0.5);
  EXPECT_DOUBLE_EQ(AreaUnderRoc({0.9, 0.1}, {false, true}), 0.0);
}

TEST(FindPeaks, KeepsWindowMaximaAboveHalfTheLargest) {
  BearingHeatmap h(1, 360);
  h.values[10] = 1.0;
  h.values[12] = 0.9;  // within 3 degrees of a larger value.
  h.values[100] = 0.6;
  h.values[200] = 0.4;  // below half the largest.
  h.values[359] = 0.7;  // neighbours across the seam are 0 and bin 0.
  const std::vector<int> peaks = FindPeaks(h, {});
  EXPECT_EQ(peaks, (std::vector<int>{10, 100, 359}));
}

TEST(ClassEvaluator, CountsRecallFalsePeaksAndIgnoresIneligibleLandmarks) {
  BearingHeatmap h(1, 360);
  h.values[h.BinOfBearing(DegToRad(10))] = 1.0;   // at an eligible landmark.
  h.values[h.BinOfBearing(DegToRad(-90))] = 0.8;  // at a far landmark: neither.
  h.values[h.BinOfBearing(DegToRad(120))] = 0.7;  // nowhere: a false peak.
  ClassEvaluator evaluator;
  evaluator.AddPanorama(h, {{DegToRad(11), true}, {DegToRad(-90), false}, {DegToRad(60), true}});
  const ClassEvalResult r = evaluator.Result();
  EXPECT_EQ(r.n_landmarks, 2);
  EXPECT_DOUBLE_EQ(r.recall, 0.5);
  EXPECT_EQ(r.n_false_peaks, 1);
  EXPECT_DOUBLE_EQ(r.false_peaks_per_panorama, 1.0);
  EXPECT_GT(r.auc, 0.5);
}

}  // namespace
}  // namespace semloc::detection
