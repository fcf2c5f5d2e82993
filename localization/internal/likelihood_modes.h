#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/pose2.h"
#include "localization/floor_plan.h"
#include "localization/internal/likelihood.h"
#include "localization/internal/visibility.h"
#include "localization/particle_filter_options.h"

namespace semloc::localization::internal {

// The poses the filter's own weights (eq. 6-7) rank best on a grid over [area_min, area_max]
// (world metres): cells of options.cell_m (the free ones of `floor_plan`, when given), headings
// every options.heading_step. At most options.num_modes, best first, each at least
// options.separation_m from every better one. What the initial sensor reset draws around when
// SensorResetOptions::initial_modes is kLikelihood. `observed` comes from model.Prepare on
// `heatmaps`.
std::vector<Pose2> LikelihoodModes(const LikelihoodModel& model,
                                   const std::vector<BearingHeatmap>& heatmaps,
                                   const std::vector<ObservedClass>& observed,
                                   const VisibilityTable& visibility, const FloorPlan* floor_plan,
                                   const Eigen::Vector2d& area_min, const Eigen::Vector2d& area_max,
                                   const SensorResetOptions& options);

}  // namespace semloc::localization::internal
