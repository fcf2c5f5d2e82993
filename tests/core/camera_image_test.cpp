#include "core/camera_image.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/camera_annotations.h"

namespace semloc {
namespace {

TEST(CameraSensor, LevelCameraLooksAlongTheRobotsXAxis) {
  CameraSensor sensor;
  sensor.mount_pitch = 0.0;
  sensor.mount_xyz_m = Eigen::Vector3d(0.2, 0.0, 1.0);
  const Eigen::Isometry3d T = sensor.T_robot_camera();
  // A point 5 m ahead at the camera's height projects onto the principal point; one to the
  // left lands left of it, one above lands above it.
  const Eigen::Vector2d ahead = sensor.intrinsics.Project(T.inverse() * Eigen::Vector3d(5.2, 0, 1));
  EXPECT_NEAR(ahead.x(), 320.0, 1e-9);
  EXPECT_NEAR(ahead.y(), 240.0, 1e-9);
  EXPECT_LT(sensor.intrinsics.Project(T.inverse() * Eigen::Vector3d(5.2, 1, 1)).x(), 320.0);
  EXPECT_LT(sensor.intrinsics.Project(T.inverse() * Eigen::Vector3d(5.2, 0, 2)).y(), 240.0);
}

TEST(CameraSensor, PositivePitchLooksUp) {
  CameraSensor sensor;
  sensor.mount_pitch = DegToRad(20.0);
  const Eigen::Isometry3d T = sensor.T_robot_camera();
  // The horizon (far away at the camera's height) is fy tan(20 deg) below the image centre.
  const Eigen::Vector3d far = T.translation() + Eigen::Vector3d(1000.0, 0.0, 0.0);
  const Eigen::Vector2d uv = sensor.intrinsics.Project(T.inverse() * far);
  EXPECT_NEAR(uv.y(), 240.0 + sensor.intrinsics.fy * std::tan(DegToRad(20.0)), 1e-6);
  EXPECT_NEAR(uv.x(), 320.0, 1e-6);
}

TEST(CameraSensor, YawTurnsTheCameraLeft) {
  CameraSensor sensor;
  sensor.mount_pitch = 0.0;
  sensor.mount_yaw = DegToRad(90.0);
  const Eigen::Vector3d axis = sensor.T_robot_camera().linear().col(2);
  EXPECT_NEAR(axis.y(), 1.0, 1e-12);
}

TEST(CameraSensor, ReportsANonFiniteMount) {
  CameraSensor sensor;
  sensor.mount_xyz_m.z() = std::nan("");
  sensor.mount_roll = std::numeric_limits<double>::infinity();
  const std::string errors = sensor.Validate();
  EXPECT_THAT(errors, ::testing::HasSubstr("CameraSensor.mount_xyz_m[2] = nan"));
  EXPECT_THAT(errors, ::testing::HasSubstr("CameraSensor.mount_roll = inf"));
}

TEST(DepthFromRange, DividesByTheRaysLengthPerUnitDepth) {
  const PinholeCamera camera = PinholeCamera::FromFieldOfView(64, 48, DegToRad(60.0));
  ImageF32 range(64, 48, 1, 2.0f);
  range.at(3, 4) = std::numeric_limits<float>::infinity();
  const ImageF32 depth = DepthFromRange(camera, range);
  const Eigen::Vector3d p = camera.PointAtPixel(60, 40, 1.0);
  EXPECT_NEAR(depth.at(60, 40), 2.0 / p.norm(), 1e-6);
  EXPECT_TRUE(std::isinf(depth.at(3, 4)));
}

TEST(CameraAnnotations, RoundTripsThroughJson) {
  CameraAnnotations a;
  a.pose = Pose2{1.5, -2.0, DegToRad(30.0)};
  a.sensor.mount_xyz_m = Eigen::Vector3d(0.1, 0.0, 1.3);
  CameraLandmarkAnnotation l;
  l.instance_id = 4;
  l.class_name = "monitor";
  l.xyz_camera = Eigen::Vector3d(0.5, -0.25, 3.0);
  l.box = {10, 20, 30, 40};
  l.visible_fraction = 0.75;
  l.visible_pixels = 321;
  a.landmarks.push_back(l);
  const std::string json = CameraAnnotationsToJson(a);
  const CameraAnnotations b = CameraAnnotationsFromJson(json, "a.json");
  EXPECT_EQ(CameraAnnotationsToJson(b), json);
  ASSERT_EQ(b.landmarks.size(), 1u);
  EXPECT_EQ(b.landmarks[0].box, l.box);
  EXPECT_NEAR(b.sensor.mount_pitch, a.sensor.mount_pitch, 1e-6);
}

}  // namespace
}  // namespace semloc
