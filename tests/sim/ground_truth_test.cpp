#include "sim/ground_truth.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "sim/simulator.h"
#include "tests/support/test_scenes.h"

namespace semloc::sim {
namespace {

using testing::AddBox;
using testing::AddLandmark;
using testing::EmptyScene;
using testing::MaybeDump;
using testing::TempDir;
using testing::WriteBoxObj;

std::vector<bool> Columns(int n, std::initializer_list<int> occupied) {
  std::vector<bool> columns(n, false);
  for (int u : occupied) columns[u] = true;
  return columns;
}

TEST(CircularColumnSpan, IsEmptyWithoutOccupiedColumns) {
  EXPECT_FALSE(CircularColumnSpan(Columns(10, {})).has_value());
}

TEST(CircularColumnSpan, IsThePlainIntervalWhenItDoesNotWrap) {
  EXPECT_EQ(CircularColumnSpan(Columns(10, {3, 4, 6})), std::make_pair(3, 6));
  EXPECT_EQ(CircularColumnSpan(Columns(10, {5})), std::make_pair(5, 5));
}

TEST(CircularColumnSpan, WrapsAcrossTheSeamWhenThatIsSmaller) {
  EXPECT_EQ(CircularColumnSpan(Columns(10, {0, 1, 9})), std::make_pair(9, 1));
  EXPECT_EQ(CircularColumnSpan(Columns(10, {8, 9, 0})), std::make_pair(8, 0));
}

TEST(CircularColumnSpan, ChoosesTheComplementOfTheLargestGap) {
  // Gaps: 1..3 (3 columns) and 5..9 (5 columns): the box is 0..4 without wrapping.
  EXPECT_EQ(CircularColumnSpan(Columns(10, {0, 4})), std::make_pair(0, 4));
  // Gaps: 1..5 (5 columns) and 7..8 (2): the box wraps from 6 to 0.
  EXPECT_EQ(CircularColumnSpan(Columns(10, {0, 6, 9})), std::make_pair(6, 0));
}

TEST(CircularColumnSpan, CoversEverythingWhenAllColumnsAreOccupied) {
  EXPECT_EQ(CircularColumnSpan(std::vector<bool>(7, true)), std::make_pair(0, 6));
}

// A unit cube landmark 5 m ahead of a robot at the origin, optionally behind a wall.
class VisibleFraction : public ::testing::Test {
 protected:
  scenes::SceneDescription scene = EmptyScene();
  scenes::MeshRef cube;
  int cube_id = 0;

  void SetUp() override {
    cube.path = WriteBoxObj(TempDir("fraction"), "cube", Eigen::Vector3d::Ones());
    cube_id = AddLandmark(scene, "cube", cube, Eigen::Vector3d(5, 0, 1.6));
  }

  LandmarkAnnotation Annotate(const std::string& dump_name) {
    Simulator simulator(scene);
    const RenderedFrame frame = simulator.Render(Pose2{}, PanoramaCamera{});
    MaybeDump(frame.panorama, dump_name);
    for (const LandmarkAnnotation& annotation : frame.annotations.landmarks) {
      if (annotation.instance_id == cube_id) return annotation;
    }
    ADD_FAILURE() << "landmark " << cube_id << " is not annotated";
    return {};
  }
};

TEST_F(VisibleFraction, IsOneForAnUnoccludedLandmark) {
  const LandmarkAnnotation annotation = Annotate("fraction_free");
  EXPECT_GT(annotation.visible_pixels, 1000);
  EXPECT_NEAR(annotation.visible_fraction, 1.0, 0.01);
}

TEST_F(VisibleFraction, IsZeroBehindAWallAndTheLandmarkIsStillListed) {
  AddBox(scene, Eigen::Vector3d(0.2, 6, 6), Eigen::Vector3d(3, 0, 1.6));
  const LandmarkAnnotation annotation = Annotate("fraction_hidden");
  EXPECT_EQ(annotation.visible_pixels, 0);
  EXPECT_EQ(annotation.visible_fraction, 0.0);
  EXPECT_EQ(annotation.box, (std::array<int, 4>{-1, -1, -1, -1}));
  EXPECT_EQ(annotation.class_name, "cube");
  EXPECT_NEAR(annotation.range_m, 5.0, 1e-9);
  EXPECT_NEAR(annotation.bearing, 0.0, 1e-9);
}

TEST_F(VisibleFraction, IsAboutHalfBehindAHalfOccludingWall) {
  // The wall covers y >= 0 at x = 3: everything left of bearing 0, so the left half.
  AddBox(scene, Eigen::Vector3d(0.2, 3, 6), Eigen::Vector3d(3, 1.5, 1.6));
  const LandmarkAnnotation annotation = Annotate("fraction_half");
  EXPECT_NEAR(annotation.visible_fraction, 0.5, 0.1);
}

TEST_F(VisibleFraction, CountsOcclusionByAnotherLandmark) {
  // A second cube at 3 m hides the right part of the first; the near one stays whole.
  const int near_id = AddLandmark(scene, "cube", cube, Eigen::Vector3d(3, -0.6, 1.6));
  Simulator simulator(scene);
  const RenderedFrame frame = simulator.Render(Pose2{}, PanoramaCamera{});
  MaybeDump(frame.panorama, "fraction_two_landmarks");
  ASSERT_EQ(frame.annotations.landmarks.size(), 2u);
  const LandmarkAnnotation& far = frame.annotations.landmarks[cube_id - 1];
  const LandmarkAnnotation& near = frame.annotations.landmarks[near_id - 1];
  EXPECT_NEAR(near.visible_fraction, 1.0, 0.01);
  EXPECT_GT(far.visible_fraction, 0.05);
  EXPECT_LT(far.visible_fraction, 0.9);
}

TEST_F(VisibleFraction, AnnotatesBearingElevationAndRangeOfTheMapPosition) {
  scene.objects[0].placement.xyz = Eigen::Vector3d(2, 3, 2.6);
  Simulator simulator(scene);
  const Pose2 pose{1, 1, 0.5};
  const RenderedFrame frame = simulator.Render(pose, PanoramaCamera{});
  const LandmarkAnnotation& annotation = frame.annotations.landmarks[0];
  EXPECT_NEAR(annotation.bearing, WrapAngle(std::atan2(2.0, 1.0) - 0.5), 1e-9);
  EXPECT_NEAR(annotation.elevation, std::atan2(1.0, std::sqrt(5.0)), 1e-9);
  EXPECT_NEAR(annotation.range_m, std::sqrt(6.0), 1e-9);
  EXPECT_NEAR(annotation.visible_fraction, 1.0, 0.01);
}

}  // namespace
}  // namespace semloc::sim
