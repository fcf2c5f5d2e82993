#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/pose2.h"
#include "localization/particle_filter_options.h"

namespace semloc::localization {

// One mode of a weighted pose cloud (e.g. the particle posterior).
struct PoseMode {
  Pose2 pose;         // weighted mean position, circular mean heading.
  double mass = 0.0;  // fraction of the total weight, (0, 1].
  int num_particles = 0;
};

struct PoseModes {
  Pose2 estimate;               // the heaviest mode's pose, or the heaviest cell's if no mode.
  std::vector<PoseMode> modes;  // heaviest first.
};

// The modes (PoseModeOptions) of poses (x[i], y[i], yaw[i]) (world metres, radians) with
// weights w[i] >= 0 summing to `total` > 0, binned on cells of options.cell_m over
// [area_min, area_max]; poses outside fall into the nearest border cell. All four vectors have
// the same size.
PoseModes FindPoseModes(const std::vector<double>& x, const std::vector<double>& y,
                        const std::vector<double>& yaw, const std::vector<double>& w, double total,
                        const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
                        const PoseModeOptions& options);

}  // namespace semloc::localization
