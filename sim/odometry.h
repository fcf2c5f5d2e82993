#pragma once

#include <Eigen/Core>
#include <random>
#include <vector>

#include "core/odometry.h"
#include "core/pose2.h"

namespace semloc::sim {

// The readings an odometer with `model`'s noise (core/odometry.h; a scene's is
// SceneDescription::robot.odometry) reports while the robot follows `truth` (true speeds, see
// OdometrySample): same timestamps, v and w with errors drawn from `rng` in reading order (v
// then w). The first reading (the log's start) is copied unchanged. With both sigmas 0 the
// result equals `truth` exactly. model.rate_hz is not used: `truth` has the readings.
// Throws semloc::InputError if `model` is invalid.
std::vector<OdometrySample> MeasureOdometry(const std::vector<OdometrySample>& truth,
                                            const OdometryModel& model, std::mt19937_64& rng);

// The covariance of the dead-reckoning error (x, y, yaw; metres, metres, radians; world frame)
// at every reading when DeadReckon integrates MeasureOdometry(truth) from the true start:
// eq. 5 linearised about the true path, P' = F P F^T + G diag(sigma_v^2, sigma_w^2) G^T,
// starting from P = 0. Accurate while the heading error stays small (a few degrees). Throws
// semloc::InputError if `model` is invalid or timestamps do not increase.
std::vector<Eigen::Matrix3d> PredictDeadReckoningCovariance(
    const Pose2& start, const std::vector<OdometrySample>& truth, const OdometryModel& model);

}  // namespace semloc::sim
