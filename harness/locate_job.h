#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/pose2.h"
#include "harness/feature_database.h"
#include "localization/grid_localizer.h"

namespace semloc::harness {

// Options of RunLocateJob (`semloc locate`): single-panorama localization, seed 001 sec. 5.
struct LocateJobOptions {
  std::filesystem::path scene;
  std::vector<std::string> overrides;  // "dotted.key=VALUE" per-run scene overrides.
  Pose2 pose;                          // where the panorama is rendered (true pose, W).
  std::string detector = "features";   // "features" | "oracle".
  FeatureDatabaseSource database;      // for "features".
  bool degrade = true;                 // the scene's image degradations.
  std::uint64_t seed = 1;              // degradations and the oracle's errors.
  localization::GridLocalizerOptions grid = RecognitionGridOptions();
  std::optional<std::filesystem::path> out;  // estimate.json and locate.png; created.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// One recognized object and what the localizer made of it.
struct LocatedObject {
  std::string class_name;
  double bearing = 0.0;     // radians, robot frame, as measured.
  double confidence = 0.0;  // [0, 1].
  int landmark = 0;         // instance id the estimate associates it with; 0 for none.
  // The associated landmark's bearing at the true pose (radians); nullopt without one.
  std::optional<double> true_bearing;
  std::array<int, 4> box = {-1, -1, -1, -1};  // panorama pixels, when the detector gives one.
};

struct LocateSummary {
  std::string scene_name;
  std::string detector;
  Pose2 truth;
  Pose2 estimate;
  double cost = 0.0;  // the grid localizer's, radians^2.
  double position_error_m = 0.0;
  double heading_error_deg = 0.0;
  double detect_ms = 0.0;    // recognition (features) or the oracle.
  double localize_ms = 0.0;  // the grid localizer.
  double ms = 0.0;           // detect_ms + localize_ms.
  std::vector<LocatedObject> objects;
};

// Renders the panorama at options.pose, detects, localizes with the grid localizer and, with
// `out`, writes estimate.json and locate.png (the panorama with the recognized objects' boxes
// and centres above the floor plan with the estimate, the true pose and the associations).
// Throws InputError for bad options, scene or database (naming the file or flag),
// std::runtime_error for rendering or write failures.
LocateSummary RunLocateJob(const LocateJobOptions& options);

// estimate.json's text: x, y, yaw_deg, cost, position_error_m, heading_error_deg, ms and the
// objects (docs/formats.md).
std::string EstimateJson(const LocateSummary& summary);

}  // namespace semloc::harness
