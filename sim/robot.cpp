#include "sim/robot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "core/angles.h"
#include "core/error.h"
#include "sim/internal/physics_scene.h"

namespace semloc::sim {
namespace {

// Odometry ticks closer than this to a turn boundary or a frame (seconds) are dropped, so no
// reading covers a vanishing interval.
constexpr double kTimeTolerance = 1e-6;

// One phase of the motion: a turn on the spot or a straight drive.
struct Phase {
  double t0 = 0.0;
  double t1 = 0.0;
  int segment = 0;
  bool turn = false;
  double v = 0.0;                 // m/s.
  double w = 0.0;                 // rad/s.
  Eigen::Vector2d a, b;           // drive: from, to; turn: a = b = the waypoint.
  double yaw0 = 0.0, yaw1 = 0.0;  // heading at t0 and t1.
};

Pose2 PoseIn(const Phase& phase, double t) {
  const double span = phase.t1 - phase.t0;
  const double f = span > 0.0 ? std::clamp((t - phase.t0) / span, 0.0, 1.0) : 1.0;
  if (phase.turn) {
    return Pose2{phase.a.x(), phase.a.y(), WrapAngle(phase.yaw0 + f * (phase.yaw1 - phase.yaw0))};
  }
  const Eigen::Vector2d xy = phase.a + f * (phase.b - phase.a);
  return Pose2{xy.x(), xy.y(), phase.yaw0};
}

std::string Format(double value, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f", decimals, value);
  return buffer;
}

// Checks the disc footprint, extruded to a cylinder, along each segment.
class FootprintChecker {
 public:
  // Checks the footprint of scene.robot every `step` metres.
  FootprintChecker(const scenes::SceneDescription& scene, double step)
      : scene_(scene, cache_), step_(step) {
    const RobotModel& robot = scene.robot;
    const double height = std::max(robot.camera_height_m - robot.ground_clearance_m, 0.01);
    centre_z_ = robot.ground_clearance_m + 0.5 * height;
    cylinder_ = std::make_unique<btCylinderShapeZ>(
        btVector3(robot.footprint_radius_m, robot.footprint_radius_m, 0.5 * height));
    body_.setCollisionShape(cylinder_.get());
  }

  // The first hit along a -> b: what was hit and where (world xy), or nullopt.
  std::optional<std::pair<std::string, Eigen::Vector2d>> FirstHit(const Eigen::Vector2d& a,
                                                                  const Eigen::Vector2d& b) {
    const double length = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / step_)));
    for (int i = 0; i <= steps; ++i) {
      const Eigen::Vector2d xy = a + (static_cast<double>(i) / steps) * (b - a);
      if (auto hit = HitAt(xy)) return hit;
    }
    return std::nullopt;
  }

 private:
  struct Callback : btCollisionWorld::ContactResultCallback {
    const btCollisionObject* robot = nullptr;
    const btCollisionObject* hit = nullptr;
    btVector3 point;
    btScalar depth = 0;
    btScalar addSingleResult(btManifoldPoint& cp, const btCollisionObjectWrapper* a, int, int,
                             const btCollisionObjectWrapper* b, int, int) override {
      // Touching (distance >= 0) is not a collision; keep the deepest overlap.
      if (cp.getDistance() < 0 && cp.getDistance() < depth) {
        const bool a_is_robot = a->getCollisionObject() == robot;
        hit = a_is_robot ? b->getCollisionObject() : a->getCollisionObject();
        point = a_is_robot ? cp.getPositionWorldOnB() : cp.getPositionWorldOnA();
        depth = cp.getDistance();
      }
      return 0;
    }
  };

  std::optional<std::pair<std::string, Eigen::Vector2d>> HitAt(const Eigen::Vector2d& xy) {
    body_.setWorldTransform(
        btTransform(btQuaternion::getIdentity(), btVector3(xy.x(), xy.y(), centre_z_)));
    Callback callback;
    callback.robot = &body_;
    scene_.world().contactTest(&body_, callback);
    if (callback.hit == nullptr) return std::nullopt;
    const internal::StaticEntry* entry = scene_.EntryOf(*callback.hit);
    return std::make_pair(entry != nullptr ? entry->name : std::string("geometry"),
                          Eigen::Vector2d(callback.point.x(), callback.point.y()));
  }

  scenes::MeshCache cache_;
  internal::PhysicsScene scene_;
  double step_ = 0.0;
  double centre_z_ = 0.0;
  std::unique_ptr<btCylinderShapeZ> cylinder_;
  btCollisionObject body_;
};

// The motion of a trajectory driven turn-then-drive: drive segment 0, then for each later
// segment a turn (if the heading changes) and a drive.
struct Motion {
  std::vector<Phase> phases;
  std::vector<double> segment_start_s;  // arc length at the start of each segment.
  double duration = 0.0;                // seconds.
  double length = 0.0;                  // metres.
};

Motion PlanMotion(const std::vector<Eigen::Vector2d>& points, double speed, double turn_rate) {
  Motion motion;
  double t = 0.0;
  double s = 0.0;
  double heading = 0.0;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const Eigen::Vector2d direction = points[i + 1] - points[i];
    const double yaw = WrapAngle(std::atan2(direction.y(), direction.x()));
    if (i > 0) {
      const double delta = AngleDifference(yaw, heading);
      if (delta != 0.0) {
        Phase turn{.t0 = t,
                   .t1 = t + std::abs(delta) / turn_rate,
                   .segment = static_cast<int>(i),
                   .turn = true,
                   .v = 0.0,
                   .w = delta > 0.0 ? turn_rate : -turn_rate,
                   .a = points[i],
                   .b = points[i],
                   .yaw0 = heading,
                   .yaw1 = heading + delta};
        motion.phases.push_back(turn);
        t = turn.t1;
      }
    }
    const double length = direction.norm();
    Phase drive{.t0 = t,
                .t1 = t + length / speed,
                .segment = static_cast<int>(i),
                .turn = false,
                .v = speed,
                .w = 0.0,
                .a = points[i],
                .b = points[i + 1],
                .yaw0 = yaw,
                .yaw1 = yaw};
    motion.phases.push_back(drive);
    motion.segment_start_s.push_back(s);
    t = drive.t1;
    s += length;
    heading = yaw;
  }
  motion.duration = t;
  motion.length = s;
  return motion;
}

// Throws InputError naming every segment along which the footprint hits geometry.
void CheckFootprint(const scenes::SceneDescription& scene, double step) {
  const std::vector<Eigen::Vector2d>& points = scene.trajectory->waypoints;
  FootprintChecker checker(scene, step);
  std::vector<Problem> problems;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (auto hit = checker.FirstHit(points[i], points[i + 1])) {
      problems.push_back(Problem{
          .file = scene.source_file.string(),
          .key = "trajectory.waypoints[" + std::to_string(i) + "]..[" + std::to_string(i + 1) + "]",
          .expected = "the robot (radius " + Format(scene.robot.footprint_radius_m, 2) +
                      " m) hits " + hit->first + " at (" + Format(hit->second.x(), 2) + ", " +
                      Format(hit->second.y(), 2) + ")"});
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
}

// The frames at the poses of TrajectoryFramePoses, timed within their segment's drive, into
// path.frames; returns each frame's (time, drive phase index).
std::vector<std::pair<double, int>> PlaceFrames(const scenes::SceneDescription& scene,
                                                const Motion& motion, RobotPath& path) {
  const double speed = scene.trajectory->speed_mps;
  const std::vector<Pose2> frame_poses = scene.TrajectoryFramePoses();
  const std::vector<Phase>& phases = motion.phases;
  const std::vector<double>& segment_start_s = motion.segment_start_s;
  std::vector<std::pair<double, int>> frame_times;
  std::size_t segment = 0;
  for (std::size_t k = 0; k < frame_poses.size(); ++k) {
    const double frame_s = static_cast<double>(k) * scene.trajectory->frame_spacing_m;
    while (segment + 1 < segment_start_s.size() && frame_s >= segment_start_s[segment + 1]) {
      ++segment;
    }
    const auto drive = std::find_if(phases.begin(), phases.end(), [&](const Phase& p) {
      return !p.turn && p.segment == static_cast<int>(segment);
    });
    const double along =
        std::clamp(frame_s - segment_start_s[segment], 0.0, (drive->b - drive->a).norm());
    frame_times.emplace_back(drive->t0 + along / speed, static_cast<int>(drive - phases.begin()));
    path.frames.push_back(RobotFrame{.timestamp = frame_times.back().first,
                                     .T_world_robot = frame_poses[k],
                                     .segment = static_cast<int>(segment)});
  }
  return frame_times;
}

// Reading times: phase boundaries and frames exactly, plus ticks at `rate_hz` away from them.
std::vector<double> ReadingTimes(const Motion& motion,
                                 const std::vector<std::pair<double, int>>& frame_times,
                                 double rate_hz) {
  std::vector<double> times = {0.0};
  for (const Phase& phase : motion.phases) times.push_back(phase.t1);
  for (const auto& [time, phase] : frame_times) times.push_back(time);
  std::sort(times.begin(), times.end());
  std::vector<double> exact;
  for (double time : times) {
    if (exact.empty() || time - exact.back() > kTimeTolerance) exact.push_back(time);
  }
  std::vector<double> all = exact;
  const double period = 1.0 / rate_hz;
  for (long k = 1;; ++k) {
    const double tick = static_cast<double>(k) * period;
    if (tick >= motion.duration) break;
    const auto next = std::lower_bound(exact.begin(), exact.end(), tick);
    const bool near_next = next != exact.end() && *next - tick <= kTimeTolerance;
    const bool near_previous = next != exact.begin() && tick - *(next - 1) <= kTimeTolerance;
    if (!near_next && !near_previous) all.push_back(tick);
  }
  std::sort(all.begin(), all.end());
  return all;
}

}  // namespace

std::string DriveOptions::Validate() const {
  std::string violations;
  if (!(collision_step_m > 0.0) || !std::isfinite(collision_step_m)) {
    violations += "DriveOptions.collision_step_m = " + std::to_string(collision_step_m) +
                  ": must be a finite number > 0 (metres)\n";
  }
  return violations;
}

RobotPath DriveTrajectory(const scenes::SceneDescription& scene, const DriveOptions& options) {
  ThrowIfInvalid(scene.robot.Validate() + options.Validate());
  if (!scene.trajectory || scene.trajectory->waypoints.size() < 2) {
    throw InputError(Problem{.file = scene.source_file.string(),
                             .key = "trajectory",
                             .expected = "a trajectory with at least two waypoints to drive"});
  }
  const double speed = scene.trajectory->speed_mps;
  const double turn_rate = 2.0 * speed / scene.robot.wheel_base_m;
  if (options.check_collisions) {
    // A scene may ask for a footprint smaller than the default check spacing.
    CheckFootprint(scene, std::min(options.collision_step_m, scene.robot.footprint_radius_m));
  }

  const Motion motion = PlanMotion(scene.trajectory->waypoints, speed, turn_rate);
  RobotPath path;
  path.duration = motion.duration;
  path.length = motion.length;
  const std::vector<std::pair<double, int>> frame_times = PlaceFrames(scene, motion, path);
  const std::vector<double> all = ReadingTimes(motion, frame_times, scene.robot.odometry.rate_hz);

  // Each reading's interval lies inside one phase: the phase containing its midpoint.
  const std::vector<Phase>& phases = motion.phases;
  std::size_t phase = 0;
  path.odometry.push_back(OdometrySample{0.0, 0.0, 0.0});
  path.odometry_poses.push_back(scene.StartPose());
  for (std::size_t i = 1; i < all.size(); ++i) {
    const double mid = 0.5 * (all[i - 1] + all[i]);
    while (phase + 1 < phases.size() && mid > phases[phase].t1) ++phase;
    path.odometry.push_back(OdometrySample{all[i], phases[phase].v, phases[phase].w});
    path.odometry_poses.push_back(PoseIn(phases[phase], all[i]));
  }
  // Frames point at the reading with their timestamp (both lists come from the same values).
  for (RobotFrame& frame : path.frames) {
    const auto it = std::lower_bound(all.begin(), all.end(), frame.timestamp - kTimeTolerance);
    frame.odometry_index = static_cast<std::size_t>(it - all.begin());
  }
  return path;
}

}  // namespace semloc::sim
