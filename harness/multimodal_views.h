#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "core/camera_annotations.h"
#include "core/camera_image.h"
#include "core/pose2.h"
#include "depth/super_resolution.h"
#include "harness/office_clutter.h"
#include "scenes/scene.h"

namespace semloc::harness {

// A range of distances, metres.
struct DistanceRange {
  double min_m = 0.0;
  double max_m = 0.0;
};

// Options of GenerateMultimodalViews: seed 002's data (sec. 5: 420 static views of cluttered
// office scenes, each with a camera image and a sparse tilting-laser point cloud).
struct MultimodalViewOptions {
  int scenes = 42;               // generated scenes (MakeOfficeClutterScene first_scene ..), >= 1.
  int first_scene = 0;           // >= 0.
  int views_per_scene = 10;      // >= 1; 42 x 10 = the paper's 420.
  std::uint64_t seed = 1;        // the scenes', the settling's, the poses' and the lasers' draws.
  OfficeClutterOptions clutter;  // its seed is replaced by `seed`.
  // Each view looks at one of the scene's seed-002 objects from this far away (horizontal,
  // metres), from a pose with no obstacle within clearance_m; the object must be in sight.
  // The object is drawn class first (each of the classes the scene has equally often), then
  // instance, so the one door handle and the one or two clocks of a scene are looked at as
  // often as its many mugs (seed 002 does not say how its views were chosen).
  double min_distance_m = 1.0;
  double max_distance_m = 3.0;
  // Per-class ranges instead of [min_distance_m, max_distance_m], each 0 < min <= max. The
  // door handle's 13 x 8 cm spans the 24 px the evaluation seeks only within about 1.5 m; a
  // clock up to 0.7 m above the camera is inside the image's upper edge (13 degrees above
  // level) only from about 3 m.
  std::map<std::string, DistanceRange> class_distance_m = {{"door_handle", {0.6, 1.5}},
                                                           {"clock", {2.0, 4.5}}};
  double clearance_m = 0.3;
  int max_attempts = 200;  // pose draws per view, >= 1.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// One generated view.
struct MultimodalView {
  int scene = 0;
  int view = 0;
  Pose2 T_world_robot;
  std::string target_class;  // the seed-002 object the view was aimed at.
  int target_instance_id = 0;
  CameraImage image;              // rendered with ground truth.
  CameraAnnotations annotations;  // boxes and visible fractions of every landmark.
  depth::SparseDepth laser;       // the tilting sweep registered into the image.
};

// Throws InputError naming the scene file and keys if `office` lacks sensors.camera or
// sensors.tilting_laser.
void CheckMultimodalOffice(const scenes::SceneDescription& office);

// Generates the views scene by scene (settling each scene's clutter) and hands each to
// `consume` in order. Deterministic. Throws InputError for invalid options, an office without
// camera or tilting laser, or a view without a free pose in max_attempts draws.
void GenerateMultimodalViews(const scenes::SceneDescription& office,
                             const MultimodalViewOptions& options,
                             const std::function<void(const MultimodalView&)>& consume);

}  // namespace semloc::harness
