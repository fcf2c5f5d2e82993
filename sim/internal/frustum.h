#pragma once

// For sim/*.cpp only: the drawing geometry of a PerspectiveView (its projection and eye
// rotation) and conservative frustum tests that decide what a view draws.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <optional>

#include "sim/internal/view_layout.h"
#include "sim/world.h"

namespace semloc::sim::internal {

// Rotation from world axes to the eye frame of `view` for a camera turned by `yaw`.
Eigen::Matrix3d EyeFromWorld(const PerspectiveView& view, double yaw);

// Reversed-z perspective with an infinite far plane (depth = near / distance along the view
// axis, cleared to 0, test GREATER): float depth then resolves millimetres at any range.
Eigen::Matrix4f ProjectionOf(const PerspectiveView& view, double near_m);

// Whether a sphere (world frame, metres) reaches into the view's frustum from nearest distance
// near_m on, for the view's eye at `centre` rotated by R_eye_world.
bool SphereInFrustum(const PerspectiveView& view, const Eigen::Matrix3d& R_eye_world,
                     const Eigen::Vector3d& centre, const Eigen::Vector3d& sphere_centre,
                     double radius, double near_m);

// Whether the instance's bounding sphere reaches into the view's frustum.
bool InFrustum(const PerspectiveView& view, const Eigen::Matrix3d& R_eye_world,
               const Eigen::Vector3d& centre, const WorldInstance& instance, double near_m);

// Pixel rectangle of the view the instance's box projects into (conservative), or nullopt
// if it is empty. The whole view if the box reaches behind the near plane.
std::optional<cv::Rect> ProjectedRect(const PerspectiveView& view,
                                      const Eigen::Matrix3d& R_eye_world,
                                      const Eigen::Vector3d& centre, const WorldInstance& instance,
                                      double near_m);

}  // namespace semloc::sim::internal
