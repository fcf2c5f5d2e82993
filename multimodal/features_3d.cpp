#include "multimodal/features_3d.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/validation.h"

namespace semloc::multimodal {

Eigen::Isometry3d FloorFromCamera(const CameraSensor& sensor) {
  // F's axes in R: x = -y_R (right), y = z_R (up), z = x_R (forward); same origin.
  Eigen::Matrix3d R_floor_robot;
  R_floor_robot << 0, -1, 0, 0, 0, 1, 1, 0, 0;
  Eigen::Isometry3d T_floor_robot = Eigen::Isometry3d::Identity();
  T_floor_robot.linear() = R_floor_robot;
  return T_floor_robot * sensor.T_robot_camera();
}

std::string Features3dOptions::Validate() const {
  std::string v;
  const std::string p = "Features3dOptions";
  RequireFinite(v, outer_fraction >= 0.0 && outer_fraction < 0.5, p, "outer_fraction",
                outer_fraction, "in [0, 0.5)");
  RequireFinite(v, min_points >= 1, p, "min_points", min_points, ">= 1");
  return v;
}

std::vector<int> ShrinkToInner(const std::vector<Eigen::Vector3d>& points, double outer_fraction) {
  const int n = static_cast<int>(points.size());
  if (n == 0) return {};
  // Per axis, the values at ranks floor(f n) and n - 1 - floor(f n) bound what is kept.
  const int cut = static_cast<int>(std::floor(outer_fraction * n));
  Eigen::Vector3d low, high;
  std::vector<double> values(n);
  for (int axis = 0; axis < 3; ++axis) {
    for (int i = 0; i < n; ++i) values[i] = points[i][axis];
    std::nth_element(values.begin(), values.begin() + cut, values.end());
    low[axis] = values[cut];
    std::nth_element(values.begin(), values.begin() + (n - 1 - cut), values.end());
    high[axis] = values[n - 1 - cut];
  }
  std::vector<int> kept;
  for (int i = 0; i < n; ++i) {
    if ((points[i].array() >= low.array()).all() && (points[i].array() <= high.array()).all()) {
      kept.push_back(i);
    }
  }
  return kept;
}

Features3d ComputeFeatures3d(const SceneRepresentation& scene, const PixelBox& box,
                             const Eigen::Isometry3d& T_floor_camera,
                             const Features3dOptions& options) {
  ThrowIfInvalid(options.Validate());
  // Only the layout is checked here: the full Validate walks every pixel, which a detector
  // computing features for hundreds of windows of one image cannot pay each time.
  const size_t pixels = static_cast<size_t>(scene.rgb.width) * scene.rgb.height;
  if (scene.points_m.width != scene.rgb.width || scene.points_m.height != scene.rgb.height ||
      scene.normals.width != scene.rgb.width || scene.normals.height != scene.rgb.height ||
      scene.points_m.channels != 3 || scene.normals.channels != 3 ||
      scene.points_m.data.size() != 3 * pixels || scene.normals.data.size() != 3 * pixels) {
    throw InputError(
        "ComputeFeatures3d: the scene representation's points and normals must be "
        "3-channel images of the colour image's size");
  }
  const int width = scene.rgb.width, height = scene.rgb.height;
  std::vector<Eigen::Vector3d> points, normals;
  const Eigen::Matrix3d R = T_floor_camera.linear();
  for (int v = std::max(0, box.v0); v <= std::min(height - 1, box.v1); ++v) {
    for (int u = std::max(0, box.u0); u <= std::min(width - 1, box.u1); ++u) {
      const float* p = &scene.points_m.data[(static_cast<size_t>(v) * width + u) * 3];
      const float* n = &scene.normals.data[(static_cast<size_t>(v) * width + u) * 3];
      if (!std::isfinite(p[0]) || !std::isfinite(n[0])) continue;
      points.push_back(T_floor_camera * Eigen::Vector3d(p[0], p[1], p[2]));
      normals.push_back(R * Eigen::Vector3d(n[0], n[1], n[2]));
    }
  }
  Features3d f;
  const std::vector<int> kept = ShrinkToInner(points, options.outer_fraction);
  f.points = static_cast<int>(kept.size());
  if (f.points < options.min_points) return f;
  f.valid = true;
  // Eq. 5 for the points and for the normals.
  Eigen::Vector3d mu_x = Eigen::Vector3d::Zero(), mu_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d min_x = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d max_x = Eigen::Vector3d::Constant(-INFINITY);
  for (int i : kept) {
    mu_x += points[i];
    mu_n += normals[i];
    min_x = min_x.cwiseMin(points[i]);
    max_x = max_x.cwiseMax(points[i]);
  }
  mu_x /= f.points;
  mu_n /= f.points;
  Eigen::Matrix3d sigma_x = Eigen::Matrix3d::Zero(), sigma_n = Eigen::Matrix3d::Zero();
  for (int i : kept) {
    sigma_x += (points[i] - mu_x) * (points[i] - mu_x).transpose();
    sigma_n += (normals[i] - mu_n) * (normals[i] - mu_n).transpose();
  }
  sigma_x /= f.points;
  sigma_n /= f.points;
  const double object_width = max_x.x() - min_x.x();   // eq. 9.
  const double object_height = max_x.y() - min_x.y();  // eq. 10.
  const double area = object_width * object_height;    // eq. 11.
  const double n_y = std::clamp(mu_n.y(), -1.0, 1.0);
  f.values = {mu_x.y(),
              mu_x.y() * mu_x.y(),
              mu_x.z(),
              mu_x.z() * mu_x.z(),
              sigma_x(0, 0) + sigma_x(2, 2),
              sigma_x(1, 1),
              sigma_n(0, 0) + sigma_n(2, 2),
              sigma_n(1, 1),
              n_y,
              std::sqrt(1.0 - n_y * n_y),
              n_y * n_y,
              object_width,
              object_height,
              area,
              object_width * object_width,
              object_height * object_height,
              area * area};
  return f;
}

}  // namespace semloc::multimodal
