#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "core/camera_image.h"
#include "core/image.h"
#include "core/laser_scan.h"
#include "core/pinhole_camera.h"
#include "core/pose2.h"
#include "depth/super_resolution.h"

namespace semloc::depth {

// Where the camera was when it took the image, and how the scan relates to it.
struct RegistrationGeometry {
  PinholeCamera camera;
  // The camera's optical frame C in the robot frame R (metres): its mount.
  Eigen::Isometry3d T_robot_camera = Eigen::Isometry3d::Identity();
  Pose2 T_world_robot_at_image;  // robot pose when the image was taken.
  Pose2 T_world_scan;            // robot pose at the scan's start: the scan frame S in W.
  // Occlusion test: the camera's own z-depth image (metres, the camera's size; NaN or inf where
  // nothing). A laser point farther than it by more than occlusion_margin_m (plus
  // occlusion_fraction of its depth) is hidden from the camera. Without it nothing is dropped
  // as occluded.
  std::optional<Image<float>> camera_depth_m;
  double occlusion_margin_m = 0.02;
  double occlusion_fraction = 0.01;
};

// The geometry of a robot standing at T_world_robot during the sweep and the image, carrying
// `sensor`; `camera_depth_m` (the camera's z-depth image, or empty) is the occlusion test's.
RegistrationGeometry StandingGeometry(const CameraSensor& sensor, const Pose2& T_world_robot,
                                      Image<float> camera_depth_m = {});

// What became of the scan's points.
struct RegistrationStats {
  int hits = 0;        // points with a measured range (LaserReturn::kHit).
  int behind = 0;      // at or behind the camera's image plane.
  int outside = 0;     // projected outside the image.
  int occluded = 0;    // hidden behind a nearer surface in camera_depth_m.
  int same_pixel = 0;  // a nearer point had already taken the pixel.
  int kept = 0;        // in the SparseDepth.
};

struct RegisteredDepth {
  SparseDepth depth;  // z-depths in C at the pixels the points project to.
  RegistrationStats stats;
};

// Seed 002's set L: the scan's hits moved into the camera frame through the world (the robot
// may have moved between the scan's start and the image; per-beam motion is already in the
// scan's S coordinates, core/laser_scan.h), projected, and dropped when the camera cannot see
// them. Where two points fall on one pixel the nearer is kept. Deterministic. Throws
// InputError if the camera or the scan is invalid or camera_depth_m has another size.
RegisteredDepth RegisterScan(const LaserScan& scan, const RegistrationGeometry& geometry);

// The isometry of a planar pose (z and roll/pitch 0).
Eigen::Isometry3d ToIsometry(const Pose2& pose);

}  // namespace semloc::depth
