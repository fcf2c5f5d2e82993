#pragma once

#include <Eigen/Core>

#include "scenes/scene.h"

namespace semloc::stress {

// The stress suites' scene transforms (docs/stress.md). Each returns a resolved scene that
// scenes::SceneToYaml writes out, so a failing case reruns with `semloc run` alone.

// Makes the landmark layout exactly symmetric under a half turn about `centre` (W, metres):
// the landmarks west of it (x < centre.x, or on its meridian and south of it) are kept and
// every other landmark is replaced by a kept one turned half round (same class and variation,
// yaw + 180 degrees). Structure, distractors and clutter stay as they are. Instance ids are
// renumbered in the new order. Throws InputError for a non-finite centre.
scenes::SceneDescription Symmetrize(const scenes::SceneDescription& scene,
                                    const Eigen::Vector2d& centre);

}  // namespace semloc::stress
