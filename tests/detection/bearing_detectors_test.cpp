#include "detection/bearing_detectors.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/angles.h"
#include "core/error.h"
#include "detection/reference/random_images.h"

namespace semloc::detection {
namespace {

PanoramaCamera SmallCamera() {
  PanoramaCamera camera;
  camera.width = 256;
  camera.height = 64;
  return camera;
}

// A random panorama and, as the template, a 28 x 20 crop of it at columns 100..127: the one place
// the template matches exactly is centred at column 114.
struct Scene {
  PanoramaCamera camera = SmallCamera();
  Frame frame;
  std::vector<SoftTemplate> templates;
  double true_bearing = 0.0;

  Scene() {
    frame.panorama.camera = camera;
    frame.panorama.rgb = reference::RandomImage(camera.width, camera.height, 5, 21);
    ImageRgb8 crop(28, 20, 3);
    for (int v = 0; v < 20; ++v)
      for (int u = 0; u < 28; ++u)
        for (int c = 0; c < 3; ++c) crop.at(u, v, c) = frame.panorama.rgb.at(100 + u, 20 + v, c);
    templates = {{"box", 1, crop}};
    true_bearing = camera.BearingOfX(114.0);
  }
};

TEST(SoftBearingDetector, ReportsConditionedHeatmapsAndTheirPeaksAsBearings) {
  const Scene scene;
  SoftBearingDetectorOptions options;
  options.soft.scales = {1.0};
  SoftBearingDetector detector(options, scene.templates, scene.camera);
  EXPECT_EQ(detector.name(), "soft");
  EXPECT_TRUE(detector.needs().rgb);
  EXPECT_FALSE(detector.needs().annotations);
  const Observation observation = detector.Detect(scene.frame);
  ASSERT_EQ(observation.heatmaps.size(), 1u);
  const BearingHeatmap& h = observation.heatmaps[0];
  // Stretched: the maximum is 1, the median 0.
  EXPECT_NEAR(*std::max_element(h.values.begin(), h.values.end()), 1.0, 1e-9);
  ASSERT_FALSE(observation.bearings.empty());
  const auto best = std::max_element(observation.bearings.begin(), observation.bearings.end(),
                                     [](const LabelledBearing& a, const LabelledBearing& b) {
                                       return a.confidence < b.confidence;
                                     });
  EXPECT_EQ(best->class_id, 1);
  EXPECT_NEAR(WrapAngle(best->bearing - scene.true_bearing), 0.0, DegToRad(3.0));
  for (const LabelledBearing& b : observation.bearings) EXPECT_GE(b.confidence, 0.5);
}

TEST(HardBearingDetector, ReportsBinaryHeatmapsAndDetectionsOfConfidenceOne) {
  const Scene scene;
  SoftDetectorOptions soft;
  soft.scales = {1.0};
  HardDetectorOptions hard;
  hard.default_threshold = 0.9;
  HardBearingDetector detector(soft, hard, scene.templates, scene.camera);
  EXPECT_EQ(detector.name(), "hard");
  const Observation observation = detector.Detect(scene.frame);
  ASSERT_EQ(observation.heatmaps.size(), 1u);
  for (double v : observation.heatmaps[0].values) EXPECT_TRUE(v == 0.0 || v == 1.0);
  ASSERT_EQ(observation.bearings.size(), 1u);
  EXPECT_EQ(observation.bearings[0].confidence, 1.0);
  EXPECT_NEAR(WrapAngle(observation.bearings[0].bearing - scene.true_bearing), 0.0, DegToRad(3.0));
}

TEST(SoftBearingDetector, RejectsAFrameOfAnotherSize) {
  const Scene scene;
  SoftBearingDetector detector({}, scene.templates, scene.camera);
  Frame wrong;
  wrong.panorama.rgb = ImageRgb8(128, 64, 3);
  EXPECT_THROW(detector.Detect(wrong), InputError);
}

TEST(SoftBearingDetectorOptions, ReportsEveryViolation) {
  SoftBearingDetectorOptions options;
  options.peak_threshold = 2.0;
  options.conditioning.tophat_width = -1.0;
  const std::string errors = options.Validate();
  EXPECT_THAT(errors, ::testing::HasSubstr("peak_threshold = 2: must be in [0, 1]"));
  EXPECT_THAT(errors, ::testing::HasSubstr("tophat_width = -1"));
}

}  // namespace
}  // namespace semloc::detection
