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

// One object learned from a view that knows where the camera's horizon and the object were:
// the panorama puts the object's centre row at height / 2, `horizon_offset_px` below it.
Recognizer UprightRecognizer(double horizon_offset_px, const RecognizerOptions& options = {}) {
  TrainingView view = testing::ViewOf(testing::TexturedObject(120, 120, 21), 1, 0);
  view.horizon_y = static_cast<float>(view.centre_y + horizon_offset_px);
  view.range_m = 3.0f;
  ObjectDatabase db =
      LearnObjectDatabase({view}, *MakeExtractor(ExtractorKind::kSift), LearningOptions{});
  db.class_names = {"a"};
  return Recognizer(std::move(db), MakeExtractor(ExtractorKind::kSift), options);
}

double HorizonBelowCentre() { return Camera().YOfElevation(0.0) - kHeight / 2.0; }

TEST(Recognizer, EstimatesRangeFromScale) {
  const Recognizer recognizer = UprightRecognizer(HorizonBelowCentre());
  const ImageRgb8 half = testing::Warped(testing::TexturedObject(120, 120, 21), 0.5, 0.0);
  const auto found =
      recognizer.Recognize(testing::PanoramaWith(kWidth, kHeight, half, 500, 3), Camera());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(found[0].range_m, 6.0, 0.3);
}

TEST(Recognizer, RejectsATiltedObjectUnlessTiltIsAllowed) {
  const ImageRgb8 tilted = testing::Warped(testing::TexturedObject(120, 120, 21), 1.0, 30.0);
  const ImageRgb8 panorama = testing::PanoramaWith(kWidth, kHeight, tilted, 500, 4);
  EXPECT_TRUE(UprightRecognizer(HorizonBelowCentre()).Recognize(panorama, Camera()).empty());
  RecognizerOptions any_tilt;
  any_tilt.max_tilt = kPi;
  const auto found =
      UprightRecognizer(HorizonBelowCentre(), any_tilt).Recognize(panorama, Camera());
  ASSERT_EQ(found.size(), 1u);
  EXPECT_NEAR(std::abs(RadToDeg(found[0].tilt)), 30.0, 1.0);
}

TEST(Recognizer, RejectsAnObjectWhoseHorizonMissesThePanoramas) {
  const ImageRgb8 panorama =
      testing::PanoramaWith(kWidth, kHeight, testing::TexturedObject(120, 120, 21), 500, 5);
  const auto on_horizon = UprightRecognizer(HorizonBelowCentre()).Recognize(panorama, Camera());
  ASSERT_EQ(on_horizon.size(), 1u);
  EXPECT_NEAR(on_horizon[0].horizon_error_px, 0.0, 1.0);
  // Learned 40 px farther from the horizon than the panorama shows it: a different object.
  EXPECT_TRUE(UprightRecognizer(HorizonBelowCentre() + 40.0).Recognize(panorama, Camera()).empty());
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
