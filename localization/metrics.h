#pragma once

#include <optional>
#include <vector>

#include "core/angles.h"
#include "core/pose2.h"

namespace semloc::localization {

// Error of an estimate against the truth (both robot in W).
struct PoseError {
  double position_m = 0.0;  // Euclidean distance in xy, metres.
  double heading = 0.0;     // |wrapped yaw difference|, radians, [0, pi].
};

PoseError ComputePoseError(const Pose2& estimate, const Pose2& truth);

// When an error counts as "localized" (docs/formats.md: below 1 m and below 10 deg).
struct ConvergenceCriteria {
  double max_position_m = 1.0;
  double max_heading = DegToRad(10.0);
};

// metrics.json's converged_step (docs/formats.md): the first step k (1-based: errors[0] is step 1)
// such that from k to the end every error is within `criteria`; nullopt if the last step is not (or
// errors is empty).
std::optional<int> ConvergedStep(const std::vector<PoseError>& errors,
                                 const ConvergenceCriteria& criteria = {});

// Mean position error (metres) over steps from_step..end (1-based, inclusive); nullopt if the
// range is empty.
std::optional<double> MeanPositionErrorFrom(const std::vector<PoseError>& errors, int from_step);

}  // namespace semloc::localization
