#pragma once

#include <Eigen/Core>
#include <string>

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

// Where Lattice puts its landmarks: rows x cols of them, `spacing_m` apart (x along a row, y
// between rows), centred on `centre` (W, metres), at height z_m, all at yaw 0.
struct LatticeSpec {
  std::string class_name;                                 // a class of the scene.
  int rows = 3, cols = 3;                                 // >= 1.
  Eigen::Vector2d spacing_m = Eigen::Vector2d(4.0, 4.0);  // > 0.
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double z_m = 0.0;
};

// Replaces every landmark by a lattice of identical ones (LatticeSpec): a square lattice has
// four half- and quarter-turn symmetries, a rectangular one two. Instance ids 1..rows x cols in
// row-major order. Throws InputError naming the field for an unknown class, a count < 1, a
// spacing <= 0 or a non-finite value.
scenes::SceneDescription Lattice(const scenes::SceneDescription& scene, const LatticeSpec& spec);

}  // namespace semloc::stress
