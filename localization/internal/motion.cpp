#include "localization/internal/motion.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace semloc::localization::internal {

ComposedMotion ComposeReadings(const std::vector<OdometrySample>& readings, double sigma_v_mps,
                               double sigma_w_radps) {
  double x = 0.0, y = 0.0, heading = 0.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  const Eigen::Matrix2d q =
      Eigen::Vector2d(sigma_v_mps * sigma_v_mps, sigma_w_radps * sigma_w_radps).asDiagonal();
  for (std::size_t i = 1; i < readings.size(); ++i) {
    const double v = readings[i].v, w = readings[i].w;
    const double dt = readings[i].timestamp - readings[i - 1].timestamp;
    const double mid = heading + 0.5 * w * dt;  // eq. 5's heading over the reading.
    const double c = std::cos(mid), s = std::sin(mid);
    Eigen::Matrix3d f = Eigen::Matrix3d::Identity();
    f(0, 2) = -v * dt * s;
    f(1, 2) = v * dt * c;
    Eigen::Matrix<double, 3, 2> g;
    g << dt * c, -0.5 * v * dt * dt * s,  //
        dt * s, 0.5 * v * dt * dt * c,    //
        0.0, dt;
    covariance = f * covariance * f.transpose() + g * q * g.transpose();
    x += v * dt * c;
    y += v * dt * s;
    heading += w * dt;
  }
  ComposedMotion motion;
  motion.mean = Eigen::Vector3d(x, y, heading);
  // The symmetric square root tolerates the singular covariances of zero sigmas or no motion.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d root = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  motion.sqrt_covariance =
      eigen.eigenvectors() * root.asDiagonal() * eigen.eigenvectors().transpose();
  return motion;
}

}  // namespace semloc::localization::internal
