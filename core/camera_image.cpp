#include "core/camera_image.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "core/internal/image_checks.h"
#include "core/validation.h"

namespace semloc {
Eigen::Isometry3d CameraSensor::T_robot_camera() const {
  // Columns: the optical axes (x right, y down, z forward) in the body frame (x forward, y left,
  // z up).
  Eigen::Matrix3d R_body_optical;
  R_body_optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  // Looking up turns x towards +z: a negative rotation about the body's y (left) axis.
  const Eigen::Matrix3d R_robot_body = (Eigen::AngleAxisd(mount_yaw, Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(-mount_pitch, Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(mount_roll, Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = R_robot_body * R_body_optical;
  pose.translation() = mount_xyz_m;
  return pose;
}

Eigen::Isometry3d CameraPoseInWorld(const Pose2& T_world_robot, const CameraSensor& sensor) {
  Eigen::Isometry3d T_world_robot_3d = Eigen::Isometry3d::Identity();
  T_world_robot_3d.linear() =
      Eigen::AngleAxisd(T_world_robot.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T_world_robot_3d.translation() = Eigen::Vector3d(T_world_robot.x, T_world_robot.y, 0.0);
  return T_world_robot_3d * sensor.T_robot_camera();
}

std::string CameraSensor::Validate() const {
  std::string v = intrinsics.Validate();
  const std::string p = "CameraSensor";
  for (int i = 0; i < 3; ++i) {
    const std::string field = "mount_xyz_m[" + std::to_string(i) + "]";
    RequireFinite(v, true, p, field.c_str(), mount_xyz_m[i], "finite (metres)");
  }
  RequireFinite(v, true, p, "mount_yaw", mount_yaw, "finite (radians)");
  RequireFinite(v, true, p, "mount_pitch", mount_pitch, "finite (radians)");
  RequireFinite(v, true, p, "mount_roll", mount_roll, "finite (radians)");
  return v;
}

std::string CameraImage::Validate() const {
  std::ostringstream out;
  out << camera.Validate();
  internal::CheckImageShape(rgb, "CameraImage", "rgb", camera.width, camera.height, 3, out);
  internal::CheckImageShape(range, "CameraImage", "range", camera.width, camera.height, 1, out);
  internal::CheckImageShape(class_id, "CameraImage", "class_id", camera.width, camera.height, 1,
                            out);
  internal::CheckImageShape(instance_id, "CameraImage", "instance_id", camera.width, camera.height,
                            1, out);
  return out.str();
}

ImageF32 DepthFromRange(const PinholeCamera& camera, const ImageF32& range) {
  if (range.width != camera.width || range.height != camera.height || range.channels != 1) {
    throw std::invalid_argument("DepthFromRange: range image is not the camera's size");
  }
  ImageF32 depth(camera.width, camera.height, 1);
  for (int v = 0; v < camera.height; ++v) {
    const double y = (v + 0.5 - camera.cy) / camera.fy;
    for (int u = 0; u < camera.width; ++u) {
      const double x = (u + 0.5 - camera.cx) / camera.fx;
      // A unit of depth along this pixel's ray covers sqrt(1 + x^2 + y^2) of range.
      depth.at(u, v) = static_cast<float>(range.at(u, v) / std::sqrt(1.0 + x * x + y * y));
    }
  }
  return depth;
}

}  // namespace semloc
