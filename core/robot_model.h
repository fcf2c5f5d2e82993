#pragma once

#include <string>

#include "core/odometry.h"

namespace semloc {

// The differential-drive robot that carries the sensors: where its panorama camera sits, the
// body that is checked against the geometry, how it turns and how its odometer reports. A plain
// value read from a scene's `robot:` section (scenes/README.md) and consumed by sim
// (sim::DriveTrajectory, sim::Simulator, sim::MeasureOdometry). Lengths in metres.
struct RobotModel {
  // Height of the panorama camera's centre above the floor, > 0 (and below the ceiling).
  double camera_height_m = 1.6;
  // Radius of the robot's disc footprint, > 0.
  double footprint_radius_m = 0.3;
  // Distance between the drive wheels, > 0. Turns on the spot run the wheels at the trajectory
  // speed in opposite directions, so the turn rate is 2 * speed / wheel_base_m.
  double wheel_base_m = 0.5;
  // The body is a vertical cylinder from this height to the camera height, >= 0. Geometry lower
  // than this (the floor, door sills) is driven over. Not a scene key.
  double ground_clearance_m = 0.03;
  OdometryModel odometry;

  // Every violated constraint, one per line ("RobotModel.wheel_base_m = 0: must be a finite
  // number > 0 (metres)", "RobotModel.odometry.rate_hz = ..."), or "" if valid.
  std::string Validate() const;
};

}  // namespace semloc
