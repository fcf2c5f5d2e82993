#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/object_map.h"
#include "core/panorama_camera.h"
#include "detection/class_bands.h"
#include "detection/evaluation.h"
#include "detection/hard_detector.h"
#include "detection/soft_detector.h"
#include "detection/templates.h"
#include "harness/templates.h"
#include "localization/particle_filter.h"
#include "scenes/scene.h"

namespace semloc::harness {

// Detector settings chosen with detect-eval on the shipped station, the one source of defaults
// for `semloc detect-eval` (DetectEvalOptions) and `semloc run` (ClosedLoopOptions).
//
// The soft detector's defaults, except three values: a G2 sigma of 1.5 px (1.0 gave AUC
// 0.01-0.02 lower for three classes; 2.0 is within 0.005 of 1.5), a mask coverage of 0.75 (a
// block counts only if three quarters of it is object: half-covered silhouette blocks carry the
// background's colours into HQC; on the held-out odd frames, 14 m templates, clock / payphone AUC
// 0.875 / 0.954 -> 0.898 / 0.963, the others unchanged) and the band -8..20 deg, used only for
// templates without a class band (ClassBandOptions off, --no-class-bands, --band): landmarks
// 0..6 m high are seen there from 10..20 m by a camera 1.6 m up; -15..25 deg let floor and vault
// texture in (AUC 0.02-0.06 lower), -10..15 cut off the clocks high on the walls.
detection::SoftDetectorOptions TunedSoftDetectorOptions();
// Hard detector (seed 000 Fig. 8: a threshold "chosen appropriately for each object category").
// The per-class thresholds are the F1-optimal ones (detection::ChooseHardThreshold) on the
// held-out odd trajectory frames of the shipped station, `semloc detect-eval scenes/station.yaml
// --first-frame 1 --stride 2 --select-thresholds --out DIR` (F1 there 0.84 / 0.69 / 0.88 / 0.62
// for clock / trashcan / payphone / ticket machine); the README's table and the CI test are of
// the even frames. Other classes (other scenes) use default_threshold.
detection::HardDetectorOptions TunedHardDetectorOptions();

// Options of RunDetectEval (`semloc detect-eval`).
struct DetectEvalOptions {
  bool soft = true;  // evaluate the soft heatmaps,
  bool hard = true;  // and the hard detector's binary heatmaps made from them.
  detection::SoftDetectorOptions soft_options = TunedSoftDetectorOptions();
  // Class bands from the scene's class heights (ObjectMap::ClassHeights), up to max_range_m.
  detection::ClassBandOptions class_bands;
  // --hard-thresholds FILE replaces the thresholds.
  detection::HardDetectorOptions hard_options = TunedHardDetectorOptions();
  detection::HeatmapEvalOptions eval_options;
  // Landmarks that count (issue 4): within this range and at least this visible.
  double max_range_m = 20.0;
  double min_visible_fraction = 0.5;
  // Trajectory frames first_frame, first_frame + frame_stride, ... (at most max_frames; 0 = all).
  int first_frame = 0;
  int frame_stride = 1;
  int max_frames = 0;
  // Apply the scene's `degradations:` (sim/degradation.h) to every evaluated panorama, drawn
  // from a generator seeded by `seed` and the frame index.
  bool degrade = true;
  std::uint64_t seed = 1;
  // Templates from this folder (<class>.png) instead of cutting them from the scene.
  std::optional<std::filesystem::path> templates_dir;
  TemplateCutOptions cut_options;
  // Pictures (seed 000 Fig. 3-4 style) of every picture_stride-th evaluated frame; 0 = none.
  int picture_stride = 15;
  std::function<void(int, int)> progress;  // (frames done, frames total); may be empty.
  // Keep every frame's soft 1D heatmaps and truths in the report (for ChooseHardThreshold).
  bool keep_heatmaps = false;

  std::string Validate() const;
};

struct DetectEvalRow {
  std::string detector;  // "soft" | "hard".
  std::string class_name;
  detection::ClassEvalResult result;
};

struct DetectEvalReport {
  std::vector<DetectEvalRow> rows;  // soft rows, then hard rows, classes in scene order.
  int frames = 0;
  bool degraded = false;
  double ms_render_per_frame = 0.0;
  double ms_detect_per_frame = 0.0;  // soft detector, all classes.
  std::vector<detection::SoftTemplate> templates;
  // Per class (template order): the elevation band its 1D heatmap used.
  std::vector<detection::ElevationBand> bands;
  // With keep_heatmaps: [class][frame] soft 1D heatmaps and the class's visible landmarks.
  std::vector<std::vector<BearingHeatmap>> soft_heatmaps;
  std::vector<std::vector<std::vector<detection::LandmarkTruth>>> truths;
};

// Per class of the report (which must have keep_heatmaps), ChooseHardThreshold with the options'
// NMS and scoring. Throws InputError if the report kept no heatmaps.
std::map<std::string, detection::ThresholdChoice> SelectHardThresholds(
    const DetectEvalReport& report, const DetectEvalOptions& options);

// hard_thresholds.csv: header class,threshold,f1,true_positives,false_negatives,false_positives.
std::string HardThresholdsCsv(const std::map<std::string, detection::ThresholdChoice>& choices);
// Reads the class and threshold columns of such a file (extra columns are ignored). Throws
// InputError naming the file and line for a missing file, a bad header or a bad value.
std::map<std::string, double> ReadHardThresholds(const std::filesystem::path& path);

// Renders the scene's trajectory frames, runs the soft (and hard) detector on each and scores
// the 1D heatmaps against the ground truth (detection::ClassEvaluator). If `out` is given, writes
// detect_eval.csv (DESIGN.md shape), templates/<class>.png and pictures/. Throws InputError for
// invalid options or a scene without a trajectory.
DetectEvalReport RunDetectEval(const scenes::SceneDescription& scene,
                               const DetectEvalOptions& options,
                               const std::optional<std::filesystem::path>& out = std::nullopt);

// detect_eval.csv: header detector,class,n_landmarks,recall,auc,false_peaks_per_panorama.
std::string DetectEvalCsv(const DetectEvalReport& report);

}  // namespace semloc::harness
