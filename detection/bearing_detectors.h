#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/panorama_camera.h"
#include "detection/detector.h"
#include "detection/hard_detector.h"
#include "detection/heatmap_conditioning.h"
#include "detection/soft_detector.h"

namespace semloc::detection {

// Options of SoftBearingDetector.
struct SoftBearingDetectorOptions {
  SoftDetectorOptions soft;
  // Shaping of the 1D heatmaps before they are reported (top-hat, contrast stretch).
  HeatmapConditioningOptions conditioning;
  // Per-class tops of ContrastStretch::kToThreshold (the hard detector's thresholds).
  std::map<std::string, double> stretch_thresholds;
  double default_stretch_threshold = 0.5;
  // The reported labelled bearings are the conditioned heatmaps' peaks (PeaksOfHeatmap) of at
  // least this value (in [0, 1]), this far apart (radians, >= 0): what the grid localizer reads.
  double peak_threshold = 0.5;
  double peak_separation = 0.05235987755982988;  // 3 deg.

  std::string Validate() const;
};

// Seed 000's soft detection as a Detector: the SoftDetector's 1D heatmap per template class,
// conditioned (heatmap_conditioning.h), and their peaks as labelled bearings.
class SoftBearingDetector : public Detector {
 public:
  // Throws InputError as SoftDetector does, or for invalid options.
  SoftBearingDetector(const SoftBearingDetectorOptions& options,
                      std::vector<SoftTemplate> templates, const PanoramaCamera& camera);

  std::string name() const override { return "soft"; }
  DetectorNeeds needs() const override { return {.rgb = true}; }
  // Throws InputError if the frame's rgb is not of the camera's size.
  Observation Detect(const Frame& frame) override;

  const SoftDetector& soft_detector() const { return soft_; }

 private:
  SoftBearingDetectorOptions options_;
  SoftDetector soft_;
  std::vector<std::string> class_names_;  // template order.
  SoftDetector::Workspace workspace_;
};

// Seed 000's hard detection (threshold + non-maximum suppression on the soft 1D heatmaps) as a
// Detector: binary heatmaps and the detections as labelled bearings of confidence 1.
class HardBearingDetector : public Detector {
 public:
  // Throws InputError as SoftDetector does, or for invalid options.
  HardBearingDetector(const SoftDetectorOptions& soft, const HardDetectorOptions& hard,
                      std::vector<SoftTemplate> templates, const PanoramaCamera& camera);

  std::string name() const override { return "hard"; }
  DetectorNeeds needs() const override { return {.rgb = true}; }
  Observation Detect(const Frame& frame) override;

 private:
  HardDetectorOptions hard_;
  SoftDetector soft_;
  std::vector<std::string> class_names_;
  SoftDetector::Workspace workspace_;
};

}  // namespace semloc::detection
