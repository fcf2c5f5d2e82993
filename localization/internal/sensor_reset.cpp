#include "localization/internal/sensor_reset.h"

#include <algorithm>

#include "core/angles.h"
#include "core/bearings.h"

namespace semloc::localization::internal {
namespace {

GridLocalizerOptions GridOptions(const SensorResetOptions& options, double range_m) {
  GridLocalizerOptions grid;
  grid.cell_m = options.cell_m;
  grid.heading_step = options.heading_step;
  grid.max_range_m = range_m;
  grid.num_runner_ups = options.num_modes - 1;
  grid.runner_up_separation_m = options.separation_m;
  grid.num_candidates = std::max(grid.num_candidates, options.num_modes);
  return grid;
}

}  // namespace

SensorReset::SensorReset(const SensorResetOptions& options, double range_m, const ObjectMap& map,
                         const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
                         const std::optional<FloorPlan>& floor_plan)
    : options_(options),
      grid_(GridOptions(options, range_m), map, area_min, area_max, floor_plan) {}

int SensorReset::Append(const std::vector<BearingHeatmap>& heatmaps, int count,
                        const FloorPlan* floor_plan, std::mt19937_64& rng, PoseArrays& out) const {
  LabelledBearings peaks;
  for (const BearingHeatmap& h : heatmaps) {
    const LabelledBearings p = PeaksOfHeatmap(h, options_.peak_threshold, options_.peak_separation);
    peaks.insert(peaks.end(), p.begin(), p.end());
  }
  if (static_cast<int>(peaks.size()) < options_.min_peaks) return 0;
  const GridLocalizerResult located = grid_.Locate(peaks);
  std::vector<Pose2> modes = {located.best.pose};
  for (const GridPose& g : located.runner_ups) modes.push_back(g.pose);
  return AppendAround(modes, count, floor_plan, rng, out);
}

int SensorReset::AppendAround(const std::vector<Pose2>& modes, int count,
                              const FloorPlan* floor_plan, std::mt19937_64& rng,
                              PoseArrays& out) const {
  if (modes.empty()) return 0;
  std::normal_distribution<double> xy(0.0, 1.0);
  for (int m = 0; m < count; ++m) {
    const Pose2& mode = modes[m % modes.size()];
    double x = mode.x, y = mode.y;
    // A few tries to land on the free floor; the mode itself (free by construction) after.
    for (int attempt = 0; attempt < 4; ++attempt) {
      const double tx = mode.x + options_.sigma_xy_m * xy(rng);
      const double ty = mode.y + options_.sigma_xy_m * xy(rng);
      if (!floor_plan || floor_plan->IsFree({tx, ty})) {
        x = tx;
        y = ty;
        break;
      }
    }
    out.Append(x, y, WrapAngle(mode.yaw + options_.sigma_yaw * xy(rng)));
  }
  return count;
}

}  // namespace semloc::localization::internal
