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
#include "harness/detector_settings.h"
#include "harness/templates.h"
#include "scenes/scene.h"

namespace semloc::harness {

// Options of RunDetectEval (`semloc detect-eval`).
struct DetectEvalOptions {
  bool soft = true;  // evaluate the soft heatmaps,
  bool hard = true;  // and the hard detector's binary heatmaps made from them.
  // The detectors' settings (DetectorSettingsOf the scene, usually): soft options, class bands
  // from the scene's class heights up to max_range_m, hard thresholds, template cutting.
  DetectorSettings settings;
  detection::HeatmapEvalOptions eval_options;
  // Landmarks that count: within this range and at least this visible.
  double max_range_m = 20.0;
  double min_visible_fraction = 0.5;
  // Trajectory frames first_frame, first_frame + frame_stride, ... (at most max_frames; 0 = all).
  int first_frame = 0;
  int frame_stride = 1;
  int max_frames = 0;
  // The frames are the scene's episode (sim::Episode, seeded by `seed`): with degrade, the
  // scene's `degradations:` applied as `semloc dataset` applies them.
  bool degrade = true;
  std::uint64_t seed = 1;
  // Templates from this folder (<class>.png) instead of cutting them from the scene.
  std::optional<std::filesystem::path> templates_dir;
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
// detect_eval.csv (docs/formats.md shape), templates/<class>.png and pictures/. Throws InputError
// for invalid options or a scene without a trajectory.
DetectEvalReport RunDetectEval(const scenes::SceneDescription& scene,
                               const DetectEvalOptions& options,
                               const std::optional<std::filesystem::path>& out = std::nullopt);

// detect_eval.csv: header detector,class,n_landmarks,recall,auc,false_peaks_per_panorama.
std::string DetectEvalCsv(const DetectEvalReport& report);

}  // namespace semloc::harness
