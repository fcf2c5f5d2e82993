#pragma once

#include <Eigen/Core>
#include <optional>
#include <random>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/object_map.h"
#include "localization/floor_plan.h"
#include "localization/grid_localizer.h"
#include "localization/internal/pose_arrays.h"
#include "localization/particle_filter_options.h"

namespace semloc::localization::internal {

// Sensor resetting (SensorResetOptions): draws poses around the best and runner-up modes of a
// seed 001 grid localizer run on the observation's heatmap peaks.
class SensorReset {
 public:
  // The grid covers [area_min, area_max] (world metres) and associates within `range_m`.
  // Throws semloc::InputError as GridLocalizer does.
  SensorReset(const SensorResetOptions& options, double range_m, const ObjectMap& map,
              const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
              const std::optional<FloorPlan>& floor_plan);

  // Appends `count` poses around the grid modes of `heatmaps`' peaks to `out`, each placed on
  // the free floor of `floor_plan` (when given) if a few tries allow; returns how many it
  // appended (0 if the peaks are too few).
  int Append(const std::vector<BearingHeatmap>& heatmaps, int count, const FloorPlan* floor_plan,
             std::mt19937_64& rng, PoseArrays& out) const;
  // Appends `count` poses around `modes` (each equally often, spread by sigma_xy_m and
  // sigma_yaw) as Append does; returns how many (0 if `modes` is empty).
  int AppendAround(const std::vector<Pose2>& modes, int count, const FloorPlan* floor_plan,
                   std::mt19937_64& rng, PoseArrays& out) const;

 private:
  SensorResetOptions options_;
  GridLocalizer grid_;
};

}  // namespace semloc::localization::internal
