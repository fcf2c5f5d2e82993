#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "core/camera_image.h"
#include "core/scene_representation.h"

namespace semloc::multimodal {

// An inclusive pixel rectangle [u0, u1] x [v0, v1] of a camera image (row 0 at the top): a
// candidate window of the sliding-window detector.
struct PixelBox {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;
};

// Seed 002's frame for its 3D features: "the point cloud xz-plane calibrated to coincide with the
// floor". Here F has x right, y up (height above the floor), z forward along the floor, origin on
// the floor under the robot's centre; the camera's mount on the robot calibrates it exactly
// (a simulator knows it; a real robot would fit the floor plane).
Eigen::Isometry3d FloorFromCamera(const CameraSensor& sensor);

// How the 17-D features are computed.
struct Features3dOptions {
  // Seed 002 drops the points in "the outer 5 % (in either the x-, y-, or z-directions)": here
  // a point goes if on any axis of F it lies below that axis's `outer_fraction` quantile or
  // above its 1 - outer_fraction quantile (5 % on each side; the paper does not say which).
  double outer_fraction = 0.05;  // in [0, 0.5).
  int min_points = 10;           // fewer points left: the features are invalid; >= 1.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

inline constexpr int kNumFeatures3d = 17;

// Seed 002's f^3d (eq. 5-11), in this order:
//   0-1   height above ground: mu_X^y, (mu_X^y)^2 (eq. 6; metres)
//   2-3   distance from robot: mu_X^z, (mu_X^z)^2 (eq. 7)
//   4-7   surface variation: S_X^xx + S_X^zz, S_X^yy, S_n^xx + S_n^zz, S_n^yy (eq. 8)
//   8-10  surface orientation: mu_n^y, sqrt(1 - (mu_n^y)^2), (mu_n^y)^2 (eq. 8)
//   11-13 width, height, area (eq. 9-11; metres, m^2)
//   14-16 their squares
// with mu and S the mean and covariance (eq. 5) of the shrunk points and of their normals in F.
struct Features3d {
  std::array<double, kNumFeatures3d> values{};
  int points = 0;      // points of the box left after the shrink.
  bool valid = false;  // points >= Features3dOptions::min_points; values are 0 otherwise.
};

// The indices of `points` left after dropping the outer fraction on each axis (above).
std::vector<int> ShrinkToInner(const std::vector<Eigen::Vector3d>& points, double outer_fraction);

// f^3d of the window `box` of `scene` (points and normals in the camera's optical frame C),
// with T_floor_camera from FloorFromCamera. Pixels without a point or normal are skipped; the
// box is clipped to the image. Throws InputError for invalid options or points and normals
// not the image's size (the other invariants of SceneRepresentation are assumed).
Features3d ComputeFeatures3d(const SceneRepresentation& scene, const PixelBox& box,
                             const Eigen::Isometry3d& T_floor_camera,
                             const Features3dOptions& options = {});

}  // namespace semloc::multimodal
