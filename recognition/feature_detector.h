#pragma once

#include <string>

#include "detection/detector.h"
#include "recognition/recognizer.h"

namespace semloc::recognition {

// How recognitions become an observation: labelled bearings for the grid localizer and, for the
// particle filter, one heatmap per class with a bump per recognized object (semloc's choices).
struct FeatureDetectorOptions {
  int num_bins = 360;                           // >= 1.
  double heatmap_sigma = 0.017453292519943295;  // radians (1 degree), > 0.

  // Every violated constraint, one per line, or "".
  std::string Validate() const;
};

// Seed 001's recognizer behind the detector interface ("features"): bearings with confidences,
// boxes and heatmaps from the frame's RGB panorama.
class FeatureDetector : public detection::Detector {
 public:
  // Throws InputError listing every violation of options.Validate().
  FeatureDetector(Recognizer recognizer, const FeatureDetectorOptions& options = {});

  std::string name() const override { return "features"; }
  detection::DetectorNeeds needs() const override { return {.rgb = true}; }
  // Throws InputError if the frame has no RGB panorama or one of another size than its camera.
  detection::Observation Detect(const Frame& frame) override;

  const Recognizer& recognizer() const { return recognizer_; }

 private:
  Recognizer recognizer_;
  FeatureDetectorOptions options_;
};

}  // namespace semloc::recognition
