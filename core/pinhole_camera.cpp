#include "core/pinhole_camera.h"

#include <cmath>

#include "core/validation.h"

namespace semloc {

PinholeCamera PinholeCamera::FromFieldOfView(int width, int height, double hfov) {
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = 0.5 * width / std::tan(0.5 * hfov);
  camera.fy = camera.fx;
  camera.cx = 0.5 * width;
  camera.cy = 0.5 * height;
  return camera;
}

Eigen::Vector3d PinholeCamera::PointAtPixel(int u, int v, double depth_m) const {
  return {(u + 0.5 - cx) / fx * depth_m, (v + 0.5 - cy) / fy * depth_m, depth_m};
}

Eigen::Vector2d PinholeCamera::Project(const Eigen::Vector3d& point_C) const {
  return {fx * point_C.x() / point_C.z() + cx, fy * point_C.y() / point_C.z() + cy};
}

std::string PinholeCamera::Validate() const {
  std::string v;
  const std::string p = "PinholeCamera";
  RequireFinite(v, width >= 1, p, "width", width, ">= 1 (pixels)");
  RequireFinite(v, height >= 1, p, "height", height, ">= 1 (pixels)");
  RequireFinite(v, fx > 0.0, p, "fx", fx, "> 0 (pixels)");
  RequireFinite(v, fy > 0.0, p, "fy", fy, "> 0 (pixels)");
  RequireFinite(v, true, p, "cx", cx, "finite (pixels)");
  RequireFinite(v, true, p, "cy", cy, "finite (pixels)");
  return v;
}

}  // namespace semloc
