#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/odometry.h"
#include "core/pose2.h"
#include "scenes/scene.h"

namespace semloc::sim {

// How the simulated differential-drive robot moves and what it is checked against.
struct RobotOptions {
  // Radius of the robot's disc footprint, metres; > 0.
  double footprint_radius = 0.3;
  // Distance between the drive wheels, metres; > 0. Turns on the spot run the wheels at the
  // trajectory speed in opposite directions, so the turn rate is 2 * speed / wheel_base.
  double wheel_base = 0.5;
  // Odometry readings per second, > 0. Readings also fall on every frame and on every start and
  // end of a turn, so each reading covers a pure drive or a pure turn.
  double odometry_rate_hz = 10.0;
  // Check the footprint against the scene's geometry along every segment.
  bool check_collisions = true;
  // The robot's body is a vertical cylinder from this height to the camera height, metres;
  // >= 0. Geometry lower than this (the floor, door sills) is driven over.
  double ground_clearance = 0.03;
  // Spacing of the footprint checks along a segment, metres; > 0 and <= footprint_radius. With
  // 5 cm and a 0.3 m disc the union of the checked discs misses only slivers narrower than
  // 1.1 mm along the edges of the swept band.
  double collision_step = 0.05;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// The robot options a scene asks for (robot.footprint_radius, robot.wheel_base,
// robot.odometry.rate_hz); the other fields keep their defaults.
RobotOptions RobotOptionsOf(const scenes::SceneDescription& scene);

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
  // Every frame_spacing metres of path from the first waypoint; a frame on a corner is taken
  // after the turn. Same poses as TrajectoryFramePoses().
  std::vector<RobotFrame> frames;
  // The true speeds, as OdometrySample readings from t = 0 (the start) to the end of the path.
  std::vector<OdometrySample> odometry;
  // The true pose at each odometry reading; odometry_poses[0] is the start pose.
  std::vector<Pose2> odometry_poses;
  double duration = 0.0;  // seconds.
  double length = 0.0;    // metres of driven path.
};

// Drives `scene.trajectory` with `options`. Throws semloc::InputError if the scene has no
// trajectory, the options are invalid, a mesh cannot be loaded, or (check_collisions) the
// footprint hits geometry; then one problem per offending segment, e.g.
// "station.yaml: trajectory.waypoints[3]..[4]: the robot (radius 0.3 m) hits
//  distractors[12] bench.obj (station.yaml:95) at (24.00, 16.20)".
RobotPath DriveTrajectory(const scenes::SceneDescription& scene, const RobotOptions& options);

}  // namespace semloc::sim
