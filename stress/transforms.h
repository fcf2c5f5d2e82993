#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "scenes/scene.h"

namespace semloc::stress {

// The stress suites' scene transforms (docs/stress.md). Each returns a resolved scene that
// scenes::SceneToYaml writes out, so a failing case reruns with `semloc run` alone.

// What Symmetrize mirrors.
enum class SymmetrizeWhat {
  kLandmarks,                // the map's landmarks only (distractors keep breaking symmetry).
  kLandmarksAndDistractors,  // the distractors too: nothing but structure can tell the halves.
};

// Makes the layout exactly symmetric under a half turn about `centre` (W, metres): the
// landmarks (and with kLandmarksAndDistractors the distractors) west of it (x < centre.x, or on
// its meridian and south of it) are kept and every other one is replaced by a kept one turned
// half round (same class or mesh and variation, yaw + 180 degrees). Structure and clutter stay
// as they are. Instance ids are renumbered in the new order. Throws InputError for a non-finite
// centre.
scenes::SceneDescription Symmetrize(const scenes::SceneDescription& scene,
                                    const Eigen::Vector2d& centre,
                                    SymmetrizeWhat what = SymmetrizeWhat::kLandmarks);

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

// The map-world mismatch transforms change the world the frames show while the robot keeps the
// map of the scene they were given. Each draws from a generator seeded with `seed`; the
// landmarks they touch are the first `count` of one seeded permutation, so a larger count
// touches a superset (the failure search shrinks counts by that). Throw InputError naming the
// parameter for a count < 0 or above the landmarks there are, or a non-finite distance.

// `count` landmarks moved `distance_m` in a random horizontal direction (height and yaw kept).
scenes::SceneDescription MoveLandmarks(const scenes::SceneDescription& scene, int count,
                                       double distance_m, std::uint64_t seed);
// `count` landmarks removed from the world.
scenes::SceneDescription RemoveLandmarks(const scenes::SceneDescription& scene, int count,
                                         std::uint64_t seed);
// `count` pairs of landmarks of different classes trade places (2 * count landmarks touched).
scenes::SceneDescription SwapLandmarks(const scenes::SceneDescription& scene, int count,
                                       std::uint64_t seed);
// `count` objects the map does not have: copies of random landmarks (same class and height)
// placed within `near_path_m` of the trajectory, at least 1.5 m off it (its waypoint polyline).
scenes::SceneDescription AddObjects(const scenes::SceneDescription& scene, int count,
                                    double near_path_m, std::uint64_t seed);

// `count` look-alikes of class `class_name`: distractors with the class's mesh (so the map
// does not have them) and colour jitter `color_jitter`, at the height of the class's first
// landmark, within `near_path_m` of the trajectory and at least 1.5 m off it (its waypoint
// polyline).
scenes::SceneDescription LookAlikes(const scenes::SceneDescription& scene,
                                    const std::string& class_name, int count, double near_path_m,
                                    double color_jitter, std::uint64_t seed);
// `count` standing people (the scene folder's assets/person.obj; clothing variants 0..5) within
// `near_path_m` of the trajectory and at least 1.5 m off it, where they hide landmarks. They stand
// still: the renderer has no moving bodies.
scenes::SceneDescription Crowd(const scenes::SceneDescription& scene, int count, double near_path_m,
                               std::uint64_t seed);

}  // namespace semloc::stress
