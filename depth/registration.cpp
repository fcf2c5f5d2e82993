#include "depth/registration.h"

#include <cmath>
#include <utility>

#include "core/error.h"
#include "depth/internal/nearest_depths.h"

namespace semloc::depth {

Eigen::Isometry3d ToIsometry(const Pose2& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  return T;
}

RegisteredDepth RegisterScan(const LaserScan& scan, const RegistrationGeometry& geometry) {
  const PinholeCamera& camera = geometry.camera;
  ThrowIfInvalid(camera.Validate() + scan.Validate(), "registration");
  if (geometry.camera_depth_m && (geometry.camera_depth_m->width != camera.width ||
                                  geometry.camera_depth_m->height != camera.height ||
                                  geometry.camera_depth_m->channels != 1)) {
    throw InputError("registration: camera depth is " +
                     std::to_string(geometry.camera_depth_m->width) + "x" +
                     std::to_string(geometry.camera_depth_m->height) + "; expected the camera's " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  const Eigen::Isometry3d T_camera_scan =
      (ToIsometry(geometry.T_world_robot_at_image) * geometry.T_robot_camera).inverse() *
      ToIsometry(geometry.T_world_scan);
  RegisteredDepth out;
  internal::NearestDepths nearest;
  for (const LaserPoint& point : scan.points) {
    if (point.status != LaserReturn::kHit || !point.xyz.allFinite()) continue;
    ++out.stats.hits;
    const Eigen::Vector3d p_C = T_camera_scan * point.xyz.cast<double>();
    if (p_C.z() <= 1e-6) {
      ++out.stats.behind;
      continue;
    }
    const Eigen::Vector2d uv = camera.Project(p_C);
    const int u = static_cast<int>(std::floor(uv.x())), v = static_cast<int>(std::floor(uv.y()));
    if (u < 0 || v < 0 || u >= camera.width || v >= camera.height) {
      ++out.stats.outside;
      continue;
    }
    if (geometry.camera_depth_m) {
      const float seen = geometry.camera_depth_m->at(u, v);
      const double margin = geometry.occlusion_margin_m + geometry.occlusion_fraction * p_C.z();
      if (std::isfinite(seen) && p_C.z() > seen + margin) {
        ++out.stats.occluded;
        continue;
      }
    }
    if (!nearest.Add(v * camera.width + u, static_cast<float>(p_C.z()))) ++out.stats.same_pixel;
  }
  out.depth = nearest.ToSparseDepth(camera.width, camera.height);
  out.stats.kept = static_cast<int>(out.depth.pixels.size());
  return out;
}

RegistrationGeometry StandingGeometry(const CameraSensor& sensor, const Pose2& T_world_robot,
                                      Image<float> camera_depth_m) {
  RegistrationGeometry geometry;
  geometry.camera = sensor.intrinsics;
  geometry.T_robot_camera = sensor.T_robot_camera();
  geometry.T_world_robot_at_image = T_world_robot;
  geometry.T_world_scan = T_world_robot;
  if (!camera_depth_m.empty()) geometry.camera_depth_m = std::move(camera_depth_m);
  return geometry;
}

}  // namespace semloc::depth
