#include "sim/internal/frustum.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace semloc::sim::internal {

Eigen::Matrix3d EyeFromWorld(const PerspectiveView& view, double yaw) {
  return view.R_eye_camera *
         Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix().transpose();
}

Eigen::Matrix4f ProjectionOf(const PerspectiveView& view, double near_m) {
  const double l = view.left(), r = view.right(), b = view.bottom(), t = view.top();
  Eigen::Matrix4d projection = Eigen::Matrix4d::Zero();
  projection(0, 0) = 2.0 / (r - l);
  projection(0, 2) = (r + l) / (r - l);
  projection(1, 1) = 2.0 / (t - b);
  projection(1, 2) = (t + b) / (t - b);
  projection(2, 3) = near_m;
  projection(3, 2) = -1.0;
  return projection.cast<float>();
}

bool SphereInFrustum(const PerspectiveView& view, const Eigen::Matrix3d& R_eye_world,
                     const Eigen::Vector3d& centre, const Eigen::Vector3d& sphere_centre,
                     double radius, double near_m) {
  const Eigen::Vector3d c = R_eye_world * (sphere_centre - centre);
  if (-c.z() < near_m - radius) return false;
  // Side planes through the eye; inward normals (unnormalised) and signed distances.
  const Eigen::Vector3d normals[4] = {{1.0, 0.0, view.left()},
                                      {-1.0, 0.0, -view.right()},
                                      {0.0, 1.0, view.bottom()},
                                      {0.0, -1.0, -view.top()}};
  for (const Eigen::Vector3d& n : normals) {
    if (n.dot(c) < -radius * n.norm()) return false;
  }
  return true;
}

bool InFrustum(const PerspectiveView& view, const Eigen::Matrix3d& R_eye_world,
               const Eigen::Vector3d& centre, const WorldInstance& instance, double near_m) {
  return SphereInFrustum(view, R_eye_world, centre, instance.sphere_centre, instance.sphere_radius,
                         near_m);
}

std::optional<cv::Rect> ProjectedRect(const PerspectiveView& view,
                                      const Eigen::Matrix3d& R_eye_world,
                                      const Eigen::Vector3d& centre, const WorldInstance& instance,
                                      double near_m) {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d eye =
        R_eye_world *
        (instance.world_box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)) - centre);
    if (-eye.z() < near_m) return cv::Rect(0, 0, view.width, view.height);
    const double x = view.cx + view.focal_x_px * eye.x() / -eye.z();
    const double y = view.cy + view.focal_y_px * eye.y() / -eye.z();
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
    min_y = std::min(min_y, y);
    max_y = std::max(max_y, y);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(min_x)) - 1);
  const int y0 = std::max(0, static_cast<int>(std::floor(min_y)) - 1);
  const int x1 = std::min(view.width, static_cast<int>(std::ceil(max_x)) + 1);
  const int y1 = std::min(view.height, static_cast<int>(std::ceil(max_y)) + 1);
  if (x1 <= x0 || y1 <= y0) return std::nullopt;
  return cv::Rect(x0, y0, x1 - x0, y1 - y0);
}

}  // namespace semloc::sim::internal
