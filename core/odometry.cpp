#include "core/odometry.h"

#include <cmath>
#include <string>

#include "core/angles.h"
#include "core/error.h"
#include "core/validation.h"

namespace semloc {
std::string OdometryModel::Validate(const std::string& prefix) const {
  std::string v;
  RequireFinite(v, rate_hz > 0.0, prefix, "rate_hz", rate_hz, "a finite number > 0 (Hz)");
  RequireFinite(v, sigma_v_mps >= 0.0, prefix, "sigma_v_mps", sigma_v_mps,
                "a finite number >= 0 (m/s)");
  RequireFinite(v, sigma_w_radps >= 0.0, prefix, "sigma_w_radps", sigma_w_radps,
                "a finite number >= 0 (rad/s)");
  RequireFinite(v, slip >= 0.0 && slip < 1.0, prefix, "slip", slip, "a number in [0, 1)");
  RequireFinite(v, std::isfinite(bias_w_radps), prefix, "bias_w_radps", bias_w_radps,
                "a finite number (rad/s)");
  RequireFinite(v, dropout >= 0.0 && dropout < 1.0, prefix, "dropout", dropout,
                "a number in [0, 1)");
  return v;
}

Pose2 PredictMotion(const Pose2& T_world_robot, double v, double w, double dt) {
  const double turn = w * dt;
  const double heading = T_world_robot.yaw + 0.5 * turn;
  return Pose2{T_world_robot.x + v * dt * std::cos(heading),
               T_world_robot.y + v * dt * std::sin(heading), WrapAngle(T_world_robot.yaw + turn)};
}

std::vector<Pose2> DeadReckon(const Pose2& start, const std::vector<OdometrySample>& samples) {
  std::vector<Pose2> poses;
  if (samples.empty()) return poses;
  poses.reserve(samples.size());
  poses.push_back(start);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const OdometrySample& sample = samples[i];
    const double dt = sample.timestamp - samples[i - 1].timestamp;
    if (!(dt > 0.0) || !std::isfinite(dt) || !std::isfinite(sample.v) || !std::isfinite(sample.w)) {
      throw InputError("odometry[" + std::to_string(i) + "] = (t " +
                       std::to_string(sample.timestamp) + ", v " + std::to_string(sample.v) +
                       ", w " + std::to_string(sample.w) +
                       "): expected finite values and a timestamp after the previous one");
    }
    poses.push_back(PredictMotion(poses.back(), sample.v, sample.w, dt));
  }
  return poses;
}

}  // namespace semloc
