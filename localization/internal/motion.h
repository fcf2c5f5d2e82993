#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/odometry.h"

namespace semloc::localization::internal {

// A frame's odometry composed (MotionNoiseOptions::compose_readings): the displacement
// (x forward, y left, metres; heading change, radians) in the frame of the pose where the
// readings start, as a Gaussian mean + sqrt_covariance * z, z ~ N(0, I_3).
struct ComposedMotion {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  Eigen::Matrix3d sqrt_covariance = Eigen::Matrix3d::Zero();  // symmetric square root.
};

// Eq. 5 applied to every reading after the first (finite, dt >= 0: the caller checks), the
// noise dV ~ N(0, sigma_v_mps^2), dOmega ~ N(0, sigma_w_radps^2) of each reading propagated to
// first order: delta_i = F_i delta_(i-1) + G_i (dV_i, dOmega_i).
ComposedMotion ComposeReadings(const std::vector<OdometrySample>& readings, double sigma_v_mps,
                               double sigma_w_radps);

}  // namespace semloc::localization::internal
