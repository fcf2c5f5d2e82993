#pragma once

#include <filesystem>
#include <string>

#include "core/angles.h"
#include "detection/class_bands.h"
#include "detection/hard_detector.h"
#include "detection/heatmap_conditioning.h"
#include "detection/soft_detector.h"
#include "harness/templates.h"
#include "scenes/scene.h"

namespace semloc::harness {

// How `semloc detect-eval` and `semloc run` set up the soft and hard detectors: semloc's
// defaults (below, chosen on the shipped station; docs/detection.md), then whatever the scene's
// `detector_settings:` file gives (per-class hard thresholds, chosen on the scene's own
// held-out frames), then command-line flags.
struct DetectorSettings {
  // The soft detector's options with three values of semloc's: a G2 sigma of 1.5 px, a mask
  // coverage of 0.75 (half-covered silhouette blocks carry the background's colours into HQC)
  // and the band -8..20 deg, used only for templates without a class band (landmarks 0..6 m
  // high seen from 10..20 m by a camera 1.6 m up).
  detection::SoftDetectorOptions soft = {.sigma_px = 1.5,
                                         .min_mask_coverage = 0.75,
                                         .band_min_elevation = DegToRad(-8.0),
                                         .band_max_elevation = DegToRad(20.0)};
  // Per-class elevation bands from the map's class heights.
  detection::ClassBandOptions class_bands;
  // Seed 000 Fig. 8: a threshold "chosen appropriately for each object category"; a class the
  // scene's file does not name takes default_threshold.
  detection::HardDetectorOptions hard;
  // Soft heatmaps as the localizers read them (semloc run; detect-eval scores the raw ones).
  detection::HeatmapConditioningOptions conditioning;
  // How templates are cut from the scene (distance, margin, mask); the class bands assume this
  // distance also for templates read from files.
  TemplateCutOptions cut;
  // The grid localizer reads the conditioned soft heatmaps' peaks of at least this value
  // (in [0, 1]), at least this far apart (radians, >= 0).
  double peak_threshold = 0.5;
  double peak_separation = DegToRad(3.0);

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// The `format:` line of a detector settings file.
inline constexpr char kDetectorSettingsFormat[] = "semloc-detector-settings/1";

// Reads a `semloc-detector-settings/1` YAML file over `base`: only the keys the file gives
// change (docs/formats.md lists them). Throws InputError listing every problem with file:line:
// a missing or malformed file, another format, an unknown key, a value of the wrong type or out
// of range.
DetectorSettings ReadDetectorSettings(const std::filesystem::path& path,
                                      const DetectorSettings& base = {});

// semloc's defaults with the scene's `detector_settings:` file read over them (the defaults
// alone when the scene names none). Throws as ReadDetectorSettings.
DetectorSettings DetectorSettingsOf(const scenes::SceneDescription& scene);

}  // namespace semloc::harness
