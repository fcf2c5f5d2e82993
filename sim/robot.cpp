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
  FootprintChecker(const scenes::SceneDescription& scene, const RobotOptions& options)
      : scene_(scene, cache_), options_(options) {
    const double height = std::max(scene.robot.camera_height - options.ground_clearance, 0.01);
    centre_z_ = options.ground_clearance + 0.5 * height;
    cylinder_ = std::make_unique<btCylinderShapeZ>(
        btVector3(options.footprint_radius, options.footprint_radius, 0.5 * height));
    body_.setCollisionShape(cylinder_.get());
  }

  // The first hit along a -> b: what was hit and where (world xy), or nullopt.
  std::optional<std::pair<std::string, Eigen::Vector2d>> FirstHit(const Eigen::Vector2d& a,
                                                                  const Eigen::Vector2d& b) {
    const double length = (b - a).norm();
    const int steps = std::max(1, static_cast<int>(std::ceil(length / options_.collision_step)));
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
  RobotOptions options_;
  double centre_z_ = 0.0;
  std::unique_ptr<btCylinderShapeZ> cylinder_;
  btCollisionObject body_;
};

}  // namespace

std::string RobotOptions::Validate() const {
  std::string violations;
  const auto positive = [&](double value, const char* name, const char* unit) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      violations += std::string("RobotOptions.") + name + " = " + std::to_string(value) +
                    ": must be a finite number > 0 (" + unit + ")\n";
    }
  };
  positive(footprint_radius, "footprint_radius", "metres");
  positive(wheel_base, "wheel_base", "metres");
  positive(odometry_rate_hz, "odometry_rate_hz", "Hz");
  positive(collision_step, "collision_step", "metres");
  if (!(ground_clearance >= 0.0) || !std::isfinite(ground_clearance)) {
    violations += "RobotOptions.ground_clearance = " + std::to_string(ground_clearance) +
                  ": must be a finite number >= 0 (metres)\n";
  }
  if (collision_step > footprint_radius) {
    violations += "RobotOptions.collision_step = " + std::to_string(collision_step) +
                  ": must be <= footprint_radius (" + std::to_string(footprint_radius) + ")\n";
  }
  return violations;
}

RobotOptions RobotOptionsOf(const scenes::SceneDescription& scene) {
  RobotOptions options;
  options.footprint_radius = scene.robot.footprint_radius;
  options.wheel_base = scene.robot.wheel_base;
  options.odometry_rate_hz = scene.robot.odometry.rate_hz;
  // A scene may ask for a footprint smaller than the default check spacing.
  options.collision_step = std::min(options.collision_step, options.footprint_radius);
  return options;
}

RobotPath DriveTrajectory(const scenes::SceneDescription& scene, const RobotOptions& options) {
  ThrowIfInvalid(options.Validate());
  if (!scene.trajectory || scene.trajectory->waypoints.size() < 2) {
    throw InputError(Problem{.file = scene.source_file.string(),
                             .key = "trajectory",
                             .expected = "a trajectory with at least two waypoints to drive"});
  }
  const scenes::TrajectorySpec& trajectory = *scene.trajectory;
  const std::vector<Eigen::Vector2d>& points = trajectory.waypoints;
  const double speed = trajectory.speed;
  const double turn_rate = 2.0 * speed / options.wheel_base;

  if (options.check_collisions) {
    FootprintChecker checker(scene, options);
    std::vector<Problem> problems;
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      if (auto hit = checker.FirstHit(points[i], points[i + 1])) {
        problems.push_back(Problem{
            .file = scene.source_file.string(),
            .key =
                "trajectory.waypoints[" + std::to_string(i) + "]..[" + std::to_string(i + 1) + "]",
            .expected = "the robot (radius " + Format(options.footprint_radius, 2) + " m) hits " +
                        hit->first + " at (" + Format(hit->second.x(), 2) + ", " +
                        Format(hit->second.y(), 2) + ")"});
      }
    }
    if (!problems.empty()) throw InputError(std::move(problems));
  }

  // Phases: drive segment 0, then for each later segment a turn (if the heading changes) and
  // a drive.
  std::vector<Phase> phases;
  std::vector<double> segment_start_s;  // arc length at the start of each segment.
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
        phases.push_back(turn);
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
    phases.push_back(drive);
    segment_start_s.push_back(s);
    t = drive.t1;
    s += length;
    heading = yaw;
  }
  RobotPath path;
  path.duration = t;
  path.length = s;

  // Frames at the poses of TrajectoryFramePoses, timed within their segment's drive.
  const std::vector<Pose2> frame_poses = scene.TrajectoryFramePoses();
  std::vector<std::pair<double, int>> frame_times;  // (time, drive phase index).
  {
    std::size_t segment = 0;
    for (std::size_t k = 0; k < frame_poses.size(); ++k) {
      const double frame_s = static_cast<double>(k) * trajectory.frame_spacing;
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
  }

  // Reading times: phase boundaries and frames exactly, plus regular ticks away from them.
  std::vector<double> times = {0.0};
  for (const Phase& phase : phases) times.push_back(phase.t1);
  for (const auto& [time, phase] : frame_times) times.push_back(time);
  std::sort(times.begin(), times.end());
  std::vector<double> exact;
  for (double time : times) {
    if (exact.empty() || time - exact.back() > kTimeTolerance) exact.push_back(time);
  }
  std::vector<double> all = exact;
  const double period = 1.0 / options.odometry_rate_hz;
  for (long k = 1;; ++k) {
    const double tick = static_cast<double>(k) * period;
    if (tick >= path.duration) break;
    const auto next = std::lower_bound(exact.begin(), exact.end(), tick);
    const bool near_next = next != exact.end() && *next - tick <= kTimeTolerance;
    const bool near_previous = next != exact.begin() && tick - *(next - 1) <= kTimeTolerance;
    if (!near_next && !near_previous) all.push_back(tick);
  }
  std::sort(all.begin(), all.end());

  // Each reading's interval lies inside one phase: the phase containing its midpoint.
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
