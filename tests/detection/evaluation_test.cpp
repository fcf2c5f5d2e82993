#include "detection/evaluation.h"

#include <gtest/gtest.h>

#include "core/angles.h"
#include "core/error.h"
#include "detection/templates.h"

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

TEST(ChooseHardThreshold, PicksTheLowestThresholdWithTheBestF1) {
  // Panorama 0: the landmark at 10 deg scores 0.8, clutter at 100 deg 0.6; panorama 1: the
  // landmark at -50 deg scores 0.7. Thresholds in (0.6, 0.7] find both and nothing else: F1 = 1.
  BearingHeatmap a(1, 360), b(1, 360);
  a.values[a.BinOfBearing(DegToRad(10))] = 0.8;
  a.values[a.BinOfBearing(DegToRad(100))] = 0.6;
  b.values[b.BinOfBearing(DegToRad(-50))] = 0.7;
  const ThresholdChoice c = ChooseHardThreshold(
      {a, b}, {{{DegToRad(10), true}}, {{DegToRad(-50), true}}}, HardDetectorOptions{});
  EXPECT_NEAR(c.threshold, 0.61, 1e-9);
  EXPECT_DOUBLE_EQ(c.f1, 1.0);
  EXPECT_EQ(c.true_positives, 2);
  EXPECT_EQ(c.false_positives, 0);
  EXPECT_EQ(c.false_negatives, 0);
  EXPECT_THROW(ChooseHardThreshold({a}, {}, HardDetectorOptions{}), InputError);
}

TEST(ElevationBandOfHeights, SpansTheCornersOfHeightAndDistance) {
  // A centre 0.4 m up seen by a camera 1.6 m up from 8..20 m: atan(-1.2/8) .. atan(-1.2/20).
  const ElevationBand band = ElevationBandOfHeights({0.4, 0.4}, 1.6, 8.0, 20.0, 0.01);
  EXPECT_NEAR(band.min_elevation, std::atan2(-1.2, 8.0) - 0.01, 1e-12);
  EXPECT_NEAR(band.max_elevation, std::atan2(-1.2, 20.0) + 0.01, 1e-12);
  // Above the camera the nearest distance gives the highest elevation.
  const ElevationBand high = ElevationBandOfHeights({5.0, 6.0}, 1.6, 8.0, 20.0, 0.0);
  EXPECT_NEAR(high.min_elevation, std::atan2(3.4, 20.0), 1e-12);
  EXPECT_NEAR(high.max_elevation, std::atan2(4.4, 8.0), 1e-12);
  EXPECT_THROW(ElevationBandOfHeights({1.0, 0.5}, 1.6, 8.0, 20.0, 0.0), InputError);
  EXPECT_THROW(ElevationBandOfHeights({0.5, 1.0}, 1.6, 0.0, 20.0, 0.0), InputError);
}

TEST(BandedBearingHeatmap, TakesColumnMaximaOnlyInsideTheBand) {
  PanoramaCamera camera;
  camera.width = 64;
  camera.height = 32;
  ClassHeatmaps maps;
  maps.class_id = 2;
  maps.heatmap = ImageF32(16, 8, 1);       // 4 px blocks.
  const int low_row = 6, horizon_row = 4;  // block rows below and at the horizon.
  maps.heatmap.data[low_row * 16 + 3] = 0.9f;
  maps.heatmap.data[horizon_row * 16 + 10] = 0.5f;
  const double low = camera.ElevationOfY((low_row + 0.5) * 4);
  const BearingHeatmap only_low =
      BandedBearingHeatmap(maps, camera, 4, {low - 0.01, low + 0.01}, 16);
  EXPECT_EQ(only_low.class_id, 2);
  EXPECT_NEAR(*std::max_element(only_low.values.begin(), only_low.values.end()), 0.9, 1e-6);
  EXPECT_EQ(std::count(only_low.values.begin(), only_low.values.end(), 0.0), 15);
  const BearingHeatmap all = BandedBearingHeatmap(maps, camera, 4, {-kPi, kPi}, 16);
  EXPECT_EQ(std::count(all.values.begin(), all.values.end(), 0.0), 14);
  EXPECT_THROW(BandedBearingHeatmap(maps, camera, 3, {-kPi, kPi}, 16), InputError);
}

}  // namespace
}  // namespace semloc::detection
