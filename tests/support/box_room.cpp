#include "tests/support/box_room.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace semloc::sim::testing {
namespace {

void AddBox(scenes::SceneDescription& scene, const Eigen::Vector3d& size,
            const Eigen::Vector3d& centre) {
  scenes::StructureElement element;
  element.box_size = size;
  element.placement.xyz = centre;
  scene.structure.push_back(element);
}

// Entry distance of a ray into an axis-aligned box (slab method), or +inf if it misses.
double EntryDistance(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                     const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  double t_near = 0.0;
  double t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (direction[axis] == 0.0) {
      if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) {
        return std::numeric_limits<double>::infinity();
      }
      continue;
    }
    double t0 = (lo[axis] - origin[axis]) / direction[axis];
    double t1 = (hi[axis] - origin[axis]) / direction[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far ? t_near : std::numeric_limits<double>::infinity();
}

}  // namespace

scenes::SceneDescription BoxRoomScene() {
  scenes::SceneDescription scene;
  scene.name = "box-room";
  scene.floor_min = Eigen::Vector2d(0, 0);
  scene.floor_max = Eigen::Vector2d(kRoomX, kRoomY);
  scene.ceiling_height_m = kRoomZ;
  const double t = 0.2;
  const Eigen::Vector3d centre(kRoomX / 2, kRoomY / 2, kRoomZ / 2);
  AddBox(scene, {kRoomX + 2 * t, kRoomY + 2 * t, t}, {centre.x(), centre.y(), -t / 2});
  AddBox(scene, {kRoomX + 2 * t, kRoomY + 2 * t, t}, {centre.x(), centre.y(), kRoomZ + t / 2});
  AddBox(scene, {t, kRoomY + 2 * t, kRoomZ}, {-t / 2, centre.y(), centre.z()});
  AddBox(scene, {t, kRoomY + 2 * t, kRoomZ}, {kRoomX + t / 2, centre.y(), centre.z()});
  AddBox(scene, {kRoomX, t, kRoomZ}, {centre.x(), -t / 2, centre.z()});
  AddBox(scene, {kRoomX, t, kRoomZ}, {centre.x(), kRoomY + t / 2, centre.z()});
  AddBox(scene, kPillarMax - kPillarMin, 0.5 * (kPillarMin + kPillarMax));
  scene.robot.camera_height_m = 1.6;
  scene.robot_start = Pose2{.x = 2.0, .y = 1.5, .yaw = 0.0};
  return scene;
}

double AnalyticRange(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction) {
  const Eigen::Vector3d room(kRoomX, kRoomY, kRoomZ);
  double exit = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (direction[axis] > 0.0) exit = std::min(exit, (room[axis] - origin[axis]) / direction[axis]);
    if (direction[axis] < 0.0) exit = std::min(exit, -origin[axis] / direction[axis]);
  }
  return std::min(exit, EntryDistance(origin, direction, kPillarMin, kPillarMax));
}

double DistanceToSurfaces(const Eigen::Vector3d& p) {
  double d = std::min({std::abs(p.x()), std::abs(p.x() - kRoomX), std::abs(p.y()),
                       std::abs(p.y() - kRoomY), std::abs(p.z()), std::abs(p.z() - kRoomZ)});
  // Outside the pillar: Euclidean distance to the box; inside: distance to its nearest face.
  const Eigen::Vector3d below = (kPillarMin - p).cwiseMax(0.0);
  const Eigen::Vector3d above = (p - kPillarMax).cwiseMax(0.0);
  const double outside = (below + above).norm();
  if (outside > 0.0) return std::min(d, outside);
  const Eigen::Vector3d to_min = p - kPillarMin;
  const Eigen::Vector3d to_max = kPillarMax - p;
  return std::min(d, std::min(to_min.minCoeff(), to_max.minCoeff()));
}

std::filesystem::path TempDir(const std::string& name) {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("semloc_sim_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

bool SameBits(float a, float b) { return std::memcmp(&a, &b, sizeof(float)) == 0; }

int CountDifferingPoints(const LaserScan& a, const LaserScan& b) {
  int differing = 0;
  for (std::size_t i = 0; i < a.points.size() && i < b.points.size(); ++i) {
    const LaserPoint& p = a.points[i];
    const LaserPoint& q = b.points[i];
    bool same = SameBits(p.range, q.range) && SameBits(p.true_range, q.true_range) &&
                SameBits(p.time, q.time) && p.instance_id == q.instance_id &&
                p.class_id == q.class_id && p.status == q.status;
    for (int axis = 0; axis < 3; ++axis) {
      same = same && SameBits(p.xyz[axis], q.xyz[axis]) &&
             SameBits(p.origin[axis], q.origin[axis]) &&
             SameBits(p.direction[axis], q.direction[axis]);
    }
    differing += same ? 0 : 1;
  }
  return differing;
}

}  // namespace semloc::sim::testing
