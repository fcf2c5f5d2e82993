#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/odometry.h"
#include "core/pose2.h"
#include "scenes/scene.h"

namespace semloc::sim {

// Simulation knobs of DriveTrajectory; the robot itself (footprint, wheel base, odometry rate,
// ground clearance) is the scene's RobotModel (core/robot_model.h).
struct DriveOptions {
  // Check the footprint against the scene's geometry along every segment.
  bool check_collisions = true;
  // Spacing of the footprint checks along a segment, > 0; used capped at the robot's
  // footprint_radius_m. With 5 cm and a 0.3 m disc the union of the checked discs misses only
  // slivers narrower than 1.1 mm along the edges of the swept band.
  double collision_step_m = 0.05;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// One frame (panorama, scan) along the path.
struct RobotFrame {
  double timestamp = 0.0;          // seconds since the start of the path.
  Pose2 T_world_robot;             // ground truth.
  int segment = 0;                 // between trajectory.waypoints[segment] and [segment + 1].
  std::size_t odometry_index = 0;  // the RobotPath::odometry reading at this timestamp.
};

// A differential-drive robot following a scene's waypoints: turn on the spot to face the next
// waypoint, then drive straight to it at the trajectory speed (velocities change instantly).
// Turn-then-drive keeps the robot exactly on the polyline the scene author drew, so the
// footprint check of the polyline is the check of the path driven, and frames sit exactly at
// SceneDescription::TrajectoryFramePoses().
struct RobotPath {
  // Every frame_spacing_m of path from the first waypoint; a frame on a corner is taken
  // after the turn. Same poses as TrajectoryFramePoses().
  std::vector<RobotFrame> frames;
  // The true speeds, as OdometrySample readings from t = 0 (the start) to the end of the path.
  std::vector<OdometrySample> odometry;
  // The true pose at each odometry reading; odometry_poses[0] is the start pose.
  std::vector<Pose2> odometry_poses;
  double duration = 0.0;  // seconds.
  double length = 0.0;    // metres of driven path.
};

// Drives `scene.trajectory` with the robot `scene.robot`: its footprint and ground clearance
// for the collision check, its wheel base for the turns, its odometry.rate_hz for the readings.
// Throws semloc::InputError if the scene has no trajectory, the robot or the options are
// invalid, a mesh cannot be loaded, or (check_collisions) the footprint hits geometry; then one
// problem per offending segment, e.g.
// "station.yaml: trajectory.waypoints[3]..[4]: the robot (radius 0.3 m) hits
//  distractors[12] bench.obj (station.yaml:95) at (24.00, 16.20)".
RobotPath DriveTrajectory(const scenes::SceneDescription& scene, const DriveOptions& options = {});

}  // namespace semloc::sim
