#include "depth/registration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::depth {
namespace {

// A camera 1 m above the floor looking along the robot's x axis.
RegistrationGeometry ForwardCamera() {
  RegistrationGeometry g;
  g.camera = PinholeCamera::FromFieldOfView(640, 480, DegToRad(60.0));
  Eigen::Matrix3d R_robot_camera;
  R_robot_camera << 0, 0, 1, -1, 0, 0, 0, -1, 0;  // C's x right, y down, z forward in R.
  g.T_robot_camera.linear() = R_robot_camera;
  g.T_robot_camera.translation() = Eigen::Vector3d(0.0, 0.0, 1.0);
  return g;
}

// One hit per target, fired from the scan frame's origin.
LaserScan ScanOf(const std::vector<Eigen::Vector3f>& targets) {
  LaserScan scan;
  scan.width = static_cast<int>(targets.size());
  scan.height = 1;
  for (const Eigen::Vector3f& t : targets) {
    LaserPoint p;
    p.origin = Eigen::Vector3f::Zero();
    p.range = t.norm();
    p.true_range = p.range;
    p.direction = t / p.range;
    p.xyz = p.origin + p.range * p.direction;
    p.status = LaserReturn::kHit;
    scan.points.push_back(p);
  }
  return scan;
}

TEST(RegisterScan, APointAheadLandsOnTheImageCentreAtItsDepth) {
  const RegisteredDepth r = RegisterScan(ScanOf({{3.0f, 0.0f, 1.0f}}), ForwardCamera());
  ASSERT_EQ(r.depth.pixels.size(), 1u);
  EXPECT_EQ(r.depth.pixels[0], 240 * 640 + 320);
  EXPECT_NEAR(r.depth.depth_m[0], 3.0f, 1e-5);
  EXPECT_EQ(r.stats.kept, 1);
}

TEST(RegisterScan, FollowsTheRobotsMotionBetweenScanAndImage) {
  RegistrationGeometry g = ForwardCamera();
  g.T_world_scan = Pose2{1.0, 2.0, DegToRad(90.0)};
  g.T_world_robot_at_image = Pose2{1.0, 3.0, DegToRad(90.0)};  // 1 m further along its x.
  // 0.5 m to the left of the scan's axis: 0.5 m to the left of the image centre, 2 m away.
  const RegisteredDepth r = RegisterScan(ScanOf({{3.0f, 0.5f, 1.0f}}), g);
  ASSERT_EQ(r.depth.pixels.size(), 1u);
  EXPECT_NEAR(r.depth.depth_m[0], 2.0f, 1e-5);
  const double u = g.camera.cx - g.camera.fx * 0.5 / 2.0;
  EXPECT_EQ(r.depth.pixels[0] % 640, static_cast<int>(std::floor(u)));
}

TEST(RegisterScan, DropsPointsTheCameraCannotSeeAndCountsThem) {
  RegistrationGeometry g = ForwardCamera();
  g.camera_depth_m = Image<float>(640, 480, 1, 2.0f);  // a wall 2 m ahead everywhere.
  const RegisteredDepth r =
      RegisterScan(ScanOf({{1.5f, -0.0005f, 1.0f},      // in front of the wall
                           {3.0f, 0.1f, 1.0f},          // behind it
                           {-2.0f, 0.0f, 1.0f},         // behind the camera
                           {1.0f, 5.0f, 1.0f},          // outside the image
                           {1.65f, -0.00055f, 1.0f}}),  // farther on the first's ray
                   g);
  EXPECT_EQ(r.stats.hits, 5);
  EXPECT_EQ(r.stats.occluded, 1);
  EXPECT_EQ(r.stats.behind, 1);
  EXPECT_EQ(r.stats.outside, 1);
  EXPECT_EQ(r.stats.same_pixel, 1);
  EXPECT_EQ(r.stats.kept, 1);
  ASSERT_EQ(r.depth.depth_m.size(), 1u);
  EXPECT_NEAR(r.depth.depth_m[0], 1.5f, 1e-5);  // the nearer of the two.
  EXPECT_EQ(r.depth.Validate(), "");
}

TEST(RegisterScan, RefusesACameraDepthOfAnotherSize) {
  RegistrationGeometry g = ForwardCamera();
  g.camera_depth_m = Image<float>(10, 10, 1);
  try {
    RegisterScan(ScanOf({{3.0f, 0.0f, 1.0f}}), g);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("camera depth is 10x10; expected the camera's "
                                               "640x480"));
  }
}

}  // namespace
}  // namespace semloc::depth
