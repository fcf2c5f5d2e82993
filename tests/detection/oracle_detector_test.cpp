#include "detection/oracle_detector.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace semloc::detection {
namespace {

FrameAnnotations OneClockAt(double bearing, double range_m, double visible_fraction) {
  FrameAnnotations frame;
  LandmarkAnnotation clock;
  clock.instance_id = 1;
  clock.class_name = "clock";
  clock.bearing = bearing;
  clock.range_m = range_m;
  clock.visible_fraction = visible_fraction;
  frame.landmarks.push_back(clock);
  return frame;
}

OracleDetectorOptions Exact() {
  OracleDetectorOptions options;
  options.bearing_sigma = 0.0;
  options.miss_base = 0.0;
  options.miss_per_m = 0.0;
  options.miss_occlusion = 0.0;
  return options;
}

TEST(OracleDetector, WithoutErrorsReportsEveryVisibleLandmarkAtItsBearing) {
  OracleDetector detector(Exact(), {"trashcan", "clock"});
  std::mt19937_64 rng(1);
  const LabelledBearings b = detector.DetectBearings(OneClockAt(0.7, 10.0, 1.0), rng);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].class_id, 2);
  EXPECT_DOUBLE_EQ(b[0].bearing, 0.7);
  EXPECT_TRUE(detector.DetectBearings(OneClockAt(0.7, 25.0, 1.0), rng).empty());  // > 20 m.
  EXPECT_TRUE(detector.DetectBearings(OneClockAt(0.7, 5.0, 0.0), rng).empty());   // hidden.
}

TEST(OracleDetector, BearingNoiseHasTheRequestedStandardDeviation) {
  OracleDetectorOptions options = Exact();
  options.bearing_sigma = DegToRad(2.0);
  OracleDetector detector(options, {"clock"});
  std::mt19937_64 rng(2);
  double sum2 = 0.0;
  constexpr int kFrames = 20000;
  for (int i = 0; i < kFrames; ++i) {
    const double e = detector.DetectBearings(OneClockAt(0.0, 5.0, 1.0), rng).at(0).bearing;
    sum2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(sum2 / kFrames), DegToRad(2.0), DegToRad(0.05));
}

TEST(OracleDetector, MissesMoreOftenFartherAndWhenOccluded) {
  OracleDetectorOptions options;  // defaults: 5 % + 1 %/m + (1 - visible fraction).
  OracleDetector detector(options, {"clock"});
  std::mt19937_64 rng(3);
  auto rate = [&](double range_m, double visible) {
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
      hits += detector.DetectBearings(OneClockAt(0.0, range_m, visible), rng).size();
    }
    return hits / 20000.0;
  };
  EXPECT_NEAR(rate(5.0, 1.0), 1.0 - 0.10, 0.01);
  EXPECT_NEAR(rate(15.0, 1.0), 1.0 - 0.20, 0.01);
  EXPECT_NEAR(rate(5.0, 0.6), 1.0 - 0.50, 0.015);
}

TEST(OracleDetector, HallucinatesAndConfusesClassesAtTheRequestedRates) {
  OracleDetectorOptions options = Exact();
  options.hallucinations_per_frame = 2.0;
  options.confusion_probability = 0.3;
  OracleDetector detector(options, {"trashcan", "clock", "payphone"});
  std::mt19937_64 rng(4);
  int total = 0, confused = 0;
  constexpr int kFrames = 10000;
  for (int i = 0; i < kFrames; ++i) {
    const LabelledBearings b = detector.DetectBearings(OneClockAt(0.0, 5.0, 1.0), rng);
    total += b.size();
    confused += b.at(0).class_id != 2;
  }
  EXPECT_NEAR((total - kFrames) / double(kFrames), 2.0, 0.05);
  EXPECT_NEAR(confused / double(kFrames), 0.3, 0.015);
}

TEST(OracleDetector, SameSeedGivesTheSameDetections) {
  OracleDetectorOptions options;
  options.hallucinations_per_frame = 1.0;
  OracleDetector detector(options, {"clock"});
  std::mt19937_64 a(9), b(9);
  for (int i = 0; i < 50; ++i) {
    const auto x = detector.DetectHeatmaps(OneClockAt(0.3, 8.0, 0.9), a);
    const auto y = detector.DetectHeatmaps(OneClockAt(0.3, 8.0, 0.9), b);
    ASSERT_EQ(x[0].values, y[0].values);
  }
}

TEST(OracleDetector, RejectsBadOptionsAndUnknownClasses) {
  OracleDetectorOptions options;
  options.num_bins = 0;
  options.miss_base = 2.0;
  EXPECT_THAT([&] { OracleDetector(options, {"clock"}); },
              ::testing::ThrowsMessage<InputError>(
                  ::testing::HasSubstr("OracleDetectorOptions.miss_base = 2: must be in [0, 1]\n"
                                       "OracleDetectorOptions.num_bins = 0: must be >= 1")));
  OracleDetector detector(OracleDetectorOptions{}, {"trashcan"});
  std::mt19937_64 rng(1);
  EXPECT_THROW(detector.DetectBearings(OneClockAt(0.0, 1.0, 1.0), rng), InputError);
}

}  // namespace
}  // namespace semloc::detection
