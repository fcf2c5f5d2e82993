#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/dataset.h"
#include "core/frame.h"
#include "core/object_map.h"
#include "core/pose2.h"
#include "detection/detector.h"
#include "detection/oracle_detector.h"
#include "detection/soft_detector.h"
#include "harness/detector_settings.h"
#include "harness/feature_database.h"
#include "harness/floor_plan_builder.h"
#include "localization/floor_plan.h"
#include "localization/grid_localizer.h"
#include "localization/metrics.h"
#include "localization/particle_filter.h"
#include "localization/pose_modes.h"
#include "scenes/scene.h"

namespace semloc::harness {

// The detectors `semloc run --detector` names.
enum class DetectorKind {
  kSoft,      // seed 000 soft heatmaps (detection::SoftBearingDetector).
  kHard,      // threshold + NMS on the soft heatmaps (detection::HardBearingDetector).
  kOracle,    // ground-truth annotations through detection::OracleDetector's error model.
  kFeatures,  // seed 001's local-feature recognizer (recognition::FeatureDetector).
};
enum class LocalizerKind {
  kParticleFilter,  // seed 000 IV, over the whole run.
  kGrid,            // seed 001 eq. 1-3, from each panorama alone.
};

std::string ToString(DetectorKind detector);    // "soft" | "hard" | "oracle".
std::string ToString(LocalizerKind localizer);  // "pf" | "grid".
// Throws InputError naming `flag` for anything but soft, hard and oracle (the feature-based
// recognizer of seed 001 is not available yet, and the message says so).
DetectorKind ParseDetectorKind(const std::string& text, const std::string& flag = "--detector");
LocalizerKind ParseLocalizerKind(const std::string& text, const std::string& flag = "--localizer");

// One progress report: step `step` of `num_steps` is done for every detector.
struct StepProgress {
  int step = 0;
  int num_steps = 0;
  std::vector<localization::PoseError> errors;  // one per detector, in the run's order.
};

// The closed loop's particle filter: seed 000's, plus kidnapping recovery (augmented MCL with
// sensor resetting, SetInjection(options, 0.02)); docs/localization.md has the measurements.
localization::ParticleFilterOptions DefaultLoopFilterOptions();
// Random-particle injection with the loop's augmented-MCL rates (alpha_slow 0.05, alpha_fast
// 0.5) and this floor; a floor of 0 switches injection off entirely (seed 000's filter).
void SetInjection(localization::ParticleFilterOptions& options, double floor);

// Options of RunClosedLoop, RunClosedLoopOnDataset and RunLoop.
struct ClosedLoopOptions {
  // Each detector drives its own localizer on the same frames (same true path, same odometry,
  // same images): comparing detectors costs one render per step.
  std::vector<DetectorKind> detectors = {DetectorKind::kOracle};
  LocalizerKind localizer = LocalizerKind::kParticleFilter;
  int num_steps = 40;  // perception updates, one per frame; >= 1.
  // Seeds everything: the frames (sim::Episode), the oracle's errors and the particle filters
  // (core/random.h streams kDetector and kLocalizer, one element per detector).
  std::uint64_t seed = 1;
  // The frames (sim::EpisodeOptions): step 1 is trajectory (or dataset) frame `first_frame`;
  // closed trajectories wrap around.
  int first_frame = 0;
  std::optional<int> width;  // panorama size overrides (pixels, > 0); live simulation only.
  std::optional<int> height;
  bool degrade = true;  // apply the scene's degradations (live simulation, image detectors).
  // Make frame k + 1 (render, degrade, lasers) on a second thread while frame k is detected
  // and localized; the results are the same bit for bit, the step takes about the longer of the
  // two instead of their sum. metrics.json's render time is then the frame's own time, of which
  // only part delays the loop.
  bool prefetch_frames = true;
  // Kidnapping (live simulation): at this step (>= 2) the robot is carried kidnap_jump_frames
  // frames further along the trajectory (0: half of it) while the odometry reports an ordinary
  // step.
  std::optional<int> kidnap_step;
  int kidnap_jump_frames = 0;

  localization::ParticleFilterOptions particle_filter = DefaultLoopFilterOptions();
  localization::GridLocalizerOptions grid;
  // The soft and hard detectors' particle filters take this likelihood gain instead of
  // particle_filter's (nullopt: that one; the oracle always takes that one): an image
  // detector's heatmaps are weaker evidence than the oracle's (docs/localization.md).
  std::optional<double> image_likelihood_gain = 0.5;
  // Detector settings (DetectorSettingsOf the scene, usually) and the oracle's error model.
  DetectorSettings detector_settings;
  detection::OracleDetectorOptions oracle;
  // Templates for soft/hard (class ids of the map), their bands unset (set from the map's class
  // heights). When empty, RunClosedLoop and RunClosedLoopOnDataset read them from templates_dir
  // (<class>.png) or, without one, cut them from the scene (detector_settings.cut) for the
  // frames' camera; RunLoop's caller gives them (MakeLoopDetectors).
  std::vector<detection::SoftTemplate> templates;
  std::optional<std::filesystem::path> templates_dir;
  // The features detector's object database: `feature_database` if set, else what
  // `features` names (a file, or trained for the scene and cached). RunLoop's caller sets
  // feature_database (MakeLoopDetectors).
  FeatureDatabaseSource features;
  std::shared_ptr<const recognition::ObjectDatabase> feature_database;
  FloorPlanBuildOptions floor_plan;

  // Particle clouds are kept at these steps (those within the run) for the report.
  std::vector<int> snapshot_steps = {1, 10, 20, 40};
  // Observed and expected (at the true pose) heatmaps are kept at this step; 0 = the last.
  int heatmap_step = 0;
  // Called after every step; may be empty.
  std::function<void(const StepProgress&)> progress;

  // Every violated constraint, one per line, or "" if valid (the localizer's and detectors'
  // options included).
  std::string Validate() const;
};

// One step of one detector's run.
struct StepRecord {
  int step = 0;            // 1-based.
  int frame = 0;           // trajectory (or dataset) frame index.
  double timestamp = 0.0;  // seconds since step 1.
  Pose2 truth;             // robot in W.
  Pose2 estimate;          // the localizer's estimate after this step's update.
  localization::PoseError error;
  int num_modes = 0;  // PF: posterior modes; grid: modes within twice the best cost.
  // PF: the posterior's modes (pose and mass, heaviest first; localization::PoseModeOptions);
  // empty for the grid localizer.
  std::vector<localization::PoseMode> modes;
  bool kidnapped = false;  // the teleport happened at this step.
  // Making the frame (render, degrade, lasers; on the prefetching thread, while the step before
  // ran, unless ClosedLoopOptions.prefetch_frames is off), detecting and localizing it.
  double render_ms = 0.0;
  double detect_ms = 0.0;
  double localize_ms = 0.0;
};

// Particles at one step, for the report's maps.
struct ParticleSnapshot {
  int step = 0;
  std::vector<Pose2> poses;  // empty for the grid localizer.
  std::vector<double> weights;
};

struct DetectorRun {
  std::string detector;  // detection::Detector::name().
  std::vector<StepRecord> steps;
  std::optional<int> converged_step;  // docs/formats.md definition (localization::ConvergedStep).
  std::optional<double> mean_position_error_after_convergence_m;
  // Kidnapped runs: the first step >= the kidnap step from which the error stays within the
  // convergence criteria to the end; nullopt if none (or no kidnapping).
  std::optional<int> reconverged_step;
  double render_ms = 0.0;  // per step (producing the frame; shared by all detectors of the run).
  double detect_ms = 0.0;
  double localize_ms = 0.0;
  std::vector<ParticleSnapshot> snapshots;
  int heatmap_step = 0;
  std::vector<BearingHeatmap> observed_heatmaps;  // what the localizer was given.
  std::vector<BearingHeatmap> expected_heatmaps;  // eq. 7 at the true pose.

  localization::PoseError final_error() const { return steps.back().error; }
  // Converged, final error below 1 m and 10 deg.
  bool succeeded() const;
};

struct ClosedLoopResult {
  std::string scene_name;
  ObjectMap map;
  localization::FloorPlan floor_plan{{0, 0}, {1, 1}, 1.0};
  double camera_height = 0.0;
  int num_particles = 0;  // PF: the option; grid: 0.
  LocalizerKind localizer = LocalizerKind::kParticleFilter;
  std::uint64_t seed = 0;
  int first_frame = 0;
  std::optional<int> kidnap_step;
  std::vector<DetectorRun> runs;  // one per detector, in the run's order.
};

// What the loop localizes in besides the frames: the map and the floor plan of the place.
struct LoopWorld {
  std::string scene_name;
  ObjectMap map;
  localization::FloorPlan floor_plan{{0, 0}, {1, 1}, 1.0};
  Eigen::Vector2d floor_min = Eigen::Vector2d::Zero();
  Eigen::Vector2d floor_max = Eigen::Vector2d::Zero();
};

// A detector of the loop and the particle-filter likelihood gain its observations get (nullopt:
// the filter options' own).
struct LoopDetector {
  std::unique_ptr<detection::Detector> detector;
  std::optional<double> likelihood_gain;
};

// The detect-localize loop on any frame source: every frame goes to every detector, each
// detector's observation to its own localizer (options.localizer, particle_filter or grid; the
// filters seeded per detector from options.seed). Runs until the source ends; uses the
// localization and report fields of `options` (the frames and detectors are given). Throws
// InputError for invalid options, a map without landmarks or frames that do not fit the map.
ClosedLoopResult RunLoop(FrameSource& frames, const LoopWorld& world,
                         std::vector<LoopDetector> detectors, const ClosedLoopOptions& options);

// The detectors of options.detectors for `map` and `camera` (soft and hard with the templates,
// their bands set from the map's class heights; the oracle seeded from options.seed).
// Throws InputError for invalid settings or missing templates.
std::vector<LoopDetector> MakeLoopDetectors(const ClosedLoopOptions& options, const ObjectMap& map,
                                            const PanoramaCamera& camera, double camera_height_m);

// Drives the scene's trajectory in live simulation (sim::Episode), detecting and localizing
// at every frame. Throws InputError for invalid options, a scene without a trajectory or
// landmarks, or too few frames; std::runtime_error for rendering failures.
ClosedLoopResult RunClosedLoop(const scenes::SceneDescription& scene,
                               const ClosedLoopOptions& options);

// The same, but the robot localizes in the map and floor plan of `map_scene` while the frames
// come from `world_scene`: a world that differs from what the robot knows (landmarks moved,
// removed or added). The map scene's landmarks must all be `objects` (no clutter of a class)
// and its classes those of the world scene, in order; otherwise InputError naming the file.
ClosedLoopResult RunClosedLoopWithMap(const scenes::SceneDescription& world_scene,
                                      const scenes::SceneDescription& map_scene,
                                      const ClosedLoopOptions& options);

// The same on a recorded semloc-dataset/1 (images as recorded; no kidnapping, no wrap-around).
// `scene` is the dataset's scene.yaml (for the floor plan). Throws InputError as above.
ClosedLoopResult RunClosedLoopOnDataset(const DatasetReader& dataset,
                                        const scenes::SceneDescription& scene,
                                        const ClosedLoopOptions& options);

}  // namespace semloc::harness
