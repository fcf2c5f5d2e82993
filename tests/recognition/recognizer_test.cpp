#include "recognition/recognizer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/error.h"
#include "recognition/feature_detector.h"
#include "recognition/learning.h"
#include "tests/recognition/synthetic_objects.h"

namespace semloc::recognition {
namespace {

constexpr int kWidth = 1024;
constexpr int kHeight = 256;

PanoramaCamera Camera() {
  PanoramaCamera camera;
  camera.width = kWidth;
  camera.height = kHeight;
  return camera;
}

// Two objects (classes 1 and 2), each learned from one view, as SIFT sees them.
Recognizer TwoObjectRecognizer() {
  const std::vector<TrainingView> views = {
      testing::ViewOf(testing::TexturedObject(120, 120, 21), 1, 0),
      testing::ViewOf(testing::TexturedObject(120, 120, 22), 2, 1)};
  ObjectDatabase db =
      LearnObjectDatabase(views, *MakeExtractor(ExtractorKind::kSift), LearningOptions{});
  db.class_names = {"a", "b"};
  return Recognizer(std::move(db), MakeExtractor(ExtractorKind::kSift));
}

double BearingErrorDeg(const Recognition& r, double centre_x) {
  return RadToDeg(std::abs(WrapAngle(r.bearing - Camera().BearingOfX(centre_x))));
}

TEST(Recognizer, FindsALearnedObjectAtItsBearing) {
  const Recognizer recognizer = TwoObjectRecognizer();
  const ImageRgb8 panorama =
      testing::PanoramaWith(kWidth, kHeight, testing::TexturedObject(120, 120, 21), 300, 1);
  const auto found = recognizer.Recognize(panorama, Camera());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].class_id, 1);
  EXPECT_LT(BearingErrorDeg(found[0], 300.0), 0.5);
  EXPECT_NEAR(found[0].scale, 1.0, 0.02);
  EXPECT_GT(found[0].confidence, 0.5);
}

TEST(Recognizer, FindsAnObjectAcrossTheSeamOnceAtItsBearing) {
  const Recognizer recognizer = TwoObjectRecognizer();
  const ImageRgb8 panorama =
      testing::PanoramaWith(kWidth, kHeight, testing::TexturedObject(120, 120, 22), 1010, 2);
  const auto found = recognizer.Recognize(panorama, Camera());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].class_id, 2);
  EXPECT_LT(BearingErrorDeg(found[0], 1010.0), 0.5);
  EXPECT_GT(found[0].box[0], found[0].box[2]);  // the box wraps.
}

TEST(Recognizer, ReportsEveryInstanceOfAClass) {
  const Recognizer recognizer = TwoObjectRecognizer();
  const ImageRgb8 object = testing::TexturedObject(120, 120, 21);
  ImageRgb8 panorama = testing::PanoramaWith(kWidth, kHeight, object, 200, 3);
  testing::Paste(panorama, object, 700);
  testing::Paste(panorama, testing::TexturedObject(120, 120, 22), 450);
  const auto found = recognizer.Recognize(panorama, Camera());
  ASSERT_EQ(found.size(), 3u);
  std::vector<std::pair<int, int>> classes_at;
  for (const Recognition& r : found) {
    classes_at.push_back({static_cast<int>(std::lround(r.centre_x / 10.0)) * 10, r.class_id});
  }
  std::sort(classes_at.begin(), classes_at.end());
  EXPECT_EQ(classes_at, (std::vector<std::pair<int, int>>{{200, 1}, {450, 2}, {700, 1}}));
}

TEST(Recognizer, FindsNothingInPlainNoise) {
  const Recognizer recognizer = TwoObjectRecognizer();
  ImageRgb8 panorama = testing::PanoramaWith(kWidth, kHeight, ImageRgb8(2, 2, 3, 128), 0, 4);
  EXPECT_TRUE(recognizer.Recognize(panorama, Camera()).empty());
}

TEST(Recognizer, RejectsAPanoramaOfAnotherSize) {
  const Recognizer recognizer = TwoObjectRecognizer();
  try {
    recognizer.Recognize(ImageRgb8(512, 128, 3), Camera());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("panorama is 512x128x3; expected the camera's "
                                               "1024x256 RGB"));
  }
}

TEST(RecognizerOptions, ReportsEveryViolation) {
  RecognizerOptions options;
  options.min_inliers = 0;
  options.seam_margin = 0.9;
  const std::string errors = options.Validate();
  EXPECT_THAT(errors, ::testing::HasSubstr("RecognizerOptions.min_inliers = 0: must be >= 2"));
  EXPECT_THAT(errors, ::testing::HasSubstr("RecognizerOptions.seam_margin = 0.9: must be in "));
}

TEST(FeatureDetector, GivesBearingsBoxesAndOneHeatmapPerClass) {
  FeatureDetector detector(TwoObjectRecognizer());
  Frame frame;
  frame.panorama.camera = Camera();
  frame.panorama.rgb =
      testing::PanoramaWith(kWidth, kHeight, testing::TexturedObject(120, 120, 22), 600, 5);
  const detection::Observation observation = detector.Detect(frame);
  ASSERT_EQ(observation.bearings.size(), 1u);
  EXPECT_EQ(observation.bearings[0].class_id, 2);
  ASSERT_EQ(observation.boxes.size(), 1u);
  ASSERT_EQ(observation.heatmaps.size(), 2u);
  const BearingHeatmap& heatmap = observation.heatmaps[1];
  const auto peak = std::max_element(heatmap.values.begin(), heatmap.values.end());
  // The bump's height is the confidence; a 1-degree bin samples it at most half a bin off.
  EXPECT_LE(*peak, observation.bearings[0].confidence + 1e-9);
  EXPECT_GT(*peak, 0.85 * observation.bearings[0].confidence);
}

}  // namespace
}  // namespace semloc::recognition
