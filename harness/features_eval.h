#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "harness/feature_database.h"
#include "localization/grid_localizer.h"
#include "recognition/recognizer.h"

namespace semloc::harness {

// Reads a test path: a CSV with the header "x,y,yaw_deg" and one pose per line (metres,
// degrees). Throws InputError naming the file and line of anything else.
std::vector<Pose2> ReadPosesCsv(const std::filesystem::path& path);

// The test path shipped beside a scene: <scene folder>/<scene file stem>_test_path.csv.
std::filesystem::path DefaultTestPath(const std::filesystem::path& scene_file);

// Options of RunFeaturesEval (`semloc features eval`): seed 001 Table 1 / Fig. 15-16.
struct FeaturesEvalOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // "dotted.key=VALUE", e.g. another lighting.
  std::filesystem::path test_path;     // ReadPosesCsv; DefaultTestPath(scene) if empty.
  FeatureDatabaseSource database;
  recognition::RecognizerOptions recognizer;
  bool degrade = true;
  std::uint64_t seed = 1;  // degradations, per frame (core/random.h stream kFrame).
  localization::GridLocalizerOptions grid = RecognitionGridOptions();
  // An object "appears" in a panorama when at least this many of its pixels are visible; a
  // recognition is correct when its class matches an appearance within max_bearing_error.
  int min_visible_pixels = 600;
  double max_bearing_error = 0.05235987755982988;  // radians (3 degrees).
  // A frame counts as recognized when at least this many of its objects are recognized
  // correctly: three bearings fix x, y and heading (semloc's reading of the paper's rate).
  int min_objects_per_frame = 3;
  std::filesystem::path out;  // frames.csv, objects.csv, summary.json, picture_<k>.png.
  std::function<void(int, int)> progress;

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

struct ClassScore {
  std::string class_name;
  int appearances = 0;
  int true_positives = 0;
  int false_positives = 0;
};

struct FeaturesEvalSummary {
  std::string scene_name;
  std::string extractor;
  int frames = 0;
  int recognized_frames = 0;
  double mean_abs_dx_m = 0.0;
  double mean_abs_dy_m = 0.0;
  double mean_heading_error_deg = 0.0;
  double median_position_error_m = 0.0;
  double mean_ms = 0.0;  // recognition + localization per panorama.
  double mean_recognize_ms = 0.0;
  double mean_localize_ms = 0.0;
  std::vector<ClassScore> classes;  // classes that appear at least once.
};

// Renders every pose of the test path, recognizes, localizes with the grid localizer and scores
// it; writes the files to `out`. Throws InputError for bad options, scene, database or test path.
FeaturesEvalSummary RunFeaturesEval(const FeaturesEvalOptions& options);

// summary.json's text.
std::string FeaturesEvalJson(const FeaturesEvalSummary& summary);

}  // namespace semloc::harness
