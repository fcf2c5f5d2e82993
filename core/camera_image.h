#pragma once

#include <Eigen/Geometry>
#include <string>

#include "core/image.h"
#include "core/pinhole_camera.h"
#include "core/pose2.h"

namespace semloc {

// A perspective camera carried by the robot (the scene's `sensors.camera`): its intrinsics and
// its mount on the robot frame R (x forward, y left, z up, origin on the floor under the robot's
// centre). The mount turns the camera body (x along the optical axis, y left, z up) by yaw about
// z, then pitch (positive looks up), then roll about the optical axis (positive turns the image
// clockwise as the camera sees it). Defaults: 640 x 480, 60 degrees across, 1.25 m above the
// floor (5 cm over seed 002's tilting laser, whose scan it fuses) looking 10 degrees down at
// desks; seed 002 gives no mount. Invariants (Validate): valid intrinsics, finite mount.
struct CameraSensor {
  PinholeCamera intrinsics;
  Eigen::Vector3d mount_xyz_m = Eigen::Vector3d(0.0, 0.0, 1.25);  // camera centre in R.
  double mount_yaw = 0.0;                                         // radians, positive turns left.
  double mount_pitch = -0.17453292519943295;                      // radians; -10 deg (looks down).
  double mount_roll = 0.0;                                        // radians.

  // The optical frame C (OpenCV's: x right, y down, z forward) in R.
  Eigen::Isometry3d T_robot_camera() const;
  // Every violated invariant, one per line ("CameraSensor.mount_pitch = nan: ..."), or "".
  std::string Validate() const;
};

// The optical frame C in W of `sensor` on the robot at T_world_robot (R on the floor, z = 0).
Eigen::Isometry3d CameraPoseInWorld(const Pose2& T_world_robot, const CameraSensor& sensor);

// One perspective image with per-pixel ground truth, all of camera.width x camera.height, as
// the renderer produces it. Invariants (Validate): rgb has 3 channels (R, G, B); range is float32
// metres along the pixel's ray from the camera centre (the panoramas' convention), +inf where
// nothing was hit; class_id and instance_id as in Panorama (0: none). Row 0 is the top.
struct CameraImage {
  PinholeCamera camera;
  Eigen::Isometry3d T_world_camera = Eigen::Isometry3d::Identity();  // optical frame C in W.
  ImageRgb8 rgb;
  ImageF32 range;
  ImageU16 class_id;
  ImageU16 instance_id;

  // "" if every channel has the camera's size and channel count, else what is wrong.
  std::string Validate() const;
};

// The z-depth (along the optical axis, metres) of every pixel from its range along the ray;
// +inf stays +inf. `range` must have the camera's size (throws std::invalid_argument).
ImageF32 DepthFromRange(const PinholeCamera& camera, const ImageF32& range);

}  // namespace semloc
