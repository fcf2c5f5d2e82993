#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/bearing_heatmap.h"
#include "core/dataset.h"
#include "core/object_map.h"
#include "core/pose2.h"
#include "detection/hard_detector.h"
#include "detection/soft_detector.h"
#include "harness/detect_eval.h"
#include "harness/floor_plan_builder.h"
#include "harness/oracle_detector.h"
#include "localization/floor_plan.h"
#include "localization/grid_localizer.h"
#include "localization/metrics.h"
#include "localization/particle_filter.h"
#include "scenes/scene.h"

namespace semloc::harness {

// What turns a panorama into what the localizer consumes.
enum class DetectorKind {
  kSoft,    // seed 000 soft heatmaps (detection::SoftDetector).
  kHard,    // threshold + NMS on the soft heatmaps (detection::DetectHard), binary heatmaps.
  kOracle,  // ground-truth annotations through OracleDetector's error model.
};
enum class LocalizerKind {
  kParticleFilter,  // seed 000 IV, over the whole run.
  kGrid,            // seed 001 eq. 1-3, from each panorama alone.
};

std::string ToString(DetectorKind detector);    // "soft" | "hard" | "oracle".
std::string ToString(LocalizerKind localizer);  // "pf" | "grid".
// Throws InputError naming `flag`: "features" comes with a later issue; anything else is not
// a detector.
DetectorKind ParseDetectorKind(const std::string& text, const std::string& flag = "--detector");
LocalizerKind ParseLocalizerKind(const std::string& text, const std::string& flag = "--localizer");

// One progress report: step `step` of `num_steps` is done for every detector.
struct StepProgress {
  int step = 0;
  int num_steps = 0;
  std::vector<localization::PoseError> errors;  // one per detector, in options order.
};

// The closed loop's particle filter defaults (see ClosedLoopOptions::particle_filter).
localization::ParticleFilterOptions DefaultLoopFilterOptions();

// Options of RunClosedLoop.
struct ClosedLoopOptions {
  // Each detector drives its own localizer on the same frames (same true path, same odometry,
  // same images): comparing detectors costs one render per step.
  std::vector<DetectorKind> detectors = {DetectorKind::kOracle};
  LocalizerKind localizer = LocalizerKind::kParticleFilter;
  int num_steps = 40;  // perception updates, one per trajectory frame; >= 1.
  // Seeds odometry noise, image degradations, the oracle's errors and the particle filters
  // (independent streams per frame and per detector).
  std::uint64_t seed = 1;
  // Step 1 is trajectory frame `first_frame` (>= 0). On a closed trajectory (last waypoint on
  // the first) the frames wrap around, the robot turning on the spot at the seam; otherwise
  // first_frame + num_steps (+ the kidnap jump) must not exceed the trajectory's frames.
  int first_frame = 0;
  // Panorama size overrides (pixels, > 0); the scene's (or dataset's) camera otherwise.
  std::optional<int> width;
  std::optional<int> height;
  bool degrade = true;  // apply the scene's degradations (live simulation, soft/hard only).

  // The filter as seed 000 describes it, plus kidnapping recovery on by default: injection
  // 0.02 with augmented MCL (alpha_slow 0.05, alpha_fast 0.5) and sensor resetting (the
  // library's share 0.8). Beyond the paper; chosen because on the station (10,000 particles,
  // 60 steps, 20 seeds) it raised global-localization success from 16/20 to 20/20 (oracle),
  // 18/20 to 20/20 (soft) and 17/20 to 19/20 (hard), and kidnapping recovery within 20 steps
  // from 1/20 to 20/20. injection.fraction = alpha_slow = alpha_fast = 0 is seed 000's filter.
  localization::ParticleFilterOptions particle_filter = DefaultLoopFilterOptions();
  localization::GridLocalizerOptions grid;
  OracleDetectorOptions oracle;
  // Detector settings: detect-eval's (TunedSoftDetectorOptions, TunedHardDetectorOptions), and
  // per-class elevation bands from the map's class heights (ObjectMap::ClassHeights, from the
  // classes' vertical extents: the detector learns how high each class hangs, not where its
  // objects are) for templates cut template_distance_m from their instance, up to the particle
  // filter's visibility range. A template that already has a band keeps it.
  detection::SoftDetectorOptions soft = TunedSoftDetectorOptions();
  detection::HardDetectorOptions hard = TunedHardDetectorOptions();
  ClassBandOptions class_bands;
  double template_distance_m = TemplateCutOptions{}.distance_m;
  // Grid localizer with soft heatmaps: peaks at least this high, this far apart (radians).
  double grid_peak_threshold = 0.5;
  double grid_peak_separation = 0.05235987755982988;  // 3 deg.
  // Soft heatmaps into the particle filter: each class's heatmap is first stretched to
  // clamp((z - median) / (max - median), 0, 1), so its background (the Bhattacharyya similarity
  // of clutter, 0.3-0.7 in the station) reads as "nothing there" and only peaks count as
  // objects; eq. 6 takes the raw values (seed 000 is silent on their scale). The hard detector
  // always thresholds the raw ones.
  bool soft_contrast_stretch = true;
  // With the stretch: its top is the class's hard threshold (`hard`, chosen F1-optimal on
  // held-out frames) instead of the heatmap's maximum, i.e. clamp((z - median) / (threshold -
  // median), 0, 1) (all zeros if the threshold is not above the median). Stretching to the
  // maximum makes every class peak at 1 in every panorama, also where none of it is in view, and
  // lowers a true landmark that a brighter clutter peak outshines.
  bool soft_stretch_to_threshold = false;
  // Soft heatmaps into the particle filter, before the stretch: a white top-hat of this width
  // (radians; 0 = off), z - opening(z), which keeps peaks narrower than the width and removes
  // plateaus wider than it. A landmark 7-20 m away spans 2-8 deg; clutter such as a wall seen
  // close gives plateaus of 30-60 deg that eq. 6 would read as "an object at any of these
  // bearings" (seed 000 is silent). On the four seeds of 1-20 that failed without it (the
  // station, gain 1), it turned all four into successes, but as many others failed instead:
  // alone it is neutral (14/20 either way); with image_likelihood_gain 0.5 it helps.
  double soft_tophat_width = 0.2617993877991494;  // 15 deg.
  // The soft and hard detectors' particle filters take this likelihood gain instead of
  // particle_filter.likelihood.gain (nullopt: that one; the oracle always takes that one). The
  // soft heatmaps carry 6-27 false peaks per class and panorama at the station (detect-eval),
  // the hard ones miss 20-70 % of the landmarks, so the same inner product is weaker evidence
  // than the oracle's; with gain 1 the filter collapsed within 20-30 steps onto a wrong mode it
  // then tracked to the end. Station, 10,000 particles, 60 steps, seeds 1-20 / 21-40: soft
  // (with the top-hat) 14/20 -> 18/20 and 11/20 -> 13/20 (the gain alone on 1-20: 16/20), hard
  // 10/20 -> 17/20 and 10/20 -> 17/20 (README).
  std::optional<double> image_likelihood_gain = 0.5;
  // Templates for soft/hard (class ids of the map); required when either is in `detectors`.
  std::vector<detection::SoftTemplate> templates;
  FloorPlanBuildOptions floor_plan;

  // Kidnapping: at this step (>= 2) the robot is teleported kidnap_jump_frames frames further
  // along the trajectory (0: half of it) while the odometry reports an ordinary step.
  std::optional<int> kidnap_step;
  int kidnap_jump_frames = 0;

  // Particle clouds are kept at these steps (those within num_steps) for the report.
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
  int num_modes = 0;       // PF: posterior modes; grid: modes within twice the best cost.
  bool kidnapped = false;  // the teleport happened at this step.
  double detect_ms = 0.0;  // this detector's share (soft heatmaps count for soft and hard).
  double localize_ms = 0.0;
};

// Particles at one step, for the report's maps.
struct ParticleSnapshot {
  int step = 0;
  std::vector<Pose2> poses;  // empty for the grid localizer.
  std::vector<double> weights;
};

struct DetectorRun {
  DetectorKind detector = DetectorKind::kOracle;
  std::vector<StepRecord> steps;
  std::optional<int> converged_step;  // DESIGN.md definition (localization::ConvergedStep).
  std::optional<double> mean_position_error_after_convergence_m;
  // Kidnapped runs: the first step >= kidnap_step from which the error stays within the
  // convergence criteria to the end; nullopt if none (or no kidnapping).
  std::optional<int> reconverged_step;
  double render_ms = 0.0;  // per step (shared by all detectors of the run).
  double detect_ms = 0.0;
  double localize_ms = 0.0;
  std::vector<ParticleSnapshot> snapshots;
  int heatmap_step = 0;
  std::vector<BearingHeatmap> observed_heatmaps;  // what the localizer was given.
  std::vector<BearingHeatmap> expected_heatmaps;  // eq. 7 at the true pose.

  localization::PoseError final_error() const { return steps.back().error; }
  // DESIGN.md: converged, final error below 1 m and 10 deg.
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
  std::vector<DetectorRun> runs;  // one per options.detectors entry.
};

// Drives the scene's trajectory in live simulation (sim::Simulator), detecting and localizing
// at every frame. Throws InputError for invalid options, a scene without a trajectory or
// landmarks, or too few frames; std::runtime_error for rendering failures.
ClosedLoopResult RunClosedLoop(const scenes::SceneDescription& scene,
                               const ClosedLoopOptions& options);

// The same on a recorded semloc-dataset/1 (images as recorded; no kidnapping, no wrap-around).
// `scene` is the dataset's scene.yaml (for the floor plan). Throws InputError as above.
ClosedLoopResult RunClosedLoopOnDataset(const DatasetReader& dataset,
                                        const scenes::SceneDescription& scene,
                                        const ClosedLoopOptions& options);

// metrics.json of run `run_index` (DESIGN.md fields, plus reconverged_step when kidnapped).
std::string MetricsJson(const ClosedLoopResult& result, int run_index);
// errors.csv: step,position_error_m,heading_error_deg,num_modes, then frame, the estimate and
// the truth (x_m, y_m, yaw_deg).
std::string ErrorsCsv(const DetectorRun& run);

// Writes metrics.json, errors.csv, trajectory_gt.txt, trajectory_est.txt (TUM, camera
// centre) and report/ (harness/report.h) of run `run_index` into `dir` (created).
void WriteClosedLoopOutputs(const ClosedLoopResult& result, int run_index,
                            const std::filesystem::path& dir);

}  // namespace semloc::harness
