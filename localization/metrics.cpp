#include "localization/metrics.h"

#include <cmath>

namespace semloc::localization {

PoseError ComputePoseError(const Pose2& estimate, const Pose2& truth) {
  return {std::hypot(estimate.x - truth.x, estimate.y - truth.y),
          std::abs(AngleDifference(estimate.yaw, truth.yaw))};
}

std::optional<int> ConvergedStep(const std::vector<PoseError>& errors,
                                 const ConvergenceCriteria& criteria) {
  std::optional<int> step;
  for (int k = static_cast<int>(errors.size()); k >= 1; --k) {
    const PoseError& e = errors[k - 1];
    if (!(e.position_m < criteria.max_position_m && e.heading < criteria.max_heading)) break;
    step = k;
  }
  return step;
}

std::optional<double> MeanPositionErrorFrom(const std::vector<PoseError>& errors, int from_step) {
  if (from_step < 1 || from_step > static_cast<int>(errors.size())) return std::nullopt;
  double sum = 0.0;
  for (std::size_t k = from_step - 1; k < errors.size(); ++k) sum += errors[k].position_m;
  return sum / static_cast<double>(errors.size() - (from_step - 1));
}

}  // namespace semloc::localization
