#include "core/laser_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "core/angles.h"

namespace semloc {
namespace {

using ::testing::HasSubstr;

TEST(PlanarLaserModel, CountsBothEndsOfAPartialFieldOfViewAndOneEndOfAFullCircle) {
  PlanarLaserModel model;
  EXPECT_EQ(model.NumBeams(), 1081);  // 270 deg / 0.25 deg + 1.
  model.fov = kTwoPi;
  model.angular_resolution = kTwoPi / 1080;
  EXPECT_EQ(model.NumBeams(), 1080);
  EXPECT_NEAR(model.BeamBearing(0), -kPi, 1e-12);
  EXPECT_NEAR(model.ScanDuration(), 1.0 / model.scan_rate_hz, 1e-12);
}

TEST(TiltingLaserModel, DefaultsAreSeed002sScanner) {
  const TiltingLaserModel model;
  EXPECT_NEAR(RadToDeg(model.vertical_resolution), 0.5, 1e-12);
  EXPECT_EQ(model.line_rate_hz, 75.0);
  EXPECT_NEAR(RadToDeg(model.pan_rate), 37.5, 1e-12);
  // 37.5 deg/s at 75 lines/s puts scanlines 0.5 deg apart: the cloud is 0.5 deg both ways.
  EXPECT_NEAR(RadToDeg(model.PanAt(1.0 / 75.0) - model.PanAt(0.0)), 0.5, 1e-12);
  EXPECT_EQ(model.Validate(), "");
}

TEST(LaserModels, ValidateReportsEveryViolation) {
  SpinningLaserModel model;
  model.beams = 0;
  model.columns = -1;
  model.min_elevation = 0.5;
  model.max_elevation = 0.1;
  model.rotation_rate_hz = 0.0;
  model.noise.range_sigma_m = -1.0;
  const std::string violations = model.Validate();
  EXPECT_THAT(violations, HasSubstr("SpinningLaserModel.beams = 0: must be > 0"));
  EXPECT_THAT(violations, HasSubstr("SpinningLaserModel.columns = -1: must be > 0"));
  EXPECT_THAT(violations, HasSubstr("SpinningLaserModel.min_elevation_deg"));
  EXPECT_THAT(violations, HasSubstr("SpinningLaserModel.rotation_rate_hz = 0: must be > 0"));
  EXPECT_THAT(violations, HasSubstr("SpinningLaserModel.noise.range_sigma_m = -1"));
  EXPECT_EQ(std::count(violations.begin(), violations.end(), '\n'), 5);
  EXPECT_EQ(PlanarLaserModel{}.Validate(), "");
  EXPECT_EQ(SpinningLaserModel{}.Validate(), "");
}

}  // namespace
}  // namespace semloc
