#include "core/pose2.h"

#include <gtest/gtest.h>

#include "core/angles.h"

namespace semloc {
namespace {

TEST(Pose2, ComposedWithItsInverseIsIdentity) {
  const Pose2 pose{3.0, -2.0, DegToRad(130)};
  const Pose2 identity = pose * pose.Inverse();
  EXPECT_NEAR(identity.x, 0.0, 1e-12);
  EXPECT_NEAR(identity.y, 0.0, 1e-12);
  EXPECT_NEAR(identity.yaw, 0.0, 1e-12);
}

TEST(Pose2, TransformPointRoundTrips) {
  const Pose2 pose{1.0, 2.0, DegToRad(-75)};
  const Eigen::Vector2d p(4.0, -1.5);
  EXPECT_TRUE(pose.InverseTransformPoint(pose.TransformPoint(p)).isApprox(p, 1e-12));
}

TEST(Pose2, BearingIsCounterClockwiseFromForward) {
  const Pose2 pose{10.0, 20.0, DegToRad(90)};                       // Facing +y.
  EXPECT_NEAR(pose.BearingTo({10.0, 25.0}), 0.0, 1e-12);            // Ahead.
  EXPECT_NEAR(pose.BearingTo({5.0, 20.0}), DegToRad(90), 1e-12);    // Left.
  EXPECT_NEAR(pose.BearingTo({15.0, 20.0}), DegToRad(-90), 1e-12);  // Right.
  EXPECT_NEAR(pose.BearingTo({10.0, 15.0}), -kPi, 1e-12);           // Behind: wraps to -pi.
}

TEST(Pose2, DetectsNonFiniteValues) {
  EXPECT_TRUE((Pose2{1, 2, 3}).IsFinite());
  EXPECT_FALSE((Pose2{std::nan(""), 2, 3}).IsFinite());
  EXPECT_FALSE((Pose2{1, 2, INFINITY}).IsFinite());
}

}  // namespace
}  // namespace semloc
