#include "depth/warm_start.h"

#include <gtest/gtest.h>

#include "core/angles.h"
#include "core/error.h"

namespace semloc::depth {
namespace {

TEST(WarpDepth, AWallComesNearerAsTheCameraMovesTowardsIt) {
  const PinholeCamera camera = PinholeCamera::FromFieldOfView(80, 60, DegToRad(60.0));
  const Image<float> previous(80, 60, 1, 3.0f);
  Eigen::Isometry3d T_current_previous = Eigen::Isometry3d::Identity();
  T_current_previous.translation() = Eigen::Vector3d(0.0, 0.0, -0.5);  // 0.5 m forward.
  const Image<float> warped = WarpDepth(previous, camera, T_current_previous);
  for (int v = 0; v < 60; v += 5) {
    for (int u = 0; u < 80; u += 5) EXPECT_NEAR(warped.at(u, v), 2.5f, 1e-5) << u << "," << v;
  }
}

TEST(WarpDepth, KeepsTheNearerSurfaceWhereTwoLandOnOnePixel) {
  const PinholeCamera camera = PinholeCamera::FromFieldOfView(40, 30, DegToRad(60.0));
  Image<float> previous(40, 30, 1, 4.0f);
  for (int v = 10; v < 20; ++v) {
    for (int u = 15; u < 25; ++u) previous.at(u, v) = 2.0f;  // a box in front of the wall.
  }
  Eigen::Isometry3d sideways = Eigen::Isometry3d::Identity();
  sideways.translation() = Eigen::Vector3d(0.3, 0.0, 0.0);
  const Image<float> warped = WarpDepth(previous, camera, sideways);
  // The box moves right by fx * 0.3 / 2 px, the wall by half that: where they overlap the box
  // wins.
  const int shift = static_cast<int>(std::lround(camera.fx * 0.3 / 2.0));
  EXPECT_FLOAT_EQ(warped.at(15 + shift, 15), 2.0f);
  EXPECT_FLOAT_EQ(warped.at(24 + shift, 15), 2.0f);
}

TEST(WarpDepth, RefusesADepthOfAnotherSize) {
  const PinholeCamera camera = PinholeCamera::FromFieldOfView(40, 30, DegToRad(60.0));
  EXPECT_THROW(WarpDepth(Image<float>(10, 10, 1, 1.0f), camera, Eigen::Isometry3d::Identity()),
               InputError);
}

}  // namespace
}  // namespace semloc::depth
