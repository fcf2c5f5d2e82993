#include "core/pinhole_camera.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/angles.h"

namespace semloc {
namespace {

TEST(PinholeCamera, ProjectsThePointOfAPixelBackOntoItsCentre) {
  const PinholeCamera camera = PinholeCamera::FromFieldOfView(160, 120, DegToRad(60.0));
  const Eigen::Vector2d uv = camera.Project(camera.PointAtPixel(17, 93, 3.2));
  EXPECT_NEAR(uv.x(), 17.5, 1e-9);
  EXPECT_NEAR(uv.y(), 93.5, 1e-9);
  EXPECT_NEAR(camera.fx, 80.0 / std::tan(DegToRad(30.0)), 1e-9);
}

TEST(PinholeCamera, ReportsEveryViolation) {
  PinholeCamera camera;
  camera.width = 0;
  camera.fy = -1.0;
  const std::string errors = camera.Validate();
  EXPECT_THAT(errors, ::testing::HasSubstr("PinholeCamera.width = 0: must be >= 1 (pixels)"));
  EXPECT_THAT(errors, ::testing::HasSubstr("PinholeCamera.fy = -1: must be > 0 (pixels)"));
}

}  // namespace
}  // namespace semloc
