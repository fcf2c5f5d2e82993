#include "detection/hard_detector.h"

#include <gtest/gtest.h>

#include <numeric>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::detection {
namespace {

TEST(HardDetector, ThresholdAndNmsGiveOneFixedWidthPeakPerDetection) {
  BearingHeatmap soft(1, 360);
  soft.values[100] = 0.9;
  soft.values[102] = 0.8;  // within the 5 degree NMS radius: suppressed.
  soft.values[200] = 0.6;
  soft.values[300] = 0.3;  // below the threshold.
  HardDetectorOptions options;
  options.thresholds["clock"] = 0.5;
  const HardResult result = DetectHard({soft}, {"clock"}, options);
  ASSERT_EQ(result.detections.size(), 2u);
  EXPECT_NEAR(result.detections[0].bearing, soft.BearingOfBin(100), 1e-12);
  EXPECT_NEAR(result.detections[1].bearing, soft.BearingOfBin(200), 1e-12);
  const auto& binary = result.heatmaps[0].values;
  // 2 degree half width on 1 degree bins: 5 bins per detection.
  EXPECT_EQ(std::accumulate(binary.begin(), binary.end(), 0.0), 10.0);
  for (int i = 98; i <= 102; ++i) EXPECT_EQ(binary[i], 1.0);
  EXPECT_EQ(binary[97], 0.0);
}

TEST(HardDetector, PerClassThresholdOverridesTheDefault) {
  BearingHeatmap soft(1, 36);
  soft.values[5] = 0.4;
  HardDetectorOptions options;
  options.default_threshold = 0.5;
  EXPECT_TRUE(DetectHard({soft}, {"a"}, options).detections.empty());
  options.thresholds["a"] = 0.3;
  EXPECT_EQ(DetectHard({soft}, {"a"}, options).detections.size(), 1u);
}

TEST(HardDetector, RejectsMismatchedNamesAndBadOptions) {
  EXPECT_THROW(DetectHard({BearingHeatmap(1, 10)}, {}, {}), InputError);
  HardDetectorOptions options;
  options.default_threshold = 2.0;
  EXPECT_THROW(DetectHard({}, {}, options), InputError);
}

}  // namespace
}  // namespace semloc::detection
