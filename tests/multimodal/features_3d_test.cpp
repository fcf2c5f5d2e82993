#include "multimodal/features_3d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::multimodal {
namespace {

// A scene representation whose every pixel lies on a plane given in F, built through a level
// camera 1.25 m above the floor (so F and C differ by a rotation and that height).
struct PlaneScene {
  CameraSensor sensor;
  Eigen::Isometry3d T_floor_camera;
  SceneRepresentation scene;

  // The points of F `point(s, t)` for s, t in [0, 1] on a 201 x 201 grid, normal `normal_F`,
  // written into a 201 x 201 image.
  template <typename PointOf>
  PlaneScene(PointOf point, const Eigen::Vector3d& normal_F) {
    sensor.mount_pitch = 0.0;
    T_floor_camera = FloorFromCamera(sensor);
    const int n = 201;
    scene.rgb = ImageRgb8(n, n, 3);
    scene.points_m = ImageF32(n, n, 3);
    scene.normals = ImageF32(n, n, 3);
    const Eigen::Isometry3d T_camera_floor = T_floor_camera.inverse();
    for (int v = 0; v < n; ++v) {
      for (int u = 0; u < n; ++u) {
        const Eigen::Vector3d p = T_camera_floor * point(u / (n - 1.0), v / (n - 1.0));
        const Eigen::Vector3d nc = T_camera_floor.linear() * normal_F;
        for (int c = 0; c < 3; ++c) {
          scene.points_m.at(u, v, c) = static_cast<float>(p[c]);
          scene.normals.at(u, v, c) = static_cast<float>(nc[c]);
        }
      }
    }
  }
};

TEST(FloorFromCamera, PutsTheCameraAtItsMountHeightLookingAlongZ) {
  CameraSensor sensor;
  sensor.mount_pitch = 0.0;
  const Eigen::Isometry3d T = FloorFromCamera(sensor);
  EXPECT_NEAR(T.translation().y(), 1.25, 1e-12);
  // The optical axis is F's z, the image's down is F's -y.
  EXPECT_NEAR((T.linear() * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR((T.linear() * Eigen::Vector3d::UnitY() + Eigen::Vector3d::UnitY()).norm(), 0, 1e-12);
}

TEST(ShrinkToInner, DropsTheOuterFivePercentOnEachAxis) {
  // 100 points on a line in x, plus one far outlier in z.
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < 100; ++i) points.emplace_back(i, 0.0, 0.0);
  points.emplace_back(50.0, 0.0, 99.0);
  const std::vector<int> kept = ShrinkToInner(points, 0.05);
  // Ranks 5 .. 95 of 101 in x: values 5..94 (the outlier's x is 50); the outlier goes on z.
  EXPECT_EQ(kept.size(), 90u);
  EXPECT_EQ(kept.front(), 5);
  EXPECT_EQ(kept.back(), 94);
}

TEST(Features3d, AWallFacingTheCameraHasItsHeightDistanceAndSize) {
  // 0.4 m wide, 0.3 m tall, centred 1.1 m above the floor, 2.5 m ahead, facing the camera.
  const PlaneScene plane(
      [](double s, double t) { return Eigen::Vector3d(-0.2 + 0.4 * s, 1.25 - 0.3 * t, 2.5); },
      Eigen::Vector3d(0, 0, -1));
  const Features3d f = ComputeFeatures3d(plane.scene, {0, 0, 200, 200}, plane.T_floor_camera);
  ASSERT_TRUE(f.valid);
  // 5 % off each side of each axis: the inner 90 % of the grid.
  const double w = 0.4 * 180 / 200, h = 0.3 * 180 / 200;
  EXPECT_NEAR(f.values[0], 1.1, 1e-6);  // height above ground.
  EXPECT_NEAR(f.values[1], 1.1 * 1.1, 1e-5);
  EXPECT_NEAR(f.values[2], 2.5, 1e-6);  // distance.
  EXPECT_NEAR(f.values[3], 6.25, 1e-5);
  EXPECT_NEAR(f.values[4], w * w / 12, 2e-4);  // uniform in x; none in z.
  EXPECT_NEAR(f.values[5], h * h / 12, 2e-4);
  EXPECT_NEAR(f.values[6], 0.0, 1e-9);  // one normal everywhere.
  EXPECT_NEAR(f.values[7], 0.0, 1e-9);
  EXPECT_NEAR(f.values[8], 0.0, 1e-6);  // vertical surface.
  EXPECT_NEAR(f.values[9], 1.0, 1e-6);
  EXPECT_NEAR(f.values[11], w, 1e-5);
  EXPECT_NEAR(f.values[12], h, 1e-5);
  EXPECT_NEAR(f.values[13], w * h, 1e-5);
  EXPECT_NEAR(f.values[14], w * w, 1e-5);
  EXPECT_NEAR(f.values[16], w * w * h * h, 1e-6);
}

TEST(Features3d, ADeskTopIsHorizontalAtItsHeight) {
  // A 0.6 x 0.5 m top 0.75 m above the floor, 1.5 to 2.0 m ahead.
  const PlaneScene desk(
      [](double s, double t) { return Eigen::Vector3d(-0.3 + 0.6 * s, 0.75, 1.5 + 0.5 * t); },
      Eigen::Vector3d(0, 1, 0));
  const Features3d f = ComputeFeatures3d(desk.scene, {0, 0, 200, 200}, desk.T_floor_camera);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.values[0], 0.75, 1e-6);
  EXPECT_NEAR(f.values[2], 1.75, 1e-6);
  EXPECT_NEAR(f.values[5], 0.0, 1e-9);  // no spread in height.
  EXPECT_NEAR(f.values[8], 1.0, 1e-6);  // normals up.
  EXPECT_NEAR(f.values[9], 0.0, 1e-3);
  EXPECT_NEAR(f.values[12], 0.0, 1e-6);  // no height extent.
}

TEST(Features3d, AWindowWithoutPointsIsInvalidAndZero) {
  PlaneScene plane([](double s, double t) { return Eigen::Vector3d(s, t, 2.0); },
                   Eigen::Vector3d(0, 0, -1));
  for (float& p : plane.scene.points_m.data) p = std::numeric_limits<float>::quiet_NaN();
  for (float& n : plane.scene.normals.data) n = std::numeric_limits<float>::quiet_NaN();
  const Features3d f = ComputeFeatures3d(plane.scene, {10, 10, 50, 50}, plane.T_floor_camera);
  EXPECT_FALSE(f.valid);
  EXPECT_EQ(f.points, 0);
  EXPECT_EQ(f.values[0], 0.0);
}

TEST(Features3dOptions, ReportsEveryViolation) {
  Features3dOptions options;
  options.outer_fraction = 0.5;
  options.min_points = 0;
  const std::string v = options.Validate();
  EXPECT_THAT(v,
              ::testing::HasSubstr("Features3dOptions.outer_fraction = 0.5: must be in [0, 0.5)"));
  EXPECT_THAT(v, ::testing::HasSubstr("Features3dOptions.min_points = 0: must be >= 1"));
}

}  // namespace
}  // namespace semloc::multimodal
