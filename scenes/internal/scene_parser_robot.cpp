// SceneParser: the robot (camera height, footprint, odometry, start) and its trajectory.
#include <utility>

#include "core/angles.h"
#include "scenes/internal/scene_parser.h"

namespace semloc::scenes::internal {
namespace {

const std::vector<std::string> kRobotKeys = {"camera_height", "start", "footprint_radius",
                                             "wheel_base", "odometry"};
const std::vector<std::string> kOdometryKeys = {"rate_hz", "sigma_v",    "sigma_w_deg",
                                                "slip",    "bias_w_deg", "dropout"};
const std::vector<std::string> kStartKeys = {"xy", "yaw_deg"};
const std::vector<std::string> kTrajectoryKeys = {"waypoints", "speed", "frame_spacing"};

}  // namespace

void SceneParser::ParseRobot(const TreeNode* robot) {
  // Without robot.start the robot stands in the middle of the floor, facing +x.
  scene_.robot_start = Pose2{0.5 * (scene_.floor_min.x() + scene_.floor_max.x()),
                             0.5 * (scene_.floor_min.y() + scene_.floor_max.y()), 0.0};
  if (robot == nullptr ||
      !read_.CheckMap(*robot,
                      "a map {camera_height, start, footprint_radius, wheel_base, odometry}",
                      "robot", kRobotKeys)) {
    return;
  }
  ReadNumber(*robot, "footprint_radius", Bound::kPositive, "metres",
             scene_.robot.footprint_radius_m);
  ReadNumber(*robot, "wheel_base", Bound::kPositive, "metres", scene_.robot.wheel_base_m);
  if (const TreeNode* odometry = robot->Find("odometry")) ParseOdometry(*odometry);
  if (const TreeNode* height = robot->Find("camera_height")) {
    if (auto value = read_.Number(*height, Bound::kPositive, "metres")) {
      if (scene_.ceiling_height_m > 0.0 && *value >= scene_.ceiling_height_m) {
        read_.Report(*height, "a number > 0 and below ceiling_height (" +
                                  FormatNumber(scene_.ceiling_height_m) + ") (metres)");
      } else {
        scene_.robot.camera_height_m = *value;
      }
    }
  }
  if (const TreeNode* start = robot->Find("start")) ParseRobotStart(*start);
}

void SceneParser::ParseOdometry(const TreeNode& odometry) {
  if (!read_.CheckMap(odometry, "a map {rate_hz, sigma_v, sigma_w_deg}", "robot.odometry",
                      kOdometryKeys)) {
    return;
  }
  OdometryModel& model = scene_.robot.odometry;
  ReadNumber(odometry, "rate_hz", Bound::kPositive, "Hz", model.rate_hz);
  ReadNumber(odometry, "sigma_v", Bound::kNonNegative, "m/s", model.sigma_v_mps);
  double sigma_w_deg = RadToDeg(model.sigma_w_radps);
  ReadNumber(odometry, "sigma_w_deg", Bound::kNonNegative, "degrees/s", sigma_w_deg);
  model.sigma_w_radps = DegToRad(sigma_w_deg);
  ReadNumber(odometry, "slip", Bound::kUnit, "", model.slip);
  double bias_w_deg = RadToDeg(model.bias_w_radps);
  ReadNumber(odometry, "bias_w_deg", Bound::kAny, "degrees/s", bias_w_deg);
  model.bias_w_radps = DegToRad(bias_w_deg);
  ReadNumber(odometry, "dropout", Bound::kUnit, "", model.dropout);
}

void SceneParser::ParseRobotStart(const TreeNode& start) {
  if (!read_.CheckMap(start, "a map {xy: [x, y], yaw_deg}", "robot.start", kStartKeys)) return;
  if (const TreeNode* xy =
          read_.Get(start, "xy", /*required=*/true, "a list of two numbers (metres)")) {
    if (auto value = read_.Numbers(*xy, 2, Bound::kAny, "metres")) {
      CheckOnFloor(*xy, *value);
      scene_.robot_start.x = (*value)[0];
      scene_.robot_start.y = (*value)[1];
    }
  }
  ReadYaw(start, "yaw_deg", scene_.robot_start.yaw);
}

void SceneParser::ParseTrajectory(const TreeNode& node) {
  if (!read_.CheckMap(node, "a map {waypoints, speed, frame_spacing}", "trajectory",
                      kTrajectoryKeys)) {
    return;
  }
  TrajectorySpec trajectory;
  ReadNumber(node, "speed", Bound::kPositive, "m/s", trajectory.speed_mps);
  ReadNumber(node, "frame_spacing", Bound::kPositive, "metres", trajectory.frame_spacing_m);
  const std::string expected = "a list of at least two [x, y] points (metres)";
  const TreeNode* waypoints = read_.Get(node, "waypoints", /*required=*/true, expected);
  if (waypoints == nullptr) return;
  if (!waypoints->IsSequence() || waypoints->items.size() < 2) {
    read_.Report(*waypoints, expected);
    return;
  }
  bool ok = true;
  for (const TreeNode& item : waypoints->items) {
    const std::optional<Eigen::VectorXd> xy = read_.Numbers(item, 2, Bound::kAny, "metres");
    if (!xy) {
      ok = false;
      continue;
    }
    CheckOnFloor(item, *xy);
    if (!trajectory.waypoints.empty() && trajectory.waypoints.back() == Eigen::Vector2d(*xy)) {
      read_.Report(item, "a point different from the previous waypoint");
      ok = false;
    }
    trajectory.waypoints.push_back(*xy);
  }
  if (ok) scene_.trajectory = std::move(trajectory);
}

}  // namespace semloc::scenes::internal
