#include "sim/odometry.h"

#include <cmath>

#include "core/error.h"

namespace semloc::sim {

std::vector<OdometrySample> MeasureOdometry(const std::vector<OdometrySample>& truth,
                                            const OdometryModel& model, std::mt19937_64& rng) {
  ThrowIfInvalid(model.Validate());
  std::vector<OdometrySample> measured = truth;
  // A standard normal scaled by sigma (rather than a distribution built with sigma) keeps the
  // generator's stream the same for every sigma, so runs that differ only in noise level
  // draw the same underlying errors, and sigma = 0 gives exactly the truth.
  std::normal_distribution<double> standard(0.0, 1.0);
  for (std::size_t i = 1; i < measured.size(); ++i) {
    measured[i].v += model.sigma_v_mps * standard(rng);
    measured[i].w += model.sigma_w_radps * standard(rng);
  }
  if (!model.HasFaults()) return measured;
  // Faults draw from their own generator, so switching them on leaves the noise above as it was.
  std::mt19937_64 faults(rng());
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (std::size_t i = 1; i < measured.size(); ++i) {
    measured[i].v *= 1.0 + model.slip;
    measured[i].w += model.bias_w_radps;
    if (model.dropout > 0.0 && unit(faults) < model.dropout) measured[i].v = measured[i].w = 0.0;
  }
  return measured;
}

std::vector<Eigen::Matrix3d> PredictDeadReckoningCovariance(
    const Pose2& start, const std::vector<OdometrySample>& truth, const OdometryModel& model) {
  ThrowIfInvalid(model.Validate());
  std::vector<Eigen::Matrix3d> covariances;
  if (truth.empty()) return covariances;
  const std::vector<Pose2> poses = DeadReckon(start, truth);
  covariances.reserve(truth.size());
  Eigen::Matrix3d P = Eigen::Matrix3d::Zero();
  covariances.push_back(P);
  const Eigen::Vector2d q(model.sigma_v_mps * model.sigma_v_mps,
                          model.sigma_w_radps * model.sigma_w_radps);
  for (std::size_t i = 1; i < truth.size(); ++i) {
    const double dt = truth[i].timestamp - truth[i - 1].timestamp;
    const double v = truth[i].v;
    const double heading = poses[i - 1].yaw + 0.5 * truth[i].w * dt;
    const double c = std::cos(heading);
    const double s = std::sin(heading);
    Eigen::Matrix3d F = Eigen::Matrix3d::Identity();
    F(0, 2) = -v * dt * s;
    F(1, 2) = v * dt * c;
    Eigen::Matrix<double, 3, 2> G;
    G << dt * c, -0.5 * v * dt * dt * s,  //
        dt * s, 0.5 * v * dt * dt * c,    //
        0.0, dt;
    P = F * P * F.transpose() + G * q.asDiagonal() * G.transpose();
    covariances.push_back(P);
  }
  return covariances;
}

}  // namespace semloc::sim
