#pragma once

#include <random>
#include <string>
#include <vector>

#include "core/angles.h"
#include "core/annotations.h"
#include "core/bearing_heatmap.h"
#include "core/labelled_bearing.h"
#include "detection/detector.h"

namespace semloc::detection {

// The error model of the oracle detector: ground truth degraded on purpose so localization can be
// tested apart from vision and stress-tested. All defaults are choices of
// semloc (no paper gives them); zeros give exact detections of every visible landmark.
struct OracleDetectorOptions {
  double bearing_sigma = DegToRad(1.0);  // Gaussian bearing error, radians, >= 0.
  // Miss probability = miss_base + miss_per_m * range_m + miss_occlusion * (1 - visible
  // fraction), clamped to [0, 1]; landmarks below min_visible_fraction or beyond max_range_m
  // are never detected.
  double miss_base = 0.05;                // [0, 1].
  double miss_per_m = 0.01;               // per metre, >= 0.
  double miss_occlusion = 1.0;            // >= 0.
  double min_visible_fraction = 0.05;     // [0, 1].
  double max_range_m = 20.0;              // > 0 (seed 000's visibility range).
  double hallucinations_per_frame = 0.0;  // Poisson mean, >= 0: uniform class and bearing.
  double confusion_probability = 0.0;     // [0, 1]: a detection reports another class.
  // Heatmaps: num_bins (>= 1) bins, each detection a bump of heatmap_sigma (radians, > 0) with
  // height = its confidence (1 for true detections, uniform in [0.3, 1] for hallucinations).
  int num_bins = 360;
  double heatmap_sigma = DegToRad(2.0);

  // Every violated constraint, one per line, or "" if valid.
  std::string Validate() const;
};

// Labelled bearings or heatmaps from FrameAnnotations (ground truth of one panorama) through the
// error model. As a Detector it draws from the generator it owns, so a sequence of frames gives
// the same detections whenever it is replayed with the same seed.
class OracleDetector : public Detector {
 public:
  // `class_names`: the map's classes (class id k is class_names[k - 1]). Throws
  // semloc::InputError listing every violation of options.Validate(), or if class_names is
  // empty.
  OracleDetector(const OracleDetectorOptions& options, std::vector<std::string> class_names,
                 std::mt19937_64 rng = std::mt19937_64());

  // Stateless forms, drawing from `rng`. Throw semloc::InputError if an annotation names a
  // class not in class_names.
  LabelledBearings DetectBearings(const FrameAnnotations& frame, std::mt19937_64& rng) const;
  // One heatmap per class, from DetectBearings.
  std::vector<BearingHeatmap> DetectHeatmaps(const FrameAnnotations& frame,
                                             std::mt19937_64& rng) const;

  std::string name() const override { return "oracle"; }
  DetectorNeeds needs() const override { return {.annotations = true, .visible_fraction = true}; }
  // Bearings of frame.annotations (drawn from the owned generator) and one heatmap per class.
  Observation Detect(const Frame& frame) override;

  const OracleDetectorOptions& options() const { return options_; }

 private:
  OracleDetectorOptions options_;
  std::vector<std::string> class_names_;
  std::mt19937_64 rng_;
};

}  // namespace semloc::detection
