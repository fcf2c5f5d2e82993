#pragma once

#include <string>

#include "scenes/scene.h"
#include "stress/ambiguity_oracle.h"

namespace semloc::stress {

// Options of MakeSceneOracle.
struct SceneOracleOptions {
  AmbiguityOracleOptions oracle;  // its cell_m is also the free floor's grid.
  // The perfect detector's eye: the scene's camera height when <= 0 (metres).
  double eye_height_m = 0.0;
  // Landmarks farther than this (metres, horizontal) are not seen; <= 0: no limit.
  double max_range_m = 0.0;
  // Rays cast from the eye to points spread over each landmark's height (its class extent);
  // it is visible when one of them reaches it first. >= 1.
  int rays_per_landmark = 3;

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// The ambiguity oracle of a scene: the free floor of its floor plan (harness::BuildFloorPlan at
// cell_m) and visibility by Embree ray casts against the renderer's own geometry (sim::World),
// so a landmark hidden in the panorama is hidden here. Throws InputError for invalid options or
// a scene without landmarks, std::runtime_error if a mesh cannot be loaded.
AmbiguityOracle MakeSceneOracle(const scenes::SceneDescription& scene,
                                const SceneOracleOptions& options = {});

}  // namespace semloc::stress
