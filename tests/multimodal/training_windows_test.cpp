#include "multimodal/training_windows.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.h"
#include "multimodal/evaluation.h"

namespace semloc::multimodal {
namespace {

// A grey 200 x 100 image with one red 40 x 20 "mug" at (50, 30).
struct Fixture {
  CameraImage image;
  CameraAnnotations annotations;
  Fixture() {
    image.camera = PinholeCamera::FromFieldOfView(200, 100, 1.0);
    image.rgb = ImageRgb8(200, 100, 3, 128);
    for (int v = 30; v < 50; ++v) {
      for (int u = 50; u < 90; ++u) {
        image.rgb.at(u, v, 0) = 255;
        image.rgb.at(u, v, 1) = image.rgb.at(u, v, 2) = 0;
      }
    }
    CameraLandmarkAnnotation mug;
    mug.class_name = "mug";
    mug.box = {50, 30, 89, 49};
    mug.visible_fraction = 1.0;
    mug.visible_pixels = 800;
    annotations.landmarks.push_back(mug);
    CameraLandmarkAnnotation hidden = mug;
    hidden.visible_fraction = 0.3;
    annotations.landmarks.push_back(hidden);
  }
};

TEST(WindowSize, KeepsTheSmallerSideAtTheWindowSize) {
  int w = 0, h = 0;
  WindowSize(2.0, 32, w, h);
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 32);
  WindowSize(0.5, 32, w, h);
  EXPECT_EQ(w, 32);
  EXPECT_EQ(h, 64);
}

TEST(CutPositives, ScalesEachWellVisibleBoxToTheWindow) {
  const Fixture f;
  const std::vector<ImageRgb8> positives = CutPositives(f.image, f.annotations, "mug", 2.0, {});
  ASSERT_EQ(positives.size(), 1u);  // the 30 %-visible one is left out.
  // 64 x 32 and 4 px of context on every side.
  EXPECT_EQ(positives[0].width, 72);
  EXPECT_EQ(positives[0].height, 40);
  EXPECT_EQ(positives[0].at(36, 20, 0), 255);  // the mug fills the window,
  EXPECT_EQ(positives[0].at(1, 1, 0), 128);    // the context is the grey around it.
  EXPECT_TRUE(CutPositives(f.image, f.annotations, "cup", 1.0, {}).empty());
}

TEST(PositiveBoxes, AreTheWellVisibleBoxesOfTheClassLargeEnough) {
  Fixture f;
  const std::vector<PixelBox> boxes = PositiveBoxes(f.annotations, "mug", {});
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].u0, 50);
  EXPECT_EQ(boxes[0].v1, 49);
  WindowCutOptions large;
  large.min_box_px = 21;  // the mug is 20 px tall.
  EXPECT_TRUE(PositiveBoxes(f.annotations, "mug", large).empty());
  EXPECT_TRUE(PositiveBoxes(f.annotations, "cup", {}).empty());
}

TEST(CutWindow, CutsABoxAsCutPositivesCutsTheSameBox) {
  const Fixture f;
  const ImageRgb8 window = CutWindow(f.image, {50, 30, 89, 49}, 2.0, {});
  const std::vector<ImageRgb8> positives = CutPositives(f.image, f.annotations, "mug", 2.0, {});
  ASSERT_EQ(positives.size(), 1u);
  EXPECT_EQ(window.data, positives[0].data);
  EXPECT_THAT(
      [&] {
        CutWindow(f.image, {10, 10, 5, 20}, 1.0, {});
      },
      ::testing::ThrowsMessage<InputError>(::testing::HasSubstr("expected a non-empty box")));
}

TEST(CutNegatives, AvoidTheClassesBoxesAndAreReproducible) {
  const Fixture f;
  std::mt19937_64 a(3), b(3);
  const auto first = CutNegatives(f.image, f.annotations, "mug", 2.0, 40, {}, a);
  const auto again = CutNegatives(f.image, f.annotations, "mug", 2.0, 40, {}, b);
  ASSERT_EQ(first.size(), 40u);
  EXPECT_EQ(first[7], again[7]);
  // No negative is mostly the mug: red pixels stay a minority.
  for (const ImageRgb8& n : first) {
    int red = 0;
    for (int v = 0; v < n.height; ++v) {
      for (int u = 0; u < n.width; ++u) red += n.at(u, v, 0) > 200 && n.at(u, v, 1) < 50;
    }
    EXPECT_LT(red, n.width * n.height / 2);
  }
}

TEST(WindowCutOptions, ReportsEveryViolation) {
  WindowCutOptions options;
  options.window_px = 4;
  options.max_negative_overlap = 1.0;
  const std::string v = options.Validate();
  EXPECT_THAT(v, ::testing::HasSubstr("WindowCutOptions.window_px = 4: must be >= 8"));
  EXPECT_THAT(v, ::testing::HasSubstr("WindowCutOptions.max_negative_overlap = 1: must be in"));
}

}  // namespace
}  // namespace semloc::multimodal
