#include "localization/internal/likelihood_modes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/angles.h"
#include "localization/internal/pose_arrays.h"

namespace semloc::localization::internal {

std::vector<Pose2> LikelihoodModes(const LikelihoodModel& model,
                                   const std::vector<BearingHeatmap>& heatmaps,
                                   const std::vector<ObservedClass>& observed,
                                   const VisibilityTable& visibility, const FloorPlan* floor_plan,
                                   const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
                                   const SensorResetOptions& options) {
  const double cell = options.cell_m;
  const int nx = std::max(1, static_cast<int>(std::ceil((area_max.x() - area_min.x()) / cell)));
  const int ny = std::max(1, static_cast<int>(std::ceil((area_max.y() - area_min.y()) / cell)));
  PoseArrays cells;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const Eigen::Vector2d centre = area_min + cell * Eigen::Vector2d(i + 0.5, j + 0.5);
      if (floor_plan && !floor_plan->IsFree(centre)) continue;
      cells.Append(centre.x(), centre.y(), 0.0);
    }
  }
  const std::size_t n = cells.x.size();
  if (n == 0) return {};
  // Each cell keeps its best heading: one heading at a time bounds the memory to one row of
  // cells, and the fast likelihood takes the whole row at once.
  std::vector<double> best(n, -std::numeric_limits<double>::infinity()), best_yaw(n, 0.0);
  std::vector<double> score(n);
  const int headings = std::max(1, static_cast<int>(std::lround(kTwoPi / options.heading_step)));
  for (int h = 0; h < headings; ++h) {
    const double yaw = WrapAngle(-kPi + h * kTwoPi / headings);
    std::fill(cells.yaw.begin(), cells.yaw.end(), yaw);
    model.Compute(cells, heatmaps, observed, visibility, floor_plan, score.data());
    for (std::size_t c = 0; c < n; ++c) {
      if (score[c] > best[c]) {
        best[c] = score[c];
        best_yaw[c] = yaw;
      }
    }
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  // Ties break by cell index, so the modes do not depend on the sort's implementation.
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return best[a] != best[b] ? best[a] > best[b] : a < b;
  });
  std::vector<Pose2> modes;
  const double separation2 = options.separation_m * options.separation_m;
  for (std::size_t c : order) {
    if (static_cast<int>(modes.size()) >= options.num_modes) break;
    const bool near_better = std::any_of(modes.begin(), modes.end(), [&](const Pose2& m) {
      const double dx = m.x - cells.x[c], dy = m.y - cells.y[c];
      return dx * dx + dy * dy < separation2;
    });
    if (!near_better) modes.push_back({cells.x[c], cells.y[c], best_yaw[c]});
  }
  return modes;
}

}  // namespace semloc::localization::internal
