#pragma once

#include <Eigen/Core>
#include <string>

namespace semloc {

// A planar rigid transform: the robot frame R in the world frame W (x, y in metres, yaw in
// radians counter-clockwise about z). Invariant (not enforced on construction): finite values;
// yaw is kept wrapped to [-pi, pi) by every operation that produces a Pose2.
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;

  // This * other (other expressed in this frame).
  Pose2 operator*(const Pose2& other) const;
  Pose2 Inverse() const;
  // Maps a point given in this pose's frame into the parent frame.
  Eigen::Vector2d TransformPoint(const Eigen::Vector2d& point) const;
  // Maps a point given in the parent frame into this pose's frame.
  Eigen::Vector2d InverseTransformPoint(const Eigen::Vector2d& point) const;
  // Bearing (radians, in this frame, counter-clockwise from x, [-pi, pi)) of a parent-frame
  // point.
  double BearingTo(const Eigen::Vector2d& point_parent) const;

  bool IsFinite() const;
  std::string ToString() const;  // "(x, y, yaw_deg)".
};

}  // namespace semloc
