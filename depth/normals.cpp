#include "depth/normals.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "core/validation.h"

namespace semloc::depth {

std::string NormalOptions::Validate() const {
  std::string v;
  const std::string p = "NormalOptions";
  RequireFinite(v, radius_px >= 1, p, "radius_px", radius_px, ">= 1 (pixels)");
  RequireFinite(v, max_depth_change_fraction > 0.0, p, "max_depth_change_fraction",
                max_depth_change_fraction, "> 0");
  return v;
}

SceneRepresentation MakeSceneRepresentation(const ImageRgb8& rgb, const Image<float>& depth_m,
                                            const PinholeCamera& camera,
                                            const NormalOptions& options) {
  ThrowIfInvalid(options.Validate() + camera.Validate());
  if (rgb.width != camera.width || rgb.height != camera.height || rgb.channels != 3 ||
      depth_m.width != camera.width || depth_m.height != camera.height || depth_m.channels != 1) {
    throw InputError("scene representation: image " + std::to_string(rgb.width) + "x" +
                     std::to_string(rgb.height) + " and depth " + std::to_string(depth_m.width) +
                     "x" + std::to_string(depth_m.height) + "; expected the camera's " +
                     std::to_string(camera.width) + "x" + std::to_string(camera.height));
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  SceneRepresentation scene;
  scene.rgb = rgb;
  scene.points_m = ImageF32(camera.width, camera.height, 3, nan);
  scene.normals = ImageF32(camera.width, camera.height, 3, nan);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const float z = depth_m.at(u, v);
      if (!(std::isfinite(z) && z > 0.0f)) continue;
      const Eigen::Vector3d p = camera.PointAtPixel(u, v, z);
      for (int k = 0; k < 3; ++k) scene.points_m.at(u, v, k) = static_cast<float>(p[k]);
    }
  }
  // Hand-written rather than PCL's IntegralImageNormalEstimation, which crashed (SIGSEGV in
  // computeFeatureFull) on small images with missing depths; a 3x3 covariance per window is cheap.
  const int r = options.radius_px;
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const Eigen::Vector3d centre(scene.points_m.at(u, v, 0), scene.points_m.at(u, v, 1),
                                   scene.points_m.at(u, v, 2));
      if (!centre.allFinite()) continue;
      const double max_change = options.max_depth_change_fraction * centre.z();
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
      int count = 0;
      for (int dv = -r; dv <= r; ++dv) {
        for (int du = -r; du <= r; ++du) {
          const int x = u + du, y = v + dv;
          if (x < 0 || y < 0 || x >= camera.width || y >= camera.height) continue;
          const Eigen::Vector3d q(scene.points_m.at(x, y, 0), scene.points_m.at(x, y, 1),
                                  scene.points_m.at(x, y, 2));
          if (!q.allFinite() || std::abs(q.z() - centre.z()) >
                                    max_change * (1 + std::max(std::abs(du), std::abs(dv)))) {
            continue;
          }
          sum += q;
          outer += q * q.transpose();
          ++count;
        }
      }
      if (count < 3) continue;
      const Eigen::Vector3d mean = sum / count;
      const Eigen::Matrix3d covariance = outer / count - mean * mean.transpose();
      // Footnote 5: the direction of least spread (eigenvalues ascending).
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
      Eigen::Vector3d normal = solver.eigenvectors().col(0);
      if (solver.eigenvalues()[1] <= 0.0 || !normal.allFinite()) continue;  // a line, no plane.
      if (normal.dot(centre) > 0.0) normal = -normal;  // towards the camera at the origin.
      for (int k = 0; k < 3; ++k) scene.normals.at(u, v, k) = static_cast<float>(normal[k]);
    }
  }
  return scene;
}

}  // namespace semloc::depth
