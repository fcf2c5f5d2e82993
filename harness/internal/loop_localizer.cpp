#include "harness/internal/loop_localizer.h"

namespace semloc::harness::internal {
namespace {

class ParticleFilterLocalizer : public LoopLocalizer {
 public:
  ParticleFilterLocalizer(const localization::ParticleFilterOptions& options, const ObjectMap& map,
                          std::mt19937_64 rng, const localization::FloorPlan& floor_plan)
      : filter_(options, map, std::move(rng), floor_plan) {}

  LocalizerStep Step(const Frame& frame, const detection::Observation& observation) override {
    if (frame.odometry.size() > 1) filter_.PredictOdometry(frame.odometry);
    const localization::ParticleFilterSummary summary = filter_.Update(observation.heatmaps);
    return {summary.estimate, summary.num_modes, summary.modes};
  }

  ParticleSnapshot Snapshot(int step) const override {
    return {.step = step, .poses = filter_.Poses(), .weights = filter_.Weights()};
  }

 private:
  localization::ParticleFilter filter_;
};

class GridLoopLocalizer : public LoopLocalizer {
 public:
  GridLoopLocalizer(const localization::GridLocalizerOptions& options, const ObjectMap& map,
                    const Eigen::Vector2d& floor_min, const Eigen::Vector2d& floor_max,
                    const localization::FloorPlan& floor_plan)
      : grid_(options, map, floor_min, floor_max, floor_plan) {}

  LocalizerStep Step(const Frame&, const detection::Observation& observation) override {
    const localization::GridLocalizerResult located = grid_.Locate(observation.bearings);
    int modes = 1;
    for (const auto& m : located.runner_ups) modes += m.cost <= 2.0 * located.best.cost + 1e-9;
    return {located.best.pose, modes};
  }

  ParticleSnapshot Snapshot(int step) const override { return {.step = step}; }

 private:
  localization::GridLocalizer grid_;
};

}  // namespace

std::unique_ptr<LoopLocalizer> MakeParticleFilterLocalizer(
    const localization::ParticleFilterOptions& options, const ObjectMap& map, std::mt19937_64 rng,
    const localization::FloorPlan& floor_plan) {
  return std::make_unique<ParticleFilterLocalizer>(options, map, std::move(rng), floor_plan);
}

std::unique_ptr<LoopLocalizer> MakeGridLocalizer(const localization::GridLocalizerOptions& options,
                                                 const ObjectMap& map,
                                                 const Eigen::Vector2d& floor_min,
                                                 const Eigen::Vector2d& floor_max,
                                                 const localization::FloorPlan& floor_plan) {
  return std::make_unique<GridLoopLocalizer>(options, map, floor_min, floor_max, floor_plan);
}

}  // namespace semloc::harness::internal
