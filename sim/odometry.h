#pragma once

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "core/odometry.h"
#include "core/pose2.h"
#include "scenes/scene.h"

namespace semloc::sim {

// Noise of measured odometry, seed 000 eq. 5: every reading's v and w get independent
// zero-mean Gaussian errors dV ~ N(0, sigma_v^2) and dOmega ~ N(0, sigma_w^2). Seed 000 gives
// no values; the defaults are mild (a few per cent of walking speed). The errors are per
// reading, so at a fixed sigma a faster odometry rate averages them down: the heading error
// after time T has standard deviation sigma_w * sqrt(T * dt) for readings dt apart.
struct OdometryNoiseOptions {
  double sigma_v = 0.02;              // m/s, >= 0.
  double sigma_w = 0.01745329251994;  // rad/s (1 deg/s), >= 0.

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// The odometry noise a scene asks for (robot.odometry.sigma_v, sigma_w_deg).
OdometryNoiseOptions OdometryNoiseOptionsOf(const scenes::SceneDescription& scene);

// The readings an odometer reports while the robot follows `truth` (true speeds, see
// OdometrySample): same timestamps, v and w with the noise of `options` drawn from `rng` in
// reading order (v then w). The first reading (the log's start) is copied unchanged. With both
// sigmas 0 the result equals `truth` exactly. Throws semloc::InputError if options are invalid.
std::vector<OdometrySample> MeasureOdometry(const std::vector<OdometrySample>& truth,
                                            const OdometryNoiseOptions& options,
                                            std::mt19937_64& rng);

// The covariance of the dead-reckoning error (x, y, yaw; metres, metres, radians; world frame)
// at every reading when DeadReckon integrates MeasureOdometry(truth) from the true start:
// eq. 5 linearised about the true path, P' = F P F^T + G diag(sigma_v^2, sigma_w^2) G^T,
// starting from P = 0. Accurate while the heading error stays small (a few degrees). Throws
// semloc::InputError if options are invalid or timestamps do not increase.
std::vector<Eigen::Matrix3d> PredictDeadReckoningCovariance(
    const Pose2& start, const std::vector<OdometrySample>& truth,
    const OdometryNoiseOptions& options);

}  // namespace semloc::sim
