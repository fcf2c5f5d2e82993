#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/panorama_camera.h"
#include "recognition/learning.h"
#include "recognition/object_database.h"
#include "scenes/scene.h"

namespace semloc::harness {

// Where seed 001's training views are rendered from (Table 1, Fig. 13): for each landmark, a
// ring of viewpoints at camera height over the side the object faces, at several distances, the
// camera turned towards it. Views in which the object covers too few pixels are skipped, so the
// classes that get views are those big enough to be recognized from the scene's camera (semloc's
// choice where the paper hand-picked its objects).
struct TrainingViewOptions {
  double angle_step_deg = 10.0;                       // > 0: between viewpoints on the ring.
  double max_angle_deg = 80.0;                        // [0, 180]: the ring spans front +- this.
  std::vector<double> distances_m = {1.5, 2.5, 4.0};  // each > 0; the office path's range.
  int min_pixels = 2500;        // >= 1: fewer visible object pixels skip the view.
  double floor_margin_m = 0.4;  // >= 0: viewpoints this close to the floor's edge are skipped.
  // Classes to train; empty: every class of the scene.
  std::vector<std::string> classes;

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// The rendered views, split "every two views" (Table 1): even-numbered views of each object
// train, odd ones are held out to measure recognition from unseen viewpoints.
struct TrainingSet {
  std::vector<recognition::TrainingView> train;
  std::vector<recognition::TrainingView> held_out;
  // Per held-out view, the bearing (radians, robot frame) at which the object's centre was
  // rendered, and the pose it was rendered from.
  std::vector<double> held_out_bearings;
  std::vector<Pose2> held_out_poses;
  std::vector<std::string> skipped_classes;  // classes without a single usable view.
};

// Renders clean (undegraded) views of `scene` with `camera`; deterministic. `progress`, if set,
// is called with (views rendered, views planned). Throws InputError for bad options or an
// unknown class name, std::runtime_error for rendering failures.
TrainingSet RenderTrainingViews(const scenes::SceneDescription& scene, const PanoramaCamera& camera,
                                const TrainingViewOptions& options,
                                const std::function<void(int, int)>& progress = {});

// Options of TrainFeatureDatabase (`semloc features train`).
struct FeatureTrainingOptions {
  recognition::ExtractorKind extractor = recognition::ExtractorKind::kGrif;
  TrainingViewOptions views;
  recognition::LearningOptions learning;
  std::function<void(int, int)> progress;  // rendering progress, may be empty.
};

// A trained database and what went into it.
struct FeatureTrainingResult {
  recognition::ObjectDatabase database;
  TrainingSet views;
  double render_ms = 0.0;
  double learn_ms = 0.0;
};

// Renders the training views and learns the database, named for `scene` and its classes.
FeatureTrainingResult TrainFeatureDatabase(const scenes::SceneDescription& scene,
                                           const PanoramaCamera& camera,
                                           const FeatureTrainingOptions& options);

}  // namespace semloc::harness
