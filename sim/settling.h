#pragma once

#include <random>
#include <string>
#include <vector>

#include "scenes/scene.h"

namespace semloc::sim {

// How SettleClutter simulates. Bullet rigid-body dynamics at a fixed step; the defaults settle
// mugs, cups and boots dropped from a few decimetres in 1-3 simulated seconds.
struct SettlingOptions {
  double time_step_s = 1.0 / 240.0;  // > 0; fixed (no interpolation), so runs repeat.
  double max_time_s = 15.0;          // simulated time, > 0, before giving up.
  // At rest: every body below both speeds for rest_duration_s in a row.
  double rest_linear_speed_mps = 0.005;    // > 0.
  double rest_angular_speed_radps = 0.05;  // > 0.
  double rest_duration_s = 0.5;            // >= 0.
  double friction = 0.6;                   // Coulomb coefficient of every surface, >= 0.
  double rolling_friction = 0.002;         // >= 0; stops cups on their side rolling forever.
  double restitution = 0.1;                // [0, 1].
  double density = 500.0;                  // kg/m^3 of the convex hulls, > 0 (only ratios matter).
  // Bullet's contact margin of the dynamic hulls, > 0. Resting bodies float at most the sum of
  // this and the static 1 mm margin above their support.
  double hull_margin_m = 0.001;
  // A drop pose that already overlaps something is drawn again, at most this often (>= 1).
  int max_drop_attempts = 100;

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// What became of one dropped copy.
struct SettledItem {
  int clutter_index = 0;   // index into the input scene's clutter.
  int copy = 0;            // 0 .. count - 1.
  bool is_object = false;  // true: result scene.objects[index], false: scene.distractors[index].
  int index = 0;
  scenes::Placement placement;  // the resting pose (also in the result scene).
  // The scene entry it rests on ("the floor", "distractors[0] desk.obj (office.yaml:71)", or
  // "clutter[1] #0" for another copy), or "" if it ended without an upward contact.
  std::string support;
  // Deepest overlap with anything at the end, metres (>= 0): Bullet's narrow-phase distance
  // between the margin-inflated shapes, so an upper bound of the meshes' interpenetration.
  double penetration = 0.0;
  double linear_speed = 0.0;   // m/s at the end.
  double angular_speed = 0.0;  // rad/s at the end.
};

struct SettlingResult {
  // The input scene with every copy at its resting pose: class copies appended to objects
  // (new instance ids, so they are in the object map), mesh copies to distractors; clutter
  // emptied, so the scene can be written (SceneToYaml) and re-simulated without settling.
  scenes::SceneDescription scene;
  std::vector<SettledItem> items;  // in clutter order, copies in order.
  double simulated_time = 0.0;     // seconds.
  bool at_rest = false;            // false if max_time_s ran out first.
};

// Drops every clutter copy of `scene` at a random pose drawn from `rng` (position uniform in
// its region at drop_z_m; yaw uniform, or a uniformly random rotation unless upright), redrawing
// poses that overlap the geometry or earlier copies, and simulates them together with Bullet
// (convex hulls of the meshes, centred on their bounding boxes as the centre of mass, against
// static BVH triangle meshes of the structure, objects, distractors and a floor plane at
// z = 0) until at rest. Same scene, options and generator state give bit-identical poses.
// Throws semloc::InputError for invalid options, a mesh that cannot be loaded, or a copy
// with no free drop pose in max_drop_attempts draws (naming clutter[i]).
SettlingResult SettleClutter(const scenes::SceneDescription& scene, const SettlingOptions& options,
                             std::mt19937_64& rng);

}  // namespace semloc::sim
