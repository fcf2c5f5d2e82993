#pragma once

#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "core/frame.h"
#include "core/object_map.h"
#include "detection/detector.h"
#include "harness/closed_loop.h"
#include "localization/floor_plan.h"
#include "localization/grid_localizer.h"
#include "localization/particle_filter.h"

namespace semloc::harness::internal {

// What one localizer step gives the loop.
struct LocalizerStep {
  Pose2 estimate;
  int num_modes = 0;
  std::vector<localization::PoseMode> modes;  // PF: the posterior's, heaviest first; else empty.
};

// The loop's view of a localizer: one update per frame from the detector's observation.
class LoopLocalizer {
 public:
  virtual ~LoopLocalizer() = default;
  // Predicts with the frame's odometry (if any) and updates with the observation.
  virtual LocalizerStep Step(const Frame& frame, const detection::Observation& observation) = 0;
  // The particles now (empty for localizers without a cloud).
  virtual ParticleSnapshot Snapshot(int step) const = 0;
};

// The particle filter of seed 000 (heatmaps of the observation, eq. 6-7).
std::unique_ptr<LoopLocalizer> MakeParticleFilterLocalizer(
    const localization::ParticleFilterOptions& options, const ObjectMap& map, std::mt19937_64 rng,
    const localization::FloorPlan& floor_plan);

// The grid localizer of seed 001 over the floor (labelled bearings of the observation); its
// modes are the best pose and the runner-ups within twice its cost.
std::unique_ptr<LoopLocalizer> MakeGridLocalizer(const localization::GridLocalizerOptions& options,
                                                 const ObjectMap& map,
                                                 const Eigen::Vector2d& floor_min,
                                                 const Eigen::Vector2d& floor_max,
                                                 const localization::FloorPlan& floor_plan);

}  // namespace semloc::harness::internal
